/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "GlobalKernel.H"

#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::GlobalKernel::GlobalKernel
(
    const std::string& kernelName,
    const KernelParameters& params
)
:
    Kernel(std::numeric_limits<double>::infinity()),
    eps_(params.shapeParameter)
{
    checkPositive(kernelName, "shapeParameter", eps_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::kernels::GlobalKernel::parameterName() const
{
    return "shapeParameter";
}


double rbfq::kernels::GlobalKernel::parameter() const
{
    return eps_;
}

// ************************************************************************* //
