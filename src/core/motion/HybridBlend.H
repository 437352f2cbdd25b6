/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::HybridBlend

Description
    The thesis's hybrid (doc/method.md): the rigid motion of a point's
    closest boundary point, blended with the RBF displacement,

        delta(x0) = w(d) delta_q + (1 - w(d)) delta_RBF(x0),
        delta_q   = Q_c x0 Q_c* + T_c - x0,

    c the boundary point closest to x0 and d = |x0 - c|, both in the
    reference configuration.  w(0) = 1: the quaternion motion rules at the
    walls, the RBF far from them.

    Closest points and distances are found once, in the constructor (a k-d
    tree over the boundary points); setWeight() evaluates w once per point.
    Memory is O(points): the tree is not kept.

    Parallel use: construct with ALL boundary points (gathered, in one
    global order) and this processor's points; reduce localMaxDistance()
    with max over processors into WeightParameters::maxDistance before
    creating a Wendland weight; pass apply() the motions of all boundary
    points, in the same global order.

    The thesis's w(d) alone (blend thesis) tears the mesh where the closest
    point switches between bodies that move differently (doc/method.md):
    delta_q jumps there by w(d) times the difference of the two motions.
    The gap-aware blend (the default) multiplies w(d) by a factor of the
    point's place in the gap between its own body and the nearest other
    one,

        w = w(d1) g(t),  t = min(s/s_e, 1),  s = d1/d2,
        g(t) = (1 - t)^2 (1 + 2 t),  s_e = 1/3,

    d1 the distance to the closest centre (body A), d2 the distance to the
    closest centre of any other body.  s is 0 at A's wall and 1 where the
    closest body switches, so w is 0 on both sides of every switch and the
    displacement is the (continuous) RBF there; g has a zero slope at both
    ends, so the blend is C1 and keeps w(d) at the walls.  The blend is
    over by s = s_e = 1/3, a quarter of the way across the gap (d1 = (d1 +
    d2)/4): the rigid motion is carried only by the cells close to A, and
    the RBF, which already matches A's motion at its wall, takes the rest
    of the gap.  Ending the blend at the switch itself (s_e = 1) left a
    steep blend across the whole gap, which made the hybrid fail well
    before rbf alone on the wing in a channel (doc/wingChannelStudy.md
    compares the blends).
    Bodies: the caller's labels, one per boundary point; a negative label
    is a fixed wall.  Points whose closest boundary point is on a fixed
    wall get g = 0, the RBF alone: the wall's motion is zero, which the RBF
    matches there already, and pulling the cells towards it would only
    squeeze them between the wall and a moving body (on a wing one chord
    from a channel's walls it made the mesh fail much earlier).  With a single
    moving body and no fixed wall g = 1.

Usage
    \verbatim
    rbfq::HybridBlend blend(boundaryRef, meshRef);
    double dMax = blend.localMaxDistance();      // reduce(max) in parallel
    std::unique_ptr<rbfq::Weight> w =
        rbfq::Weight::New("WendlandC2", rbfq::WeightParameters(1, dMax));
    blend.setWeight(*w);
    // every time step
    blend.apply(motions, rbfDisplacement, displacement);
    \endverbatim

SourceFiles
    HybridBlend.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_HybridBlend_H
#define rbfq_HybridBlend_H

#include "rbfqTypes.H"
#include "RigidMotion.H"
#include "Weight.H"

#include <vector>

namespace rbfq
{

class HybridBlend
{
    // Private data

        //- Number of boundary points (centres)
        int nBoundary_;

        //- Reference positions of the points to move
        PointArray points_;

        //- Index of each point's closest boundary point
        std::vector<int> closest_;

        //- Distance of each point to its closest boundary point
        std::vector<double> distance_;

        //- Gap factor g(d1/d2) of each point (1: thesis blend or one body)
        std::vector<double> gap_;

        //- w(distance) g of each point (empty until setWeight)
        std::vector<double> weight_;


public:

    // Constructors

        //- From the reference positions of all boundary points and of the
        //  points to move: the thesis's blend, w(d) alone.  No boundary
        //  point throws InputError.
        HybridBlend
        (
            const PointArray& boundaryPoints,
            const PointArray& points
        );

        //- The gap-aware blend: bodies holds the body of every boundary
        //  point (one label per boundary point, else InputError; negative:
        //  a fixed wall)
        HybridBlend
        (
            const PointArray& boundaryPoints,
            const PointArray& points,
            const std::vector<int>& bodies
        );


    // Member Functions

        //- Number of points to move
        int size() const { return static_cast<int>(points_.rows()); }

        //- Number of boundary points
        int nBoundary() const { return nBoundary_; }

        //- Closest boundary point of point i (ties: lowest index)
        int closest(int i) const { return closest_[i]; }

        //- Distance of point i to its closest boundary point
        double distance(int i) const { return distance_[i]; }

        //- Weight of the quaternion motion at point i (after setWeight)
        double weight(int i) const { return weight_[i]; }

        //- Gap factor of point i (1 for the thesis's blend)
        double gapFactor(int i) const { return gap_[i]; }

        //- s at which the gap factor reaches 0 (1/3: a quarter of the way
        //  across the gap)
        static const double gapEnd;

        //- The gap factor g(t) = (1 - t)^2 (1 + 2 t), t = s/gapEnd
        //  clipped to [0, 1]
        static double gapFactorOf(double s);

        //- Has setWeight been called?
        bool hasWeight() const
        {
            return weight_.size() == distance_.size() && nBoundary_ > 0;
        }

        //- Largest distance of this processor's points (0 if none)
        double localMaxDistance() const;

        //- Evaluate the weight at every point's distance
        void setWeight(const Weight& w);

        //- The blended displacement of every point: boundaryMotions has
        //  one motion per boundary point, rbfDisplacement one row per point;
        //  factor, when not empty, one value per point that multiplies its
        //  weight (the hybrid's narrowing on a body that bends).  Before
        //  setWeight, or with wrong sizes, throws InputError.
        void apply
        (
            const std::vector<RigidMotion>& boundaryMotions,
            const PointArray& rbfDisplacement,
            PointArray& displacement,
            const std::vector<double>& factor = std::vector<double>()
        ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
