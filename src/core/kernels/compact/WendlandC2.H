/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::WendlandC2

Description
    Compact kernel WendlandC2, xi = r/Rs, Rs = supportRadius:
        phi = (1 - xi)^4 (4 xi + 1)  for xi < 1, 0 beyond.

Usage
    \verbatim
    kernel          WendlandC2;
    supportRadius   11;
    \endverbatim

SourceFiles
    WendlandC2.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC2_H
#define rbfq_WendlandC2_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class WendlandC2
:
    public CompactKernelOf<WendlandC2>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "WendlandC2";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double t = 1 - xi;
        const double t2 = t*t;
        return t2*t2*(4*xi + 1);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit WendlandC2(const KernelParameters& params)
        :
            CompactKernelOf<WendlandC2>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
