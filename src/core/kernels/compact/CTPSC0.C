/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "CTPSC0.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::CTPSC0::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::CTPSC0>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::CTPSC0::CTPSC0(const KernelParameters& params)
:
    CompactKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::CTPSC0::value(double r) const
{
    const double xi = r*invRs_;
    return xi < 1 ? ofXi(xi) : 0;
}


void rbfq::kernels::CTPSC0::values
(
    const double* r,
    double* phi,
    int n
) const
{
    for (int i = 0; i < n; ++i)
    {
        const double xi = r[i]*invRs_;
        phi[i] = xi < 1 ? ofXi(xi) : 0;
    }
}


std::string rbfq::kernels::CTPSC0::name() const
{
    return typeName();
}

// ************************************************************************* //
