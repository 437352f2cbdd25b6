/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::WendlandC6

Description
    Compact kernel WendlandC6, xi = r/Rs, Rs = supportRadius:
        phi = (1 - xi)^8 (32 xi^3 + 25 xi^2 + 8 xi + 1)  for xi < 1, 0 beyond.

Usage
    \verbatim
    kernel          WendlandC6;
    supportRadius   11;
    \endverbatim

SourceFiles
    WendlandC6.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC6_H
#define rbfq_WendlandC6_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class WendlandC6
:
    public CompactKernelOf<WendlandC6>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "WendlandC6";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double t = 1 - xi;
        const double t4 = (t*t)*(t*t);
        return t4*t4*(((32*xi + 25)*xi + 8)*xi + 1);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit WendlandC6(const KernelParameters& params)
        :
            CompactKernelOf<WendlandC6>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
