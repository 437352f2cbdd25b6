/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::CompactKernel

Description
    Base of the compactly supported kernels: phi is a function of
    xi = r/Rs for xi < 1 and zero for xi >= 1 (every formula is zero at
    xi = 1, so phi is continuous there).  Checks the support radius
    (finite, positive) and keeps it.

    The thesis's rule for a minimal Rs: the largest distance from any mesh
    point to its closest boundary point.  With Rs larger than the domain the
    kernel acts globally; conditioning worsens as Rs over the smallest
    centre spacing grows, but only algebraically.

SourceFiles
    CompactKernel.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CompactKernel_H
#define rbfq_CompactKernel_H

#include "Kernel.H"

namespace rbfq
{
namespace kernels
{

class CompactKernel
:
    public Kernel
{
protected:

    // Protected data

        //- 1/Rs
        const double invRs_;


    // Protected constructors

        //- Construct, checking params.supportRadius for the named kernel
        CompactKernel(const std::string& kernelName, const KernelParameters&);


public:

    // Member Functions

        //- "supportRadius"
        std::string parameterName() const override;

        //- The support radius
        double parameter() const override;
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
