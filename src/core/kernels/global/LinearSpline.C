/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "LinearSpline.H"

#include <Eigen/Core>

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_KERNEL(rbfq::kernels::LinearSpline)


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::kernels::LinearSpline::LinearSpline(const KernelParameters&)
:
    Kernel(std::numeric_limits<double>::infinity())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::kernels::LinearSpline::value(double r) const
{
    return phiOf(r);
}


void rbfq::kernels::LinearSpline::values
(
    const double* r,
    double* phi,
    int n
) const
{
    const Eigen::Map<const Eigen::ArrayXd> x(r, n);
    Eigen::Map<Eigen::ArrayXd> p(phi, n);
    p = x;
}


std::string rbfq::kernels::LinearSpline::name() const
{
    return typeName();
}


std::string rbfq::kernels::LinearSpline::parameterName() const
{
    return "";
}


double rbfq::kernels::LinearSpline::parameter() const
{
    return 0;
}


bool rbfq::kernels::LinearSpline::conditionallyPositiveDefinite() const
{
    return true;
}

// ************************************************************************* //
