/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "HybridMethod.H"
#include "RotationTaper.H"
#include "stopWatch.H"

#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_METHOD(rbfq::HybridMethod, "hybrid")


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void rbfq::HybridMethod::check(const MotionSettings& s)
{
    // Unknown names fail here, before the factorization
    Weight::New(s.weight, s.weightParameters);
    const std::vector<std::string>& blends = blendNames();
    if (std::find(blends.begin(), blends.end(), s.hybridBlend) == blends.end())
    {
        throw InputError
        (
            "hybridBlend",
            "Unknown hybridBlend '" + s.hybridBlend + "'",
            blends
        );
    }
}


const rbfq::MethodContext& rbfq::HybridMethod::checked
(
    const MethodContext& context
)
{
    check(context.settings);
    return context;
}


void rbfq::HybridMethod::readKeywords
(
    const KeywordSource& source,
    MotionSettings& s
)
{
    s.weight = source.getWord("weight", "Gaussian");
    // Not given: -1, the caller's default from the geometry (the OpenFOAM
    // layer: 2 over the moving patches' extent)
    s.weightParameters.shapeParameter =
        source.found("weightShapeParameter")
      ? source.getScalar("weightShapeParameter", 1)
      : -1;
    s.hybridBlend = source.getWord("hybridBlend", "gapAware");
    readRotationReach(source, s);
    MotionSettings checkable(s);
    if (!source.found("weightShapeParameter"))
    {
        checkable.weightParameters.shapeParameter = 1;
    }
    check(checkable);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::HybridMethod::HybridMethod(const MethodContext& context)
:
    MotionMethod(checked(context), context.settings.rbf),
    blend_
    (
        context.settings.hybridBlend == "thesis" || context.centreBodies.empty()
      ? new HybridBlend(context.centres, points_)
      : new HybridBlend(context.centres, points_, context.centreBodies)
    ),
    weight_(),
    rbfDisplacement_(points_.rows(), 3),
    reach_(context.settings.rotationReach > 0 ? context.settings.rotationReach : 0),
    reachShare_(),
    bodyIndex_(),
    bodyFirst_(),
    factor_()
{
    if (reach_ <= 0 || context.centreBodies.empty())
    {
        return;
    }
    // Each moving centre's body, numbered 0, 1, ... in order of appearance
    if (numberBodies(context.centreBodies, bodyIndex_, bodyFirst_) == 0)
    {
        bodyIndex_.clear();
        return;
    }
    reachShare_.resize(points_.rows());
    for (int i = 0; i < blend_->size(); ++i)
    {
        reachShare_[i] = reachShare(blend_->distance(i), reach_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::MethodKeywords rbfq::HybridMethod::keywords()
{
    MethodKeywords k;
    k.names = {"weight", "weightShapeParameter", "hybridBlend", "rotationReach"};
    k.read = &HybridMethod::readKeywords;
    return k;
}


const std::vector<std::string>& rbfq::HybridMethod::blendNames()
{
    static const std::vector<std::string> names({"gapAware", "thesis"});
    return names;
}


std::string rbfq::HybridMethod::type() const
{
    return "hybrid";
}


double rbfq::HybridMethod::bodyBend
(
    const std::vector<RigidMotion>& motions
) const
{
    double angle = 0;
    for (std::size_t j = 0; j < bodyIndex_.size(); ++j)
    {
        if (bodyIndex_[j] >= 0)
        {
            // The angle of the rotation between the body's first centre and
            // this one: 2 atan2(|vec|, |w|) keeps full precision near 0
            const Eigen::Quaterniond r
            (
                motions[bodyFirst_[bodyIndex_[j]]].rotation.conjugate()
               *motions[j].rotation
            );
            angle = std::max
            (
                angle,
                2*std::atan2(r.vec().norm(), std::abs(r.w()))
            );
        }
    }
    const double m = std::min(angle/RotationTaper::fullMismatch, 1.0);
    return m < 1e-9 ? 0 : m;
}


std::string rbfq::HybridMethod::description() const
{
    std::ostringstream reach;
    reach.precision(3);
    if (!reachShare_.empty())
    {
        reach << ", rotation reach " << reach_ << " where a body bends";
    }
    return
        ", weight " + settings_.weight + ", blend " + settings_.hybridBlend
      + reach.str();
}


double rbfq::HybridMethod::localMaxDistance() const
{
    return blend_->localMaxDistance();
}


void rbfq::HybridMethod::setMaxDistance(double maxDistance)
{
    WeightParameters p(settings_.weightParameters);
    // A mesh whose points all sit on centres has d_max 0: any positive value
    // gives the same weights (all points at d = 0, w = 1)
    p.maxDistance = maxDistance > 0 ? maxDistance : 1.0;
    weight_ = Weight::New(settings_.weight, p);
    blend_->setWeight(*weight_);
}


void rbfq::HybridMethod::solve
(
    const PointArray& centreDisplacements,
    const std::vector<RigidMotion>& centreMotions,
    PointArray& displacement,
    MotionTimings& timings
)
{
    checkInput(centreDisplacements, centreMotions, true);
    if (!weight_)
    {
        throw Error("hybrid: setMaxDistance() not called before solve()");
    }

    stopWatch watch;
    interpolator_->fit(centreDisplacements);
    timings.fit = watch.lap();

    interpolator_->evaluateAtPoints(rbfDisplacement_);
    timings.evaluate = watch.lap();

    const double bend = reachShare_.empty() ? 0 : bodyBend(centreMotions);
    if (bend > 0)
    {
        factor_.resize(reachShare_.size());
        for (std::size_t i = 0; i < reachShare_.size(); ++i)
        {
            factor_[i] = 1 - (1 - reachShare_[i])*bend;
        }
        blend_->apply(centreMotions, rbfDisplacement_, displacement, factor_);
    }
    else
    {
        blend_->apply(centreMotions, rbfDisplacement_, displacement);
    }
    timings.blend = watch.lap();
}

// ************************************************************************* //
