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
    public CompactKernel
{
    // Private Member Functions

        //- phi as a function of xi, for 0 <= xi < 1
        inline double ofXi(double xi) const
        {
            const double t = 1 - xi;
            const double t2 = t*t;
            return t2*t2*t2*((35.0/3.0*xi + 6)*xi + 1);
        }


public:

    //- The registered name
    static std::string typeName()
    {
        return "WendlandC4";
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit WendlandC4(const KernelParameters& params);


    // Member Functions

        //- phi at distance r
        double value(double r) const override;

        //- The batched form (inlined loop)
        void values(const double* r, double* phi, int n) const override;

        //- "WendlandC4"
        std::string name() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
