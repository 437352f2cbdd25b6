/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "CTPSC2a.H"

#include <Eigen/Core>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::CTPSC2a::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::CTPSC2a>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::CTPSC2a::CTPSC2a(const KernelParameters& params)
:
    CompactKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::CTPSC2a::value(double r) const
{
    const double xi = r*invRs_;
    return xi < 1 ? ofXi(xi) : 0;
}


void rbfq::kernels::CTPSC2a::values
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
            1 + xi.square()*(-30 + xi*(-10 + xi*(45 - 6*xi)) - 60*xi*lg),
            0.0
        );
}


std::string rbfq::kernels::CTPSC2a::name() const
{
    return typeName();
}

// ************************************************************************* //
