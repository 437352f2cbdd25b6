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
    public CompactLogKernelOf<CTPSC1>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC1";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double lg = xi > 0 ? std::log(xi) : 0;
        return
            1
          + xi*xi
           *(80.0/3.0 + xi*(-40 + xi*(15 - 8.0/3.0*xi)) + 20*lg);
    }

    //- The same for Eigen arrays: phi = the formula of xi and lg = log xi
    //  (0 at xi = 0), for 0 <= xi < 1 (CompactLogKernelOf::values)
    template<class Xi, class Lg, class Phi>
    static void ofXiArray(const Xi& xi, const Lg& lg, Phi& phi)
    {
        phi =
            1
          + xi.square()
           *(80.0/3.0 + xi*(-40 + xi*(15 - 8.0/3.0*xi)) + 20*lg);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC1(const KernelParameters& params)
        :
            CompactLogKernelOf<CTPSC1>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
