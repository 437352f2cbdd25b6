/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::InverseMultiquadric

Description
    Global kernel inverseMultiquadric: phi(r) = 1/sqrt(1 + (eps r)^2), eps = shapeParameter.

Usage
    \verbatim
    kernel          inverseMultiquadric;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    InverseMultiquadric.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_InverseMultiquadric_H
#define rbfq_InverseMultiquadric_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class InverseMultiquadric
:
    public GlobalKernelOf<InverseMultiquadric>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "inverseMultiquadric";
    }

    //- phi(r) for the shape parameter eps
    static double phiOf(double eps, double r)
    {
        const double s = eps*r;
        return 1/std::sqrt(1 + s*s);
    }

    //- The same for Eigen arrays (GlobalKernelOf::values)
    template<class R, class Phi>
    static void phiOfArray(double eps, const R& r, Phi& phi)
    {
        phi = (1 + (eps*r).square()).sqrt().inverse();
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit InverseMultiquadric(const KernelParameters& params)
        :
            GlobalKernelOf<InverseMultiquadric>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
