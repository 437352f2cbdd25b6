/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::WendlandC4

Description
    Compact kernel WendlandC4, xi = r/Rs, Rs = supportRadius:
        phi = (1 - xi)^6 (35/3 xi^2 + 6 xi + 1)  for xi < 1, 0 beyond.

Usage
    \verbatim
    kernel          WendlandC4;
    supportRadius   11;
    \endverbatim

SourceFiles
    WendlandC4.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC4_H
#define rbfq_WendlandC4_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class WendlandC4
:
    public CompactKernelOf<WendlandC4>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "WendlandC4";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double t = 1 - xi;
        const double t2 = t*t;
        return t2*t2*t2*((35.0/3.0*xi + 6)*xi + 1);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit WendlandC4(const KernelParameters& params)
        :
            CompactKernelOf<WendlandC4>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
