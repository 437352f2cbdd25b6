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


    //- The context, after checking the weight's name (before factorizing)
    static const MethodContext& checked(const MethodContext& context);

    //- Check the weight and the blend of the settings (InputError)
    static void check(const MotionSettings& s);

    //- Read weight, weightShapeParameter and hybridBlend into s
    static void readKeywords(const KeywordSource& source, MotionSettings& s);


public:

    //- Set up: factorize the RBF system, find the closest centres
    explicit HybridMethod(const MethodContext& context);

    //- The keywords it reads: weight, weightShapeParameter, hybridBlend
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
