/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MotionPlane

Description
    The plane a one-cell-thick 2D case moves in, or none (3D).  The plane
    is a coordinate plane: its normal is the empty direction of the mesh.

    Every position and displacement of a 2D case is handled in the plane
    through the origin (the empty component set to 0): the front and back
    points of a column project onto one position and get one in-plane
    displacement.  A rigid motion given about a point off that plane is
    moved there too (motion()): its translation is changed so that it
    moves the projected point as it moved the point itself in the plane,
    and its out-of-plane component is dropped.

    In 3D (no empty direction) every function returns its argument.

Usage
    \verbatim
    const rbfq::MotionPlane plane(2);        // z empty
    rbfq::Vec3 xp = plane.point(x);          // x with z = 0
    rbfq::RigidMotion mp = plane.motion(m, x0);
    \endverbatim

SourceFiles
    MotionPlane.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MotionPlane_H
#define rbfq_MotionPlane_H

#include "rbfqTypes.H"
#include "RigidMotion.H"

namespace rbfq
{

class MotionPlane
{
    // Private data

        //- The empty direction (0, 1 or 2), -1 in 3D
        int emptyDir_;


public:

    // Constructors

        //- No plane: a 3D case
        MotionPlane();

        //- The plane normal to the coordinate direction emptyDir (0, 1 or
        //  2; -1: none).  Throws InputError for another value.
        explicit MotionPlane(int emptyDir);


    // Member Functions

        //- A 2D case?
        bool planar() const { return emptyDir_ >= 0; }

        //- The empty direction, -1 in 3D
        int emptyDirection() const { return emptyDir_; }

        //- The unit normal of the plane (zero in 3D)
        Vec3 normal() const;

        //- The position in the plane: x with its empty component 0
        Vec3 point(const Vec3& x) const;

        //- Every row of a point or displacement array put in the plane
        void project(PointArray& rows) const;

        //- The rigid motion m of a point at x0, for the point's position in
        //  the plane: the same rotation, the translation that moves the
        //  projected point by m's in-plane displacement of x0, with no
        //  out-of-plane component
        RigidMotion motion(const RigidMotion& m, const Vec3& x0) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
