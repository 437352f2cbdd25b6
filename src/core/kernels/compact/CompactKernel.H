/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CompactKernel

Description
    Base of the compactly supported kernels: phi is a function of
    xi = r/Rs for xi < 1 and zero for xi >= 1 (every formula is zero at
    xi = 1, so phi is continuous there).  Checks the support radius
    (finite, positive) and keeps it.

    The thesis's rule for a minimal Rs: the largest distance from any mesh
    point to its closest boundary point.  With Rs larger than the domain the
    kernel acts globally; conditioning worsens as Rs over the smallest
    centre spacing grows, but only algebraically.

    CompactKernelOf<Derived> (CRTP) implements value(), values() and name()
    of a compact kernel from its static formula Derived::ofXi(xi) and
    Derived::typeName(): the batched values() is a plain loop with the
    formula inlined (no virtual call per element).

    CompactLogKernelOf<Derived> is the same for formulas with a log xi term
    (the CTPS kernels): its values() takes the log with Eigen's vectorized
    one (std::log does not vectorize) and applies the array form of the
    formula, Derived::ofXiArray(xi, lg, phi).

Usage
    \verbatim
    class myKernel : public CompactKernelOf<myKernel>
    {
    public:
        static std::string typeName() { return "myKernel"; }
        static double ofXi(double xi) { return (1 - xi)*(1 - xi); }
        explicit myKernel(const KernelParameters& params)
        :
            CompactKernelOf<myKernel>(params)
        {}
    };
    \endverbatim
    and RBFQ_ADD_KERNEL(myKernel) in its .C (see Kernel.H).

SourceFiles
    CompactKernel.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CompactKernel_H
#define rbfq_CompactKernel_H

#include "Kernel.H"

#include <Eigen/Core>

namespace rbfq
{
namespace kernels
{

class CompactKernel
:
    public Kernel
{
protected:

    // Protected data

        //- 1/Rs
        const double invRs_;


    // Protected constructors

        //- Construct, checking params.supportRadius for the named kernel
        CompactKernel(const std::string& kernelName, const KernelParameters&);


public:

    // Member Functions

        //- "supportRadius"
        std::string parameterName() const override;

        //- The support radius
        double parameter() const override;
};


template<class Derived>
class CompactKernelOf
:
    public CompactKernel
{
protected:

    // Protected constructors

        //- Construct, checking params.supportRadius for Derived::typeName()
        explicit CompactKernelOf(const KernelParameters& params)
        :
            CompactKernel(Derived::typeName(), params)
        {}


public:

    // Member Functions

        //- phi at distance r: Derived::ofXi(r/Rs) below Rs, 0 beyond
        double value(double r) const override
        {
            const double xi = r*invRs_;
            return xi < 1 ? Derived::ofXi(xi) : 0;
        }

        //- The batched form (inlined loop)
        void values(const double* r, double* phi, int n) const override
        {
            for (int i = 0; i < n; ++i)
            {
                const double xi = r[i]*invRs_;
                phi[i] = xi < 1 ? Derived::ofXi(xi) : 0;
            }
        }

        //- Derived::typeName()
        std::string name() const override
        {
            return Derived::typeName();
        }
};


template<class Derived>
class CompactLogKernelOf
:
    public CompactKernelOf<Derived>
{
protected:

    // Protected constructors

        //- Construct, checking params.supportRadius for Derived::typeName()
        explicit CompactLogKernelOf(const KernelParameters& params)
        :
            CompactKernelOf<Derived>(params)
        {}


public:

    // Member Functions

        //- The batched form (vectorized Eigen array expression: lg = log xi,
        //  0 at xi = 0, then phi = Derived::ofXiArray below Rs, 0 beyond;
        //  agrees with value() to round-off)
        void values(const double* r, double* phi, int n) const override
        {
            const Eigen::Map<const Eigen::ArrayXd> x(r, n);
            Eigen::Map<Eigen::ArrayXd> p(phi, n);
            const auto xi = x*this->invRs_;
            const auto lg = (xi > 0).select(xi.log(), 0.0);
            Derived::ofXiArray(xi, lg, p);
            p = (xi < 1).select(p, 0.0);
        }
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
