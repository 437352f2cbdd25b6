/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::Gaussian

Description
    Global kernel Gaussian: phi(r) = exp(-(eps r)^2), eps = shapeParameter.

Usage
    \verbatim
    kernel          Gaussian;
    shapeParameter  0.5;
    \endverbatim

SourceFiles
    Gaussian.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Gaussian_H
#define rbfq_Gaussian_H

#include "GlobalKernel.H"

#include <cmath>

namespace rbfq
{
namespace kernels
{

class Gaussian
:
    public GlobalKernelOf<Gaussian>
{
public:

    //- The registered name
    static std::string typeName()
    {
        return "Gaussian";
    }

    //- phi(r) for the shape parameter eps
    static double phiOf(double eps, double r)
    {
        const double s = eps*r;
        return std::exp(-s*s);
    }

    //- The same for Eigen arrays (GlobalKernelOf::values)
    template<class R, class Phi>
    static void phiOfArray(double eps, const R& r, Phi& phi)
    {
        phi = (-(eps*r).square()).exp();
    }


    // Constructors

        //- Construct from the parameters (InputError if the one it reads is
        //  invalid)
        explicit Gaussian(const KernelParameters& params)
        :
            GlobalKernelOf<Gaussian>(params)
        {}
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
