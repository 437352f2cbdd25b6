/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Weight.H"

#include <cmath>
#include <sstream>

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

double rbfq::Weight::checkShapeParameter
(
    const WeightParameters& p,
    const std::string& type
)
{
    if (!(p.shapeParameter > 0) || !std::isfinite(p.shapeParameter))
    {
        std::ostringstream msg;
        msg << "weight " << type << ": weightShapeParameter must be > 0,"
            << " got " << p.shapeParameter;
        throw InputError("weightShapeParameter", msg.str());
    }
    return p.shapeParameter;
}


double rbfq::Weight::checkMaxDistance
(
    const WeightParameters& p,
    const std::string& type
)
{
    if (!(p.maxDistance > 0) || !std::isfinite(p.maxDistance))
    {
        std::ostringstream msg;
        msg << "weight " << type << ": the maximum distance to the boundary"
            << " (maxDistance) must be > 0, got " << p.maxDistance
            << " (are all points to move on the boundary?)";
        throw InputError("maxDistance", msg.str());
    }
    return p.maxDistance;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::Weight::Weight(const WeightParameters& params)
:
    params_(params)
{}


std::unique_ptr<rbfq::Weight> rbfq::Weight::New
(
    const std::string& name,
    const WeightParameters& params
)
{
    return WeightRegistry::create(name, params, "weight");
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

rbfq::Weight::~Weight()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<std::string> rbfq::Weight::names()
{
    return WeightRegistry::names();
}


bool rbfq::Weight::usesMaxDistance() const
{
    return false;
}

// ************************************************************************* //
