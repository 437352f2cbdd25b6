/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CTPSC2b

Description
    Compact kernel CTPSC2b, xi = r/Rs, Rs = supportRadius:
        phi = 1 - 20 xi^2 + 80 xi^3 - 45 xi^4 - 16 xi^5 + 60 xi^4 log xi  for xi < 1, 0 beyond.
    The log terms are taken as 0 at xi = 0 (their limit): phi(0) = 1.

Usage
    \verbatim
    kernel          CTPSC2b;
    supportRadius   11;
    \endverbatim

SourceFiles
    CTPSC2b.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CTPSC2b_H
#define rbfq_CTPSC2b_H

#include "CompactKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class CTPSC2b
:
    public CompactLogKernelOf<CTPSC2b>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC2b";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double lg = xi > 0 ? std::log(xi) : 0;
        return 1 + xi*xi*(-20 + xi*(80 + xi*(-45 - 16*xi)) + 60*xi*xi*lg);
    }

    //- The same for Eigen arrays: phi = the formula of xi and lg = log xi
    //  (0 at xi = 0), for 0 <= xi < 1 (CompactLogKernelOf::values)
    template<class Xi, class Lg, class Phi>
    static void ofXiArray(const Xi& xi, const Lg& lg, Phi& phi)
    {
        phi =
            1
          + xi.square()
           *(-20 + xi*(80 + xi*(-45 - 16*xi)) + 60*xi.square()*lg);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC2b(const KernelParameters& params)
        :
            CompactLogKernelOf<CTPSC2b>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
