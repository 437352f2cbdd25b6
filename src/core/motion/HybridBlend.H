/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::HybridBlend

Description
    The thesis's hybrid (METHOD.md section 3): the rigid motion of a point's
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

    Known weakness (METHOD.md section 3): where the closest point switches
    between bodies moving differently, delta_q jumps.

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

        //- w(distance) of each point (empty until setWeight)
        std::vector<double> weight_;


public:

    // Constructors

        //- From the reference positions of all boundary points and of the
        //  points to move.  No boundary point throws InputError.
        HybridBlend
        (
            const PointArray& boundaryPoints,
            const PointArray& points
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
        //  one motion per boundary point, rbfDisplacement one row per point.
        //  Before setWeight, or with wrong sizes, throws InputError.
        void apply
        (
            const std::vector<RigidMotion>& boundaryMotions,
            const PointArray& rbfDisplacement,
            PointArray& displacement
        ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
