/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CTPSC1

Description
    Compact kernel CTPSC1, xi = r/Rs, Rs = supportRadius:
        phi = 1 + 80/3 xi^2 - 40 xi^3 + 15 xi^4 - 8/3 xi^5 + 20 xi^2 log xi  for xi < 1, 0 beyond.
    The log terms are taken as 0 at xi = 0 (their limit): phi(0) = 1.

Usage
    \verbatim
    kernel          CTPSC1;
    supportRadius   11;
    \endverbatim

SourceFiles
    CTPSC1.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CTPSC1_H
#define rbfq_CTPSC1_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class CTPSC1
:
    public CompactKernel
{
    // Private Member Functions

        //- phi as a function of xi, for 0 <= xi < 1
        inline double ofXi(double xi) const
        {
            const double lg = xi > 0 ? std::log(xi) : 0;
            return
                1
              + xi*xi
               *(80.0/3.0 + xi*(-40 + xi*(15 - 8.0/3.0*xi)) + 20*lg);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC1";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC1(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (vectorized Eigen array expression; agrees
        //  with value() to round-off)
        void values(const double* r, double* phi, int n) const override;

        //- "CTPSC1"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
