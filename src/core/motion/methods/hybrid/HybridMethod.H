/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::HybridMethod

Description
    Method hybrid (doc/method.md): the RBF displacement blended with
    the rigid motion of the closest centre,

        delta(x0) = w delta_q(x0) + (1 - w) delta_RBF(x0),

    w from the weighting function of the distance to the closest centre
    (see HybridBlend for the thesis's w(d) and the gap-aware blend).

    The closest centre's rigid motion is the motion of the body only
    while the body is rigid.  On a body that bends, the rigid motion of
    one point, carried away from it, departs from the neighbouring
    points' by their difference of rotation times the distance; there
    the blend ends at rotationReach R (as rigidMotionRbf's rotations do
    where bodies turn differently): w is multiplied by

        1 - (1 - r(d)) m,   r(d) = 1 up to R, smoothly (C1) to 0 at 3 R,

    d the distance to the closest centre and m in [0, 1] the largest
    angle between the rotations of two centres of one moving body, over
    1 degree, capped at 1 (below 1e-9 of it: 0).  Rigid bodies (m = 0)
    move exactly as without it; the factor is 1 at the boundary, so the
    boundary is still matched; it depends on reference distances and on
    differences of rotations only: the same in parallel and after a
    restart, and continuous in time.

SourceFiles
    HybridMethod.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_HybridMethod_H
#define rbfq_HybridMethod_H

#include "MotionMethod.H"
#include "HybridBlend.H"

namespace rbfq
{

class HybridMethod
:
    public MotionMethod
{
    // Private data

        //- Closest centres and weights
        std::unique_ptr<HybridBlend> blend_;

        //- The weighting function (after setMaxDistance)
        std::unique_ptr<Weight> weight_;

        //- Scratch: the RBF displacement at the points
        PointArray rbfDisplacement_;

        //- rotationReach (0: off)
        double reach_;

        //- Per point: rotationReach's share at its distance from its
        //  closest centre (empty: off, or no moving body)
        std::vector<double> reachShare_;

        //- Per centre: its moving body, numbered from 0 (-1: static)
        std::vector<int> bodyIndex_;

        //- Per moving body: the centre its rotations are measured against
        std::vector<int> bodyFirst_;

        //- Scratch: the weight factor of every point
        std::vector<double> factor_;


    //- The largest angle between the rotations of two centres of one
    //  moving body, over a degree, capped at 1 (below 1e-9: 0)
    double bodyBend(const std::vector<RigidMotion>& motions) const;


    //- The context, after checking the weight's name (before factorizing)
    static const MethodContext& checked(const MethodContext& context);

    //- Check the weight and the blend of the settings (InputError)
    static void check(const MotionSettings& s);

    //- Read weight, weightShapeParameter, hybridBlend and rotationReach
    //  into s
    static void readKeywords(const KeywordSource& source, MotionSettings& s);


public:

    //- Set up: factorize the RBF system, find the closest centres
    explicit HybridMethod(const MethodContext& context);

    //- The keywords it reads: weight, weightShapeParameter, hybridBlend,
    //  rotationReach
    static MethodKeywords keywords();

    //- The names of the blends (hybridBlend)
    static const std::vector<std::string>& blendNames();

    virtual std::string type() const;

    virtual std::string description() const;

    virtual bool usesCentreMotions() const { return true; }

    virtual double localMaxDistance() const;

    virtual void setMaxDistance(double maxDistance);

    virtual void solve
    (
        const PointArray& centreDisplacements,
        const std::vector<RigidMotion>& centreMotions,
        PointArray& displacement,
        MotionTimings& timings
    );

    //- The blend (closest centres, distances, weights)
    const HybridBlend& blend() const { return *blend_; }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
