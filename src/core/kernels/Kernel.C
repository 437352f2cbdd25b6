/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Kernel.H"

#include <cmath>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::Kernel::Kernel(double supportRadius)
:
    supportRadius_(supportRadius)
{}


rbfq::Kernel::~Kernel()
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

std::unique_ptr<rbfq::Kernel> rbfq::Kernel::New
(
    const std::string& name,
    const KernelParameters& params
)
{
    return registry::create(name, params, keyword());
}


std::vector<std::string> rbfq::Kernel::names()
{
    return registry::names();
}


bool rbfq::Kernel::isCompact(const std::string& name)
{
    // The default parameters are valid for every kernel
    return New(name, KernelParameters())->compact();
}


std::string rbfq::Kernel::requiredParameter(const std::string& name)
{
    return New(name, KernelParameters())->parameterName();
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void rbfq::Kernel::checkPositive
(
    const std::string& kernelName,
    const std::string& keyword,
    double value
)
{
    if (!(std::isfinite(value) && value > 0))
    {
        std::ostringstream msg;
        msg << "Kernel " << kernelName << ": " << keyword << ' ' << value
            << " is invalid: it must be finite and positive.";
        throw InputError(keyword, msg.str());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::Kernel::values(const double* r, double* phi, int n) const
{
    for (int i = 0; i < n; ++i)
    {
        phi[i] = value(r[i]);
    }
}


bool rbfq::Kernel::compact() const
{
    return supportRadius_ < std::numeric_limits<double>::infinity();
}


bool rbfq::Kernel::conditionallyPositiveDefinite() const
{
    return false;
}


std::string rbfq::Kernel::parameterDescription() const
{
    const std::string p = parameterName();
    if (p.empty())
    {
        return "no parameter";
    }
    std::ostringstream os;
    os << p << ' ' << parameter();
    return os.str();
}

// ************************************************************************* //
