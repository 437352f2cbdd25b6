/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "GaussianWeight.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_WEIGHT(rbfq::GaussianWeight, "Gaussian")


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::GaussianWeight::GaussianWeight(const WeightParameters& params)
:
    Weight(params),
    eps_(checkShapeParameter(params, "Gaussian"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string rbfq::GaussianWeight::type() const
{
    return "Gaussian";
}


double rbfq::GaussianWeight::value(double d) const
{
    const double r = eps_*std::max(d, 0.0);
    return std::exp(-r*r);
}

// ************************************************************************* //
