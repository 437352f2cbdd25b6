/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MirrorPlane

Description
    A symmetry plane across which the centres of a half-model are mirrored,
    so that the interpolated motion is symmetric about it: a half-model
    moves as the whole model would.  Or none (no mirroring).

    The reflection is S x = x - 2 n (n . (x - o)), n the unit normal and o
    a point of the plane.  A displacement d reflects as d - 2 n (n . d); a
    rigid motion m as S m S, whose rotation is m's reflected: the
    quaternion's vector part reflected and negated (a reflection reverses
    the sense of turning).

Usage
    \verbatim
    const rbfq::MirrorPlane mirror(n, o);
    rbfq::Vec3 image = mirror.point(x);
    rbfq::RigidMotion mImage = mirror.motion(m);
    \endverbatim

SourceFiles
    MirrorPlane.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MirrorPlane_H
#define rbfq_MirrorPlane_H

#include "rbfqTypes.H"
#include "RigidMotion.H"

namespace rbfq
{

class MirrorPlane
{
    // Private data

        //- Unit normal (zero: no plane)
        Vec3 normal_;

        //- A point on the plane
        Vec3 origin_;


public:

    // Constructors

        //- No plane: nothing is mirrored
        MirrorPlane();

        //- The plane through origin with the given unit normal (a zero
        //  normal: no plane)
        MirrorPlane(const Vec3& normal, const Vec3& origin);


    // Member Functions

        //- Is there a plane?
        bool active() const { return normal_.squaredNorm() > 0; }

        //- Unit normal (zero: no plane)
        const Vec3& normal() const { return normal_; }

        //- The point on the plane
        const Vec3& origin() const { return origin_; }

        //- Signed distance of x from the plane
        double distance(const Vec3& x) const { return normal_.dot(x - origin_); }

        //- The mirror image of a position
        Vec3 point(const Vec3& x) const;

        //- The mirror image of a displacement
        Vec3 displacement(const Vec3& d) const;

        //- The mirror image S m S of a rigid motion
        RigidMotion motion(const RigidMotion& m) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
