/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Multiquadric.H"

#include <Eigen/Core>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{

//- Self-registration in the kernel table
const rbfq::Kernel::registry::Registration addToKernels
(
    rbfq::kernels::Multiquadric::typeName(),
    &rbfq::Kernel::make<rbfq::kernels::Multiquadric>
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::Multiquadric::Multiquadric(const KernelParameters& params)
:
    GlobalKernel(typeName(), params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::Multiquadric::value(double r) const
{
    return phiOf(r);
}


void rbfq::kernels::Multiquadric::values
(
    const double* r,
    double* phi,
    int n
) const
{
    // Eigen's vectorized exp, log, sqrt (std:: ones do not vectorize)
    const Eigen::Map<const Eigen::ArrayXd> x(r, n);
    Eigen::Map<Eigen::ArrayXd> p(phi, n);
    p = (1 + (eps_*x).square()).sqrt();
}


std::string rbfq::kernels::Multiquadric::name() const
{
    return typeName();
}


bool rbfq::kernels::Multiquadric::conditionallyPositiveDefinite() const
{
    return true;
}

// ************************************************************************* //
