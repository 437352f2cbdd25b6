/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MotionPlane.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MotionPlane::MotionPlane()
:
    emptyDir_(-1)
{}


rbfq::MotionPlane::MotionPlane(int emptyDir)
:
    emptyDir_(emptyDir)
{
    if (emptyDir < -1 || emptyDir > 2)
    {
        throw InputError
        (
            "emptyDirection",
            "MotionPlane: the empty direction must be 0, 1, 2 or -1 (none),"
            " not " + std::to_string(emptyDir)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::Vec3 rbfq::MotionPlane::normal() const
{
    Vec3 n(Vec3::Zero());
    if (planar())
    {
        n[emptyDir_] = 1;
    }
    return n;
}


rbfq::Vec3 rbfq::MotionPlane::point(const Vec3& x) const
{
    Vec3 p(x);
    if (planar())
    {
        p[emptyDir_] = 0;
    }
    return p;
}


void rbfq::MotionPlane::project(PointArray& rows) const
{
    if (planar())
    {
        rows.col(emptyDir_).setZero();
    }
}


rbfq::RigidMotion rbfq::MotionPlane::motion
(
    const RigidMotion& m,
    const Vec3& x0
) const
{
    RigidMotion mp(m);
    if (planar())
    {
        // m moves x0 to Q x0 + T; the projected point xp = x0 - r must go
        // to Q x0 + T - r, so T' = T + Q r - r
        const Vec3 xp(point(x0));
        mp.translation += mp.rotation*(x0 - xp) - (x0 - xp);
        mp.translation[emptyDir_] = 0;
    }
    return mp;
}

// ************************************************************************* //
