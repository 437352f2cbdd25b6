/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::Exponential

Description
    Global kernel exponential: phi(r) = exp(-eps r), eps = shapeParameter.

Usage
    \verbatim
    kernel          exponential;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    Exponential.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Exponential_H
#define rbfq_Exponential_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class Exponential
:
    public GlobalKernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            return std::exp(-eps_*r);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "exponential";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Exponential(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "exponential"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
