/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WendlandC0Weight.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_WEIGHT(rbfq::WendlandC0Weight, "WendlandC0")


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
