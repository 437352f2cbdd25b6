/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::ThinPlateSpline

Description
    Global kernel thinPlateSpline: phi(r) = r^2 log r, 0 at r = 0 (its
    limit).

    It has no parameter: shapeParameter is ignored (neither read nor
    checked).  A scaled form (eps r)^2 log(eps r) differs from eps^2 r^2 log r
    by eps^2 log(eps) r^2, a quadratic polynomial that the linear polynomial
    of RbfInterpolator does not absorb, so there is no well-defined "shape"
    for it; note that the kernel is therefore not invariant to the length
    unit of the case.

    Conditionally positive definite (of order 2): RbfInterpolator requires
    the linear polynomial and solves the saddle-point system with an LU
    factorization.

Usage
    \verbatim
    kernel          thinPlateSpline;
    polynomial      true;
    \endverbatim

SourceFiles
    ThinPlateSpline.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_ThinPlateSpline_H
#define rbfq_ThinPlateSpline_H

#include "Kernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class ThinPlateSpline
:
    public Kernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            return r > 0 ? r*r*std::log(r) : 0;
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "thinPlateSpline";
    }


    // Constructors

        //- Construct; the parameters are ignored
        explicit ThinPlateSpline(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "thinPlateSpline"
        std::string name() const override;

        //- "": no parameter
        std::string parameterName() const override;

        //- 0: no parameter
        double parameter() const override;

        //- true: needs the polynomial and an indefinite solve
        bool conditionallyPositiveDefinite() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
