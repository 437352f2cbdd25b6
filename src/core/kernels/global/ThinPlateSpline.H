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
    checked), because a shape parameter would change nothing.  Since
    (eps r)^2 log(eps r) = eps^2 (r^2 log r + log(eps) r^2), and the
    polynomial's side conditions sum_j w_j = 0, sum_j w_j c_j = 0 reduce
    sum_j w_j |x - c_j|^2 to a constant, a scaled TPS gives the same
    interpolant: the constant goes into the polynomial, eps^2 into the
    weights.  For the same reason the interpolant does not depend on the
    length unit of the case.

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
