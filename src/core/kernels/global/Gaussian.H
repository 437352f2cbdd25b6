/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::Gaussian

Description
    Global kernel Gaussian: phi(r) = exp(-(eps r)^2), eps = shapeParameter.

Usage
    \verbatim
    kernel          Gaussian;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    Gaussian.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Gaussian_H
#define rbfq_Gaussian_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class Gaussian
:
    public GlobalKernel
{
    // Private Member Functions

        //- phi(r)
        inline double phiOf(double r) const
        {
            const double s = eps_*r;
            return std::exp(-s*s);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "Gaussian";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Gaussian(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "Gaussian"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
