/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "GaussianWeight.H"

#include <algorithm>
#include <cmath>

namespace
{

//- Factory for the registry
std::unique_ptr<rbfq::Weight> makeGaussianWeight
(
    const rbfq::WeightParameters& p
)
{
    return std::unique_ptr<rbfq::Weight>(new rbfq::GaussianWeight(p));
}

//- Registration under "Gaussian"
const rbfq::Weight::WeightRegistry::Registration addGaussianWeight
(
    "Gaussian",
    &makeGaussianWeight
);

} // End anonymous namespace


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
