/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "HybridMethod.H"
#include "stopWatch.H"

#include <algorithm>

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
    rbfDisplacement_(points_.rows(), 3)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::MethodKeywords rbfq::HybridMethod::keywords()
{
    MethodKeywords k;
    k.names = {"weight", "weightShapeParameter", "hybridBlend"};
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


std::string rbfq::HybridMethod::description() const
{
    return ", weight " + settings_.weight + ", blend " + settings_.hybridBlend;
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

    blend_->apply(centreMotions, rbfDisplacement_, displacement);
    timings.blend = watch.lap();
}

// ************************************************************************* //
