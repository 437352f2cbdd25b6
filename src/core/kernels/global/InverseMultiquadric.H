/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::InverseMultiquadric

Description
    Global kernel inverseMultiquadric: phi(r) = 1/sqrt(1 + (eps r)^2), eps = shapeParameter.

Usage
    \verbatim
    kernel          inverseMultiquadric;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    InverseMultiquadric.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_InverseMultiquadric_H
#define rbfq_InverseMultiquadric_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class InverseMultiquadric
:
    public GlobalKernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            const double s = eps_*r;
            return 1/std::sqrt(1 + s*s);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "inverseMultiquadric";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit InverseMultiquadric(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "inverseMultiquadric"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
