/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "ExponentialWeight.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_WEIGHT(rbfq::ExponentialWeight, "exponential")


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::ExponentialWeight::ExponentialWeight(const WeightParameters& params)
:
    Weight(params),
    eps_(checkShapeParameter(params, "exponential"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::ExponentialWeight::type() const
{
    return "exponential";
}


double rbfq::ExponentialWeight::value(double d) const
{
    return std::exp(-eps_*std::max(d, 0.0));
}

// ************************************************************************* //
