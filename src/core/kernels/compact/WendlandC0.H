/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::WendlandC0

Description
    Compact kernel WendlandC0, xi = r/Rs, Rs = supportRadius:
        phi = (1 - xi)^2  for xi < 1, 0 beyond.

Usage
    \verbatim
    kernel          WendlandC0;
    supportRadius   11;
    \endverbatim

SourceFiles
    WendlandC0.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC0_H
#define rbfq_WendlandC0_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class WendlandC0
:
    public CompactKernelOf<WendlandC0>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "WendlandC0";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double t = 1 - xi;
        return t*t;
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit WendlandC0(const KernelParameters& params)
        :
            CompactKernelOf<WendlandC0>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
