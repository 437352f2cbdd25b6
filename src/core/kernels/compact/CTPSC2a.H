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
    public CompactLogKernelOf<CTPSC2a>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "CTPSC2a";
    }

    //- phi as a function of xi, for 0 <= xi < 1
    static double ofXi(double xi)
    {
        const double lg = xi > 0 ? std::log(xi) : 0;
        return 1 + xi*xi*(-30 + xi*(-10 + xi*(45 - 6*xi)) - 60*xi*lg);
    }

    //- The same for Eigen arrays: phi = the formula of xi and lg = log xi
    //  (0 at xi = 0), for 0 <= xi < 1 (CompactLogKernelOf::values)
    template<class Xi, class Lg, class Phi>
    static void ofXiArray(const Xi& xi, const Lg& lg, Phi& phi)
    {
        phi = 1 + xi.square()*(-30 + xi*(-10 + xi*(45 - 6*xi)) - 60*xi*lg);
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit CTPSC2a(const KernelParameters& params)
        :
            CompactLogKernelOf<CTPSC2a>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
