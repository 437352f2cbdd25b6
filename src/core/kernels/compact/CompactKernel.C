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
    // No division by 0 (a trapped floating-point exception under
    // OpenFOAM's FOAM_SIGFPE, not the error below)
    invRs_(params.supportRadius > 0 ? 1.0/params.supportRadius : 0)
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
