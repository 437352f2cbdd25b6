/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

InNamespace
    rbfq::twist

Description
    Rigid motions as twists (screw coordinates): the pair (omega, v) whose
    exponential is the motion

        x -> R(omega) x + V(omega) v,
        V(omega) = I + (1 - cos t)/t^2 [omega]x + (t - sin t)/t^3 [omega]x^2,

    t = |omega|, R(omega) the rotation by t about omega/t.  omega is the
    rotation vector; for a turn by t about the line through p with axis n
    (and a slide h along it), v = -omega x p + (h/t) omega.  Twists change
    LINEARLY under a change of origin (v -> v + s x omega for a shift s),
    which is why a linear interpolation of twists does not depend on where
    the origin is.

    Branches.  omega + 2 pi k n (k integer) is the same rotation: the
    branch is chosen closest to the previous step's rotation vector, so
    that a rotation goes on continuously past 180 degrees, and v is solved
    for that branch.  At t = 2 pi k (a whole number of turns) V is singular
    across the axis and v's part there is undetermined (any line through
    the axis gives the same motion): it is regularized towards the previous
    step's v, which changes v only by about (1e-8)^2 / (2 sin(t/2)/t)^2
    relative elsewhere.

SourceFiles
    Twist.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Twist_H
#define rbfq_Twist_H

#include "rbfqTypes.H"

#include <Eigen/Geometry>

namespace rbfq
{
namespace twist
{

//- The rotation vector of q on the branch closest to previous
Vec3 rotationVector(const Eigen::Quaterniond& q, const Vec3& previous);

//- The v of the twist with rotation vector omega whose exponential
//  translates by t (V(omega) v = t), regularized towards previous where
//  V is singular
Vec3 moment(const Vec3& omega, const Vec3& t, const Vec3& previous);

//- The displacement exp(omega, v) x - x of the point x
Vec3 displacement(const Vec3& omega, const Vec3& v, const Vec3& x);

} // End namespace twist
} // End namespace rbfq

#endif

// ************************************************************************* //
