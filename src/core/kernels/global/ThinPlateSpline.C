/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "ThinPlateSpline.H"

#include <Eigen/Core>

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_KERNEL(rbfq::kernels::ThinPlateSpline)


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::ThinPlateSpline::ThinPlateSpline(const KernelParameters&)
:
    Kernel(std::numeric_limits<double>::infinity())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::ThinPlateSpline::value(double r) const
{
    return phiOf(r);
}


void rbfq::kernels::ThinPlateSpline::values
(
    const double* r,
    double* phi,
    int n
) const
{
    // Eigen's vectorized exp, log, sqrt (std:: ones do not vectorize)
    const Eigen::Map<const Eigen::ArrayXd> x(r, n);
    Eigen::Map<Eigen::ArrayXd> p(phi, n);
    p = (x > 0).select(x.square()*x.log(), 0.0);
}


std::string rbfq::kernels::ThinPlateSpline::name() const
{
    return typeName();
}


std::string rbfq::kernels::ThinPlateSpline::parameterName() const
{
    return "";
}


double rbfq::kernels::ThinPlateSpline::parameter() const
{
    return 0;
}


bool rbfq::kernels::ThinPlateSpline::conditionallyPositiveDefinite() const
{
    return true;
}

// ************************************************************************* //
