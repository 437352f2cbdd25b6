/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WendlandC2Weight.H"

#include <algorithm>
#include <cmath>

namespace
{

//- Factory for the registry
std::unique_ptr<rbfq::Weight> makeWendlandC2Weight
(
    const rbfq::WeightParameters& p
)
{
    return std::unique_ptr<rbfq::Weight>(new rbfq::WendlandC2Weight(p));
}

//- Registration under "WendlandC2"
const rbfq::Weight::WeightRegistry::Registration addWendlandC2Weight
(
    "WendlandC2",
    &makeWendlandC2Weight
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::WendlandC2Weight::WendlandC2Weight(const WeightParameters& params)
:
    Weight(params),
    dMax_(checkMaxDistance(params, "WendlandC2"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::WendlandC2Weight::type() const
{
    return "WendlandC2";
}


double rbfq::WendlandC2Weight::value(double d) const
{
    const double xi = std::min(std::max(d, 0.0)/dMax_, 1.0);
    const double s2 = (1 - xi)*(1 - xi);
    return s2*s2*(4*xi + 1);
}


bool rbfq::WendlandC2Weight::usesMaxDistance() const
{
    return true;
}

// ************************************************************************* //
