/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RigidMotionRbfMethod

Description
    Method rigidMotionRbf (doc/method.md): the rigid motions of the
    centres themselves are interpolated, and every point moves by the rigid
    motion interpolated at it.

    Each centre's quaternion Q_j and translation T_j (x -> Q x Q* + T) are
    written as a twist xi_j = (omega_j, v_j) (see Twist.H): omega_j the
    rotation vector, on the branch continuous in time, and v_j the moment
    with V(omega_j) v_j = T_j.  The six components are interpolated with
    the RBF (one fit with six right-hand sides, three in 2D, where only the
    rotation about the plane's normal and the in-plane moment are not
    zero), and a point x0 moves to exp(xi(x0)) x0.

    Why twists, rather than rotation vectors with a translation about some
    origin, or dual-quaternion blending:
      - a twist changes linearly with the origin, and RBF interpolation is
        linear in the data, so the interpolated motion does not depend on
        where the origin is (no pivot to choose);
      - a body turning about its own hinge or centre gives the twist of a
        turn about that line, and a fraction of it is a smaller turn about
        the same line: cells near a rotating body turn with it rigidly and
        the twist spreads smoothly into the mesh, instead of the chords of
        an interpolated displacement that shrink and shear cells;
      - rotation vectors have no limit on the angle: a body turned by a
        full turn or more, inside a fixed outer boundary, is a smooth spiral
        of the mesh, where a normalized blend of quaternions (or dual
        quaternions) degenerates at 360 degrees (q and -q);
      - no closest point is involved: the field is as smooth as the RBF, with
        any number of bodies moving differently and beside fixed walls;
      - a pure translation is exactly the rbf method.

    Bodies close to one another that turn differently (a slat or a flap a
    few thousandths of a chord from the main element) would give rotation
    data that jump across the gap, and the RBF fit of a jump oscillates:
    within rotationTaper of another body that turns differently, each
    centre hands the interpolation only a share of its rotation, with the
    translation that keeps its own motion exact (RotationTaper.H).

    The twists are taken about the centre of the centres' bounding box,
    which moves with the case: the arithmetic, not only the mathematics, is
    then the same for a shifted case.

    Properties (unit-tested): the centres' motions are reproduced exactly;
    shifting the whole case with its motion gives the same relative motion;
    with the polynomial (the default for this method), a motion common to
    all centres moves every point rigidly to round-off.

    Far from the moving bodies, where the twists of bodies that turn
    differently mix (a slat and flaps beside a fixed main element, the
    sections of a bending flag), the mixture acts through the lever arm to
    their pivots and moves cells that the rbf method would leave nearly
    still.  With rotationReach
    R, a point at distance D from the closest moving centre takes the
    share

        s = 1 - (1 - r(D)) m,   r(D) = 1 up to R, smoothly (C1) to 0 at 3 R,

    of the interpolated twist and 1 - s of the rbf interpolation of the
    displacements (the twist (s omega, s v + (1 - s) d)), with m in [0, 1]
    how far the rotations of the moving bodies differ: the largest
    difference between two bodies' mean rotations, or between a centre's
    rotation and its own body's mean (a body that bends), over 1 degree,
    capped at 1.  So a single rigid body, or rigid bodies that turn alike,
    move exactly as without it (m = 0: the leaf, a whole airfoil
    turning); s is 1 at every moving centre and the static
    centres do not move in either field, so the boundary is still
    reproduced exactly; s depends on reference distances and differences
    of rotations only: origin-independent, the same in parallel, after a
    restart, and continuous in time.

    Continuity in time: the branch of each centre's rotation is chosen
    closest to its previous step's, so a rotation goes past 180 degrees
    without a flip.  That is the method's only memory (state()): the motion
    itself is computed from the reference and the current boundary, and the
    state is written with each time so that a restart goes on on the same
    branch.

SourceFiles
    RigidMotionRbfMethod.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RigidMotionRbfMethod_H
#define rbfq_RigidMotionRbfMethod_H

#include "MotionMethod.H"
#include "RotationTaper.H"

namespace rbfq
{

class RigidMotionRbfMethod
:
    public MotionMethod
{
    // Private data

        //- Origin of the twists: the centre of the centres' bounding box
        //  (it moves with the case, so that shifting the case changes
        //  nothing, not even the round-off)
        Vec3 origin_;

        //- Reference positions of the centres
        PointArray centres_;

        //- The share of its rotation each centre keeps near another body
        RotationTaper taper_;

        //- Rotation vector of every centre at the last step (its full
        //  rotation, before the taper: the branch to follow)
        std::vector<Vec3> omega_;

        //- Twist moment of every centre at the last step (about origin_,
        //  of the tapered motion)
        std::vector<Vec3> moment_;

        //- Scratch: this step's rotation vectors and shares
        std::vector<Vec3> omegaNow_;
        std::vector<double> alpha_;

        //- Scratch: the interpolated components at the points
        RowMatrix field_;

        //- rotationReach (0: off)
        double reach_;

        //- Per point: the share of the interpolated rigid motion it takes
        //  where the moving bodies turn differently (1 within reach_ of
        //  the moving centres, falling smoothly to 0 at three times it);
        //  the rest is the rbf method's displacement.  Empty: 1 everywhere.
        std::vector<double> pointShare_;

        //- Per centre: its moving body, numbered from 0 (-1: static);
        //  empty without rotationReach
        std::vector<int> bodyIndex_;

        //- Number of moving bodies
        int nMovingBodies_;

        //- How far the moving bodies' rotations disagree at the last step,
        //  in [0, 1] (1: by a degree or more)
        double mismatch_;


    //- How far this step's rotations differ, in [0, 1]: the largest
    //  difference of two moving bodies' mean rotation vectors, or of a
    //  centre's from its own body's mean, over fullMismatch, capped at 1
    double rotationMismatch() const;

    //- Read rotationTaper into s (negative, its default: the caller sets
    //  it from the geometry) and rotationReach
    static void readKeywords(const KeywordSource& source, MotionSettings& s);


public:

    //- Number of values per centre in state(): omega and v
    static const int stateSize = 6;

    //- Set up: factorize the RBF system
    explicit RigidMotionRbfMethod(const MethodContext& context);

    //- The keywords it reads: rotationTaper; the polynomial on by default
    //  (a motion common to every centre, a rigid motion of the whole
    //  domain, is then reproduced exactly)
    static MethodKeywords keywords();

    virtual std::string type() const;

    //- ", rotation taper L (N centres near another body)"
    virtual std::string description() const;

    //- A wider support, a smoother kernel, finer cells
    virtual std::string remedies() const;

    virtual bool usesCentreMotions() const { return true; }

    virtual void solve
    (
        const PointArray& centreDisplacements,
        const std::vector<RigidMotion>& centreMotions,
        PointArray& displacement,
        MotionTimings& timings
    );

    //- omega_x, omega_y, omega_z, v_x, v_y, v_z of every centre
    virtual std::vector<double> state() const;

    virtual void setState(const std::vector<double>& s);

    //- Rotation vector of centre j at the last step
    const Vec3& rotationVector(int j) const { return omega_[j]; }

    //- The share of its rotation centre j kept at the last step
    double rotationShare(int j) const { return alpha_[j]; }

    //- The taper
    const RotationTaper& taper() const { return taper_; }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
