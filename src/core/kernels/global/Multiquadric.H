/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::Multiquadric

Description
    Global kernel multiquadric: phi(r) = sqrt(1 + (eps r)^2), eps = shapeParameter.

    Conditionally positive definite (its matrix has one positive and N-1
    negative eigenvalues): RbfInterpolator requires the polynomial and
    solves the saddle-point system with an LU factorization.

Usage
    \verbatim
    kernel          multiquadric;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    Multiquadric.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Multiquadric_H
#define rbfq_Multiquadric_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class Multiquadric
:
    public GlobalKernelOf<Multiquadric>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "multiquadric";
    }

    //- phi(r) for the shape parameter eps
    static double phiOf(double eps, double r)
    {
        const double s = eps*r;
        return std::sqrt(1 + s*s);
    }

    //- The same for Eigen arrays (GlobalKernelOf::values)
    template<class R, class Phi>
    static void phiOfArray(double eps, const R& r, Phi& phi)
    {
        phi = (1 + (eps*r).square()).sqrt();
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Multiquadric(const KernelParameters& params)
        :
            GlobalKernelOf<Multiquadric>(params)
        {}


    // Member Functions

        //- true: needs the polynomial and an indefinite solve
        bool conditionallyPositiveDefinite() const override
        {
            return true;
        }
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
