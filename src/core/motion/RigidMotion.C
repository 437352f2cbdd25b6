/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RigidMotion.H"

#include <cmath>

namespace
{

//- A normalized copy; a zero or non-finite quaternion is an error
Eigen::Quaterniond unitQuaternion(const Eigen::Quaterniond& q)
{
    const double n = q.norm();
    if (!(n > 0) || !std::isfinite(n))
    {
        throw rbfq::NumericalError
        (
            "RigidMotion: the rotation quaternion is zero or not finite"
        );
    }
    return Eigen::Quaterniond(q.coeffs()/n);
}

} // End anonymous namespace


rbfq::RigidMotion::RigidMotion()
:
    rotation(Eigen::Quaterniond::Identity()),
    translation(Vec3::Zero())
{}


rbfq::RigidMotion::RigidMotion(const Eigen::Quaterniond& q, const Vec3& t)
:
    rotation(unitQuaternion(q)),
    translation(t)
{}


rbfq::RigidMotion rbfq::RigidMotion::identity()
{
    return RigidMotion();
}


rbfq::Vec3 rbfq::RigidMotion::apply(const Vec3& x) const
{
    return rotation*x + translation;
}


rbfq::Vec3 rbfq::RigidMotion::displacement(const Vec3& x0) const
{
    return apply(x0) - x0;
}


rbfq::RigidMotion rbfq::RigidMotion::compose(const RigidMotion& first) const
{
    // this(first(x)) = Q (Q1 x + T1) + T = (Q Q1) x + (Q T1 + T)
    return RigidMotion
    (
        rotation*first.rotation,
        rotation*first.translation + translation
    );
}


rbfq::RigidMotion rbfq::RigidMotion::inverse() const
{
    // x = Q x0 + T  ->  x0 = Q* x - Q* T
    const Eigen::Quaterniond qc = rotation.conjugate();
    return RigidMotion(qc, -(qc*translation));
}

// ************************************************************************* //
