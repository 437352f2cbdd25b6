/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MirrorPlane.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MirrorPlane::MirrorPlane()
:
    normal_(Vec3::Zero()),
    origin_(Vec3::Zero())
{}


rbfq::MirrorPlane::MirrorPlane(const Vec3& normal, const Vec3& origin)
:
    normal_(normal),
    origin_(origin)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::Vec3 rbfq::MirrorPlane::point(const Vec3& x) const
{
    const double h = distance(x);
    return x - 2*h*normal_;
}


rbfq::Vec3 rbfq::MirrorPlane::displacement(const Vec3& d) const
{
    return d - 2*normal_*normal_.dot(d);
}


rbfq::RigidMotion rbfq::MirrorPlane::motion(const RigidMotion& m) const
{
    const Vec3& n = normal_;
    const Vec3& o = origin_;
    auto reflect = [&](const Vec3& x)
    {
        return Vec3(x - 2*n*n.dot(x - o));
    };
    const Vec3 u(m.rotation.vec());
    const Vec3 uReflected(u - 2*n*n.dot(u));
    const Eigen::Quaterniond q
    (
        m.rotation.w(), -uReflected.x(), -uReflected.y(), -uReflected.z()
    );
    // The translation of S m S: its image of the origin (R' 0 = 0)
    const Vec3 t(reflect(m.apply(reflect(Vec3::Zero()))));
    return RigidMotion(q, t);
}

// ************************************************************************* //
