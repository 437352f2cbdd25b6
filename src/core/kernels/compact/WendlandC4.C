/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WendlandC4.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::WendlandC4::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::WendlandC4>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::WendlandC4::WendlandC4(const KernelParameters& params)
:
    CompactKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::WendlandC4::value(double r) const
{
    const double xi = r*invRs_;
    return xi < 1 ? ofXi(xi) : 0;
}


void rbfq::kernels::WendlandC4::values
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


std::string rbfq::kernels::WendlandC4::name() const
{
    return typeName();
}

// ************************************************************************* //
