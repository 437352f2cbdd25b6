/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "CompactKernel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::CompactKernel::CompactKernel
(
    const std::string& kernelName,
    const KernelParameters& params
)
:
    Kernel(params.supportRadius),
    invRs_(1.0/params.supportRadius)
{
    // Thrown before anything uses invRs_
    checkPositive(kernelName, "supportRadius", params.supportRadius);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::kernels::CompactKernel::parameterName() const
{
    return "supportRadius";
}


double rbfq::kernels::CompactKernel::parameter() const
{
    return supportRadius();
}

// ************************************************************************* //
