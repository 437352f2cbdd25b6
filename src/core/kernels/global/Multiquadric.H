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
    public GlobalKernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            const double s = eps_*r;
            return std::sqrt(1 + s*s);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "multiquadric";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Multiquadric(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "multiquadric"
        std::string name() const override;

        //- true: needs the polynomial and an indefinite solve
        bool conditionallyPositiveDefinite() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
