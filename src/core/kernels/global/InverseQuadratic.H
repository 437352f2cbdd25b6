/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::InverseQuadratic

Description
    Global kernel inverseQuadratic: phi(r) = 1/(1 + (eps r)^2), eps = shapeParameter.

Usage
    \verbatim
    kernel          inverseQuadratic;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    InverseQuadratic.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_InverseQuadratic_H
#define rbfq_InverseQuadratic_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class InverseQuadratic
:
    public GlobalKernelOf<InverseQuadratic>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "inverseQuadratic";
    }

    //- phi(r) for the shape parameter eps
    static double phiOf(double eps, double r)
    {
        const double s = eps*r;
        return 1/(1 + s*s);
    }

    //- The same for Eigen arrays (GlobalKernelOf::values)
    template<class R, class Phi>
    static void phiOfArray(double eps, const R& r, Phi& phi)
    {
        phi = (1 + (eps*r).square()).inverse();
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit InverseQuadratic(const KernelParameters& params)
        :
            GlobalKernelOf<InverseQuadratic>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
