/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::WedgeFrame

Description
    The meridional frame of an axisymmetric (wedge) mesh: its axis, and the
    map between the wedge and a one-cell-thick slab that the 2D path moves.

    A point x at axial coordinate a = (x - o).e, radius r and angle phi
    about the axis (phi = 0 on the wedge's centre plane) maps to the slab
    point

        s = m(x) = (a, r, R phi)

    with R the angle scale (e.g. the largest radius of the mesh), so that
    the two wedge planes become the slab's back and front (z = -R theta/2
    and R theta/2 for a wedge of angle theta) and the meridional plane is
    the slab's z = 0 plane.  The map is invertible:

        x = o + a e + r (cos(z/R) e1 + sin(z/R) e2)

    A displacement computed in the slab (its z component dropped) is put
    back with the point's own angle (physicalDisplacement()): a point on a
    wedge plane stays on it, to round-off, whatever its (a, r) becomes.

    Points closer to the axis than the axis tolerance are on the axis: their
    angle is taken as 0 and their radial displacement as 0, so that they
    stay on it.

    A rigid motion keeps an axisymmetric mesh axisymmetric when it maps the
    axis onto itself with its direction kept: a translation along the axis
    and a rotation about it (which changes no point's (a, r), so the slab
    sees none of it).  axisDeparture() measures how far a motion is from
    that.

Usage
    \verbatim
    rbfq::WedgeFrame w(n1, c1, n2, c2, inside, R, axisTol);
    rbfq::Vec3 s = w.toSlab(x);                 // (a, r, R phi)
    rbfq::Vec3 d = w.physicalDisplacement(x, ds);
    rbfq::Vec3 nm = w.meridional(x, n);         // (n.e, n.e_r, 0)
    \endverbatim

SourceFiles
    WedgeFrame.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WedgeFrame_H
#define rbfq_WedgeFrame_H

#include "rbfqTypes.H"

namespace rbfq
{

class WedgeFrame
{
    // Private data

        //- Whether this is a wedge frame at all
        bool active_;

        //- A point on the axis (the one closest to the coordinate origin)
        Vec3 origin_;

        //- The unit axis direction e
        Vec3 axis_;

        //- The unit radial direction of the centre plane (towards the mesh)
        Vec3 e1_;

        //- The unit normal of the centre plane: e2 = e x e1
        Vec3 e2_;

        //- The length R that multiplies the angle in the slab
        double angleScale_;

        //- Points closer than this to the axis are on it
        double axisTol_;


    // Private Member Functions

        //- The unit radial direction at x (e1 on the axis)
        Vec3 radial(const Vec3& x) const;


public:

    // Constructors

        //- No wedge: every function is undefined (active() is false)
        WedgeFrame();

        //- The frame of the wedge planes n1.x = c1 and n2.x = c2 (unit
        //  normals), with the centre plane's radial direction pointing at
        //  the point inside (a point of the mesh off the axis), the angle
        //  scale R > 0 and the axis tolerance.  Throws InputError when the
        //  planes are (nearly) parallel or inside is on the axis.
        WedgeFrame
        (
            const Vec3& n1,
            double c1,
            const Vec3& n2,
            double c2,
            const Vec3& inside,
            double angleScale,
            double axisTol
        );


    // Member Functions

        //- A wedge frame?
        bool active() const { return active_; }

        //- A point on the axis
        const Vec3& origin() const { return origin_; }

        //- The unit axis direction
        const Vec3& axis() const { return axis_; }

        //- The centre plane's radial direction
        const Vec3& e1() const { return e1_; }

        //- The centre plane's normal
        const Vec3& e2() const { return e2_; }

        //- The axis tolerance
        double axisTolerance() const { return axisTol_; }

        //- The radius of x
        double radius(const Vec3& x) const;

        //- Is x on the axis?
        bool onAxis(const Vec3& x) const { return radius(x) <= axisTol_; }

        //- The slab point of x: (a, r, R phi); phi = 0 on the axis
        Vec3 toSlab(const Vec3& x) const;

        //- The point of the slab point s
        Vec3 fromSlab(const Vec3& s) const;

        //- The slab displacement (da, dr, 0) of the point x moved by d
        Vec3 slabDisplacement(const Vec3& x, const Vec3& d) const;

        //- The displacement of the point x whose slab position moves by ds
        //  (its z component ignored): to its new (a, r) at its own angle.
        //  A point on the axis keeps r (it stays on the axis); ds = 0 gives
        //  exactly 0.
        Vec3 physicalDisplacement(const Vec3& x, const Vec3& ds) const;

        //- The vector v at x in the meridional frame: (v.e, v.e_r, 0).
        //  A normal of a boundary at x gives the normal of its meridional
        //  section (what a sliding constraint in the slab needs).
        Vec3 meridional(const Vec3& x, const Vec3& v) const;

        //- The distance of x1 from the half-plane through the axis and x0
        //  (x0's meridional half-plane; from the axis if x0 is on it): how
        //  far the move x0 -> x1 leaves x0's wedge plane
        double offWedge(const Vec3& x0, const Vec3& x1) const;

        //- How far a rigid motion is from keeping the axis, given the
        //  images o' and p' of origin() and origin() + length axis(): the
        //  largest of their distances from the axis and |p' - o' - length
        //  e| (a reversed or tilted axis).  0 (to round-off) for a
        //  translation along the axis and a rotation about it.
        double axisDeparture
        (
            const Vec3& originImage,
            const Vec3& axisPointImage,
            double length
        ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
