/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Twist.H"

#include <cmath>

// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * * //

namespace
{

const double twoPi = 2*M_PI;

//- Regularization of V's inverse across the axis (squared below)
const double epsilon = 1e-8;

//- Rotation vectors shorter than this are the identity
const double tiny = 1e-300;

//- sin(t)/t and (1 - cos t)/t, accurate for small t
void coefficients(double t, double& a, double& b)
{
    if (t < 1e-8)
    {
        a = 1 - t*t/6;
        b = t/2;
    }
    else
    {
        const double s = std::sin(0.5*t);
        a = std::sin(t)/t;
        b = 2*s*s/t;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

rbfq::Vec3 rbfq::twist::rotationVector
(
    const Eigen::Quaterniond& qIn,
    const Vec3& previous
)
{
    Eigen::Quaterniond q(qIn.normalized());
    if (q.w() < 0)
    {
        q.coeffs() = -q.coeffs();
    }
    const Vec3 u(q.x(), q.y(), q.z());
    const double s = u.norm();

    if (s < 1e-15)
    {
        // The identity: a whole number of turns about previous's axis
        const double p = previous.norm();
        if (p < tiny)
        {
            return Vec3::Zero();
        }
        const double k = std::round(p/twoPi);
        return (k*twoPi/p)*previous;
    }

    // Principal angle in [0, pi] about n; the branches are (t0 + 2 pi k) n
    const double t0 = 2*std::atan2(s, q.w());
    const Vec3 n(u/s);
    const double k = std::round((n.dot(previous) - t0)/twoPi);
    return (t0 + k*twoPi)*n;
}


rbfq::Vec3 rbfq::twist::moment
(
    const Vec3& omega,
    const Vec3& t,
    const Vec3& previous
)
{
    const double theta = omega.norm();
    if (theta < tiny)
    {
        return t;
    }
    const Vec3 n(omega/theta);
    double a, b;
    coefficients(theta, a, b);

    // Along the axis V is the identity; across it V = a I + b [n]x, whose
    // (regularized) inverse is (a I - b [n]x)/(a^2 + b^2 + eps^2)
    const Vec3 tAxis(n.dot(t)*n);
    const Vec3 tAcross(t - tAxis);
    const Vec3 pAcross(previous - n.dot(previous)*n);
    const double eps2 = epsilon*epsilon;
    const Vec3 vAcross
    (
        (a*tAcross - b*n.cross(tAcross) + eps2*pAcross)/(a*a + b*b + eps2)
    );
    return tAxis + vAcross;
}


rbfq::Vec3 rbfq::twist::displacement
(
    const Vec3& omega,
    const Vec3& v,
    const Vec3& x
)
{
    const double theta = omega.norm();
    if (theta < tiny)
    {
        return v;
    }
    const Vec3 n(omega/theta);
    double a, b;
    coefficients(theta, a, b);

    // (R - I) x = sin t n x x + (1 - cos t) n x (n x x)
    const Vec3 nx(n.cross(x));
    const Vec3 rx(std::sin(theta)*nx + (theta*b)*n.cross(nx));

    // V v = v_axis + a v_across + b n x v_across
    const Vec3 vAxis(n.dot(v)*n);
    const Vec3 vAcross(v - vAxis);
    return rx + vAxis + a*vAcross + b*n.cross(vAcross);
}

// ************************************************************************* //
