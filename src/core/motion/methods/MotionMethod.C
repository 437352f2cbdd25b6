/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MotionMethod.H"

#include <algorithm>
#include <map>
#include <sstream>

// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

//- The keywords of every registered method, created on first use (safe
//  against static initialisation order)
std::map<std::string, rbfq::MethodKeywords>& keywordTable()
{
    static std::map<std::string, rbfq::MethodKeywords> t;
    return t;
}

} // End anonymous namespace

// * * * * * * * * * * * * * * * MotionSettings  * * * * * * * * * * * * * * //

rbfq::MotionSettings::MotionSettings()
:
    method("hybrid"),
    kernel("WendlandC2"),
    kernelParameters(),
    rbf(),
    weight("Gaussian"),
    weightParameters(),
    hybridBlend("gapAware"),
    rotationTaper(0),
    rotationReach(0)
{}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MotionMethod::MotionMethod
(
    const MethodContext& context,
    const RbfOptions& options
)
:
    settings_(context.settings),
    points_(context.points),
    kernel_
    (
        Kernel::New(context.settings.kernel, context.settings.kernelParameters)
    ),
    interpolator_
    (
        new ReducedInterpolator
        (
            context.centres,
            kernel_,
            options,
            context.settings.reduction,
            points_
        )
    )
{
    settings_.rbf = options;
}


std::unique_ptr<rbfq::MotionMethod> rbfq::MotionMethod::New
(
    const MethodContext& context
)
{
    return MethodRegistry::create(context.settings.method, context, "method");
}


std::vector<std::string> rbfq::MotionMethod::names()
{
    return MethodRegistry::names();
}


rbfq::MotionMethod::~MotionMethod()
{}


rbfq::MotionMethod::KeywordRegistration::KeywordRegistration
(
    const std::string& name,
    const MethodKeywords& k
)
:
    name_(name)
{
    keywordTable()[name] = k;
}


rbfq::MotionMethod::KeywordRegistration::~KeywordRegistration()
{
    keywordTable().erase(name_);
}


// * * * * * * * * * * * * * * * Keyword Functions * * * * * * * * * * * * * //

rbfq::MethodKeywords rbfq::MotionMethod::keywords()
{
    return MethodKeywords();
}


rbfq::MethodKeywords rbfq::MotionMethod::keywordsOf(const std::string& method)
{
    const auto iter = keywordTable().find(method);
    return iter == keywordTable().end() ? MethodKeywords() : iter->second;
}


std::vector<std::string> rbfq::MotionMethod::allKeywordNames()
{
    std::vector<std::string> all;
    for (const auto& kv : keywordTable())
    {
        all.insert(all.end(), kv.second.names.begin(), kv.second.names.end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
}


void rbfq::MotionMethod::readKeywords
(
    const KeywordSource& source,
    MotionSettings& settings
)
{
    const MethodKeywords k(keywordsOf(settings.method));
    if (k.read)
    {
        k.read(source, settings);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::MotionMethod::checkInput
(
    const PointArray& centreDisplacements,
    const std::vector<RigidMotion>& centreMotions,
    bool needMotions
) const
{
    if (centreDisplacements.rows() != nCentres())
    {
        std::ostringstream msg;
        msg << type() << ": " << centreDisplacements.rows()
            << " centre displacements given for " << nCentres()
            << " centres";
        throw Error(msg.str());
    }
    if (needMotions && static_cast<int>(centreMotions.size()) != nCentres())
    {
        std::ostringstream msg;
        msg << type() << ": " << centreMotions.size()
            << " centre motions given for " << nCentres() << " centres";
        throw Error(msg.str());
    }
}


std::string rbfq::MotionMethod::description() const
{
    return std::string();
}


std::string rbfq::MotionMethod::remedies() const
{
    return
        "method rigidMotionRbf (large rotations, several bodies), a larger"
        " supportRadius or a smoother kernel (e.g. WendlandC2)";
}


double rbfq::MotionMethod::localMaxDistance() const
{
    return 0;
}


void rbfq::MotionMethod::setMaxDistance(double)
{}


std::vector<double> rbfq::MotionMethod::state() const
{
    return std::vector<double>();
}


void rbfq::MotionMethod::setState(const std::vector<double>& s)
{
    if (!s.empty())
    {
        throw InputError
        (
            "state",
            "method " + type() + " keeps no state, but one of "
          + std::to_string(s.size()) + " values was given"
        );
    }
}

void rbfq::MotionMethod::readRotationReach
(
    const KeywordSource& source,
    MotionSettings& s
)
{
    s.rotationReach = source.getScalar("rotationReach", -1);
    if
    (
        source.found("rotationReach")
     && !(s.rotationReach >= 0 && s.rotationReach < 1e300)
    )
    {
        throw InputError
        (
            "rotationReach",
            "rotationReach must be >= 0 and finite (a length; 0: the"
            " rotations reach everywhere)"
        );
    }
}


double rbfq::MotionMethod::reachShare(double D, double reach)
{
    if (reach <= 0 || D <= reach)
    {
        return 1;
    }
    const double x = (D - reach)/(2*reach);
    return x >= 1 ? 0 : 1 - x*x*(3 - 2*x);
}


int rbfq::MotionMethod::numberBodies
(
    const std::vector<int>& centreBodies,
    std::vector<int>& index,
    std::vector<int>& first
)
{
    std::vector<int> labels;
    index.assign(centreBodies.size(), -1);
    first.clear();
    for (std::size_t j = 0; j < centreBodies.size(); ++j)
    {
        const int label = centreBodies[j];
        if (label < 0)
        {
            continue;
        }
        const auto found = std::find(labels.begin(), labels.end(), label);
        index[j] = static_cast<int>(found - labels.begin());
        if (found == labels.end())
        {
            labels.push_back(label);
            first.push_back(static_cast<int>(j));
        }
    }
    return static_cast<int>(labels.size());
}


// ************************************************************************* //
