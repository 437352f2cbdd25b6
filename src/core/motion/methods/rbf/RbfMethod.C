/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RbfMethod.H"
#include "stopWatch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_METHOD(rbfq::RbfMethod, "rbf")


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RbfMethod::RbfMethod(const MethodContext& context)
:
    MotionMethod(context, context.settings.rbf)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::RbfMethod::type() const
{
    return "rbf";
}


void rbfq::RbfMethod::solve
(
    const PointArray& centreDisplacements,
    const std::vector<RigidMotion>& centreMotions,
    PointArray& displacement,
    MotionTimings& timings
)
{
    checkInput(centreDisplacements, centreMotions, false);

    stopWatch watch;
    interpolator_->fit(centreDisplacements);
    timings.fit = watch.lap();

    interpolator_->evaluateAtPoints(displacement);
    timings.evaluate = watch.lap();
    timings.blend = 0;
}

// ************************************************************************* //
