/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MeshMotion.H"

#include <chrono>

namespace
{

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}

} // End anonymous namespace


std::vector<std::string> rbfq::MeshMotion::methodNames()
{
    std::vector<std::string> n;
    n.push_back("rbf");
    n.push_back("hybrid");
    return n;
}


rbfq::MeshMotion::Method rbfq::MeshMotion::methodFromName
(
    const std::string& name
)
{
    if (name == "rbf") return rbf;
    if (name == "hybrid") return hybrid;
    throw InputError
    (
        "method",
        "Unknown method '" + name + "'. Valid choices: "
      + joinNames(methodNames()),
        methodNames()
    );
}


std::string rbfq::MeshMotion::methodName(Method m)
{
    return m == rbf ? "rbf" : "hybrid";
}


rbfq::MeshMotion::Settings::Settings()
:
    method(hybrid),
    kernel("WendlandC2"),
    kernelParameters(),
    rbf(),
    weight("Gaussian"),
    weightParameters()
{}


rbfq::MeshMotion::MeshMotion
(
    const PointArray& centres,
    const PointArray& points,
    const Settings& settings
)
:
    settings_(settings),
    points_(points),
    kernel_(Kernel::New(settings.kernel, settings.kernelParameters)),
    interpolator_(),
    blend_(),
    weight_(),
    rbfDisplacement_(points.rows(), 3)
{
    if (settings_.method == hybrid)
    {
        // Fail early on an unknown weight name (before the factorization)
        if (!Weight::WeightRegistry::found(settings_.weight))
        {
            Weight::New(settings_.weight, settings_.weightParameters);
        }
    }

    interpolator_.reset(new RbfInterpolator(centres, kernel_, settings_.rbf));

    if (settings_.method == hybrid)
    {
        blend_.reset(new HybridBlend(centres, points_));
    }
}


double rbfq::MeshMotion::localMaxDistance() const
{
    return blend_ ? blend_->localMaxDistance() : 0.0;
}


void rbfq::MeshMotion::setMaxDistance(double maxDistance)
{
    if (!blend_)
    {
        return;
    }
    WeightParameters p(settings_.weightParameters);
    // A mesh whose points all sit on centres has d_max 0: any positive value
    // gives the same weights (all points at d = 0, w = 1)
    p.maxDistance = maxDistance > 0 ? maxDistance : 1.0;
    weight_ = Weight::New(settings_.weight, p);
    blend_->setWeight(*weight_);
}


void rbfq::MeshMotion::solve
(
    const PointArray& centreDisplacements,
    const std::vector<RigidMotion>& centreMotions,
    PointArray& displacement,
    Timings& timings
)
{
    typedef std::chrono::steady_clock clock;

    if (centreDisplacements.rows() != interpolator_->nCentres())
    {
        throw Error("MeshMotion::solve: wrong number of centre displacements");
    }

    clock::time_point t0 = clock::now();
    interpolator_->fit(centreDisplacements);
    timings.fit = secondsSince(t0);

    t0 = clock::now();
    interpolator_->evaluate(points_, rbfDisplacement_);
    timings.evaluate = secondsSince(t0);

    t0 = clock::now();
    if (blend_)
    {
        if (!weight_)
        {
            throw Error("MeshMotion::solve: setMaxDistance() not called");
        }
        if (static_cast<int>(centreMotions.size()) != nCentres())
        {
            throw Error("MeshMotion::solve: wrong number of centre motions");
        }
        blend_->apply(centreMotions, rbfDisplacement_, displacement);
    }
    else
    {
        displacement = rbfDisplacement_;
    }
    timings.blend = secondsSince(t0);
}

// ************************************************************************* //
