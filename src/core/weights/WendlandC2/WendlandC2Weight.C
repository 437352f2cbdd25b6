/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WendlandC2Weight.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_WEIGHT(rbfq::WendlandC2Weight, "WendlandC2")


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
