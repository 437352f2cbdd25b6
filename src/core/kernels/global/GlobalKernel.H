/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::GlobalKernel

Description
    Base of the global kernels with a shape parameter eps: phi is a
    function of eps r, nonzero everywhere.  Checks the shape parameter
    (finite, positive) and keeps it.

    Conditioning: the system matrix of these kernels gets (exponentially)
    worse as eps times the smallest centre spacing goes to zero; a larger eps
    conditions better but makes the kernel narrower.

    GlobalKernelOf<Derived> (CRTP) implements value(), values() and name()
    of a global kernel from its static formula Derived::phiOf(eps, r), its
    array form Derived::phiOfArray(eps, r, phi) (the batched values(): a
    vectorized Eigen array expression, Eigen's exp, log and sqrt vectorize
    where std:: ones do not) and Derived::typeName().

Usage
    \verbatim
    class myKernel : public GlobalKernelOf<myKernel>
    {
    public:
        static std::string typeName() { return "myKernel"; }
        static double phiOf(double eps, double r)
        {
            return 1/(1 + eps*r);
        }
        template<class R, class Phi>
        static void phiOfArray(double eps, const R& r, Phi& phi)
        {
            phi = (1 + eps*r).inverse();
        }
        explicit myKernel(const KernelParameters& params)
        :
            GlobalKernelOf<myKernel>(params)
        {}
    };
    \endverbatim
    and RBFQ_ADD_KERNEL(myKernel) in its .C (see Kernel.H).

SourceFiles
    GlobalKernel.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_GlobalKernel_H
#define rbfq_GlobalKernel_H

#include "Kernel.H"

#include <Eigen/Core>

namespace rbfq
{
namespace kernels
{

class GlobalKernel
:
    public Kernel
{
protected:

    // Protected data

        //- Shape parameter eps
        const double eps_;


    // Protected constructors

        //- Construct, checking params.shapeParameter for the named kernel
        GlobalKernel(const std::string& kernelName, const KernelParameters&);


public:

    // Member Functions

        //- "shapeParameter"
        std::string parameterName() const override;

        //- The shape parameter
        double parameter() const override;

        //- The shape parameter
        double shapeParameter() const
        {
            return eps_;
        }
};


template<class Derived>
class GlobalKernelOf
:
    public GlobalKernel
{
protected:

    // Protected constructors

        //- Construct, checking params.shapeParameter for Derived::typeName()
        explicit GlobalKernelOf(const KernelParameters& params)
        :
            GlobalKernel(Derived::typeName(), params)
        {}


public:

    // Member Functions

        //- phi at distance r: Derived::phiOf(eps, r)
        double value(double r) const override
        {
            return Derived::phiOf(eps_, r);
        }

        //- The batched form (vectorized Eigen array expression
        //  Derived::phiOfArray; agrees with value() to round-off)
        void values(const double* r, double* phi, int n) const override
        {
            const Eigen::Map<const Eigen::ArrayXd> x(r, n);
            Eigen::Map<Eigen::ArrayXd> p(phi, n);
            Derived::phiOfArray(eps_, x, p);
        }

        //- Derived::typeName()
        std::string name() const override
        {
            return Derived::typeName();
        }
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
