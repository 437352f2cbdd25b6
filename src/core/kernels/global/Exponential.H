/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::Exponential

Description
    Global kernel exponential: phi(r) = exp(-eps r), eps = shapeParameter.

Usage
    \verbatim
    kernel          exponential;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    Exponential.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Exponential_H
#define rbfq_Exponential_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class Exponential
:
    public GlobalKernelOf<Exponential>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "exponential";
    }

    //- phi(r) for the shape parameter eps
    static double phiOf(double eps, double r)
    {
        return std::exp(-eps*r);
    }

    //- The same for Eigen arrays (GlobalKernelOf::values)
    template<class R, class Phi>
    static void phiOfArray(double eps, const R& r, Phi& phi)
    {
        phi = (-eps*r).exp();
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Exponential(const KernelParameters& params)
        :
            GlobalKernelOf<Exponential>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
