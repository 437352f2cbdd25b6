/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CTPSC2a

Description
    Compact kernel CTPSC2a, xi = r/Rs, Rs = supportRadius:
        phi = 1 - 30 xi^2 - 10 xi^3 + 45 xi^4 - 6 xi^5 - 60 xi^3 log xi  for xi < 1, 0 beyond.
    The log terms are taken as 0 at xi = 0 (their limit): phi(0) = 1.

Usage
    \verbatim
    kernel          CTPSC2a;
    supportRadius   11;
    \endverbatim

SourceFiles
    CTPSC2a.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CTPSC2a_H
#define rbfq_CTPSC2a_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class CTPSC2a
:
    public CompactKernel
{
    // Private Member Functions

        //- phi as a function of xi, for 0 <= xi < 1
        inline double ofXi(double xi) const
        {
            const double lg = xi > 0 ? std::log(xi) : 0;
            return 1 + xi*xi*(-30 + xi*(-10 + xi*(45 - 6*xi)) - 60*xi*lg);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC2a";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC2a(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "CTPSC2a"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
