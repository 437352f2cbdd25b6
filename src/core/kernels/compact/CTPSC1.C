/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "CTPSC1.H"

#include <Eigen/Core>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::CTPSC1::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::CTPSC1>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::CTPSC1::CTPSC1(const KernelParameters& params)
:
    CompactKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::CTPSC1::value(double r) const
{
    const double xi = r*invRs_;
    return xi < 1 ? ofXi(xi) : 0;
}


void rbfq::kernels::CTPSC1::values
(
    const double* r,
    double* phi,
    int n
) const
{
    // Eigen's vectorized exp, log, sqrt (std:: ones do not vectorize)
    const Eigen::Map<const Eigen::ArrayXd> x(r, n);
    Eigen::Map<Eigen::ArrayXd> p(phi, n);
    const auto xi = x*invRs_;
    const auto lg = (xi > 0).select(xi.log(), 0.0);
    p =
        (xi < 1).select
        (
            1
          + xi.square()
           *(80.0/3.0 + xi*(-40 + xi*(15 - 8.0/3.0*xi)) + 20*lg),
            0.0
        );
}


std::string rbfq::kernels::CTPSC1::name() const
{
    return typeName();
}

// ************************************************************************* //
