/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::LinearSpline

Description
    Global kernel linearSpline: phi(r) = r, the polyharmonic spline of
    degree 1.

    With the linear polynomial, the interpolant of centres on a line is,
    along it, the piecewise linear interpolation of their values: a gap
    between a moving and a fixed wall is compressed or stretched
    uniformly, as a Laplacian would, where the smooth kernels overshoot
    the slope near the walls.  That suits large compressions, especially
    with distanceScaling making the case nearly one-dimensional.  Away
    from such a line the interpolant is continuous, with kinks at the
    centres only.

    It has no parameter: shapeParameter is ignored, because eps r is eps
    times r and the scale goes into the weights; the interpolant does not
    depend on the length unit of the case.

    Conditionally positive definite (of order 1): RbfInterpolator requires
    the linear polynomial and solves the saddle-point system with an LU
    factorization.

Usage
    \verbatim
    kernel          linearSpline;
    polynomial      true;
    \endverbatim

SourceFiles
    LinearSpline.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_LinearSpline_H
#define rbfq_LinearSpline_H

#include "Kernel.H"


namespace rbfq
{
namespace kernels
{

class LinearSpline
:
    public Kernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            return r;
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "linearSpline";
    }


    // Constructors

        //- Construct; the parameters are ignored
        explicit LinearSpline(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "linearSpline"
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
