/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "HybridMethod.H"
#include "stopWatch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_METHOD(rbfq::HybridMethod, "hybrid")


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const rbfq::MethodContext& rbfq::HybridMethod::checked
(
    const MethodContext& context
)
{
    // Unknown names fail here, before the factorization
    Weight::New(context.settings.weight, context.settings.weightParameters);
    const std::string& b = context.settings.hybridBlend;
    if (b != "gapAware" && b != "thesis")
    {
        throw InputError
        (
            "hybridBlend",
            "Unknown hybridBlend '" + b + "'",
            std::vector<std::string>({"gapAware", "thesis"})
        );
    }
    return context;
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
