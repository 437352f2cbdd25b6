/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CTPSC0

Description
    Compact kernel CTPSC0, xi = r/Rs, Rs = supportRadius:
        phi = (1 - xi)^5  for xi < 1, 0 beyond.

Usage
    \verbatim
    kernel          CTPSC0;
    supportRadius   11;
    \endverbatim

SourceFiles
    CTPSC0.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CTPSC0_H
#define rbfq_CTPSC0_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class CTPSC0
:
    public CompactKernelOf<CTPSC0>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC0";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double t = 1 - xi;
        const double t2 = t*t;
        return t2*t2*t;
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC0(const KernelParameters& params)
        :
            CompactKernelOf<CTPSC0>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
