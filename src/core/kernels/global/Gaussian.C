/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Gaussian.H"

#include <Eigen/Core>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::Gaussian::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::Gaussian>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::Gaussian::Gaussian(const KernelParameters& params)
:
    GlobalKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::Gaussian::value(double r) const
{
    return phiOf(r);
}


void rbfq::kernels::Gaussian::values
(
    const double* r,
    double* phi,
    int n
) const
{
    // Eigen's vectorized exp, log, sqrt (std:: ones do not vectorize)
    const Eigen::Map<const Eigen::ArrayXd> x(r, n);
    Eigen::Map<Eigen::ArrayXd> p(phi, n);
    p = (-(eps_*x).square()).exp();
}


std::string rbfq::kernels::Gaussian::name() const
{
    return typeName();
}

// ************************************************************************* //
