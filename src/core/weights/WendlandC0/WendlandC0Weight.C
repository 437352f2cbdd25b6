/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WendlandC0Weight.H"

#include <algorithm>
#include <cmath>

namespace
{

//- Factory for the registry
std::unique_ptr<rbfq::Weight> makeWendlandC0Weight
(
    const rbfq::WeightParameters& p
)
{
    return std::unique_ptr<rbfq::Weight>(new rbfq::WendlandC0Weight(p));
}

//- Registration under "WendlandC0"
const rbfq::Weight::WeightRegistry::Registration addWendlandC0Weight
(
    "WendlandC0",
    &makeWendlandC0Weight
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::WendlandC0Weight::WendlandC0Weight(const WeightParameters& params)
:
    Weight(params),
    dMax_(checkMaxDistance(params, "WendlandC0"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::WendlandC0Weight::type() const
{
    return "WendlandC0";
}


double rbfq::WendlandC0Weight::value(double d) const
{
    const double xi = std::min(std::max(d, 0.0)/dMax_, 1.0);
    const double s = 1 - xi;
    return s*s;
}


bool rbfq::WendlandC0Weight::usesMaxDistance() const
{
    return true;
}

// ************************************************************************* //
