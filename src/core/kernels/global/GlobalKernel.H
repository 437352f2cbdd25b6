/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::kernels::GlobalKernel

Description
    Base of the global kernels with a shape parameter eps: phi is a
    function of eps r, nonzero everywhere.  Checks the shape parameter
    (finite, positive) and keeps it.

    Conditioning: the system matrix of these kernels gets (exponentially)
    worse as eps times the smallest centre spacing goes to zero; a larger eps
    conditions better but makes the kernel narrower.

SourceFiles
    GlobalKernel.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_GlobalKernel_H
#define rbfq_GlobalKernel_H

#include "Kernel.H"

namespace rbfq
{
namespace kernels
{

class GlobalKernel
:
    public Kernel
{
protected:

    // Protected data

        //- Shape parameter eps
        const double eps_;


    // Protected constructors

        //- Construct, checking params.shapeParameter for the named kernel
        GlobalKernel(const std::string& kernelName, const KernelParameters&);


public:

    // Member Functions

        //- "shapeParameter"
        std::string parameterName() const override;

        //- The shape parameter
        double parameter() const override;

        //- The shape parameter
        double shapeParameter() const
        {
            return eps_;
        }
};

} // End namespace kernels
} // End namespace rbfq

#endif

// ************************************************************************* //
