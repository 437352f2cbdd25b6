/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RigidMotionRbfMethod.H"
#include "Twist.H"
#include "stopWatch.H"

#include "PointSearch.H"

#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_METHOD(rbfq::RigidMotionRbfMethod, "rigidMotionRbf")

const int rbfq::RigidMotionRbfMethod::stateSize;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RigidMotionRbfMethod::RigidMotionRbfMethod(const MethodContext& context)
:
    MotionMethod(context, context.settings.rbf),
    origin_
    (
        context.centres.rows()
      ? Vec3
        (
            0.5
           *(
                context.centres.colwise().minCoeff()
              + context.centres.colwise().maxCoeff()
            ).transpose()
        )
      : Vec3::Zero()
    ),
    centres_(context.centres),
    taper_
    (
        context.centres,
        context.centreBodies,
        context.settings.rotationTaper
    ),
    omega_(context.centres.rows(), Vec3::Zero()),
    moment_(context.centres.rows(), Vec3::Zero()),
    omegaNow_(context.centres.rows(), Vec3::Zero()),
    alpha_(context.centres.rows(), 1.0),
    field_(),
    reach_(context.settings.rotationReach > 0 ? context.settings.rotationReach : 0),
    pointShare_(),
    bodyIndex_(),
    nMovingBodies_(0),
    mismatch_(0)
{
    if (reach_ <= 0 || context.centreBodies.empty())
    {
        return;
    }
    // Each moving centre's body, numbered 0, 1, ... in order of appearance
    std::vector<int> first;
    nMovingBodies_ = numberBodies(context.centreBodies, bodyIndex_, first);
    if (nMovingBodies_ == 0)
    {
        bodyIndex_.clear();
        return;
    }
    // The moving centres
    std::vector<int> moving;
    for (std::size_t j = 0; j < bodyIndex_.size(); ++j)
    {
        if (bodyIndex_[j] >= 0)
        {
            moving.push_back(static_cast<int>(j));
        }
    }
    PointArray at(moving.size(), 3);
    for (std::size_t k = 0; k < moving.size(); ++k)
    {
        at.row(k) = context.centres.row(moving[k]);
    }
    const PointSearch tree(at);
    pointShare_.resize(points_.rows());
    for (Eigen::Index i = 0; i < points_.rows(); ++i)
    {
        pointShare_[i] = reachShare
        (
            tree.nearest(points_.row(i).transpose()).second, reach_
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::MethodKeywords rbfq::RigidMotionRbfMethod::keywords()
{
    MethodKeywords k;
    k.names = {"rotationTaper", "rotationReach"};
    k.read = &RigidMotionRbfMethod::readKeywords;
    k.polynomialByDefault = true;
    return k;
}


void rbfq::RigidMotionRbfMethod::readKeywords
(
    const KeywordSource& source,
    MotionSettings& s
)
{
    s.rotationTaper = source.getScalar("rotationTaper", -1);
    if (source.found("rotationTaper") && !(s.rotationTaper >= 0))
    {
        throw InputError
        (
            "rotationTaper",
            "rotationTaper must be >= 0 (a length; 0: no taper)"
        );
    }
    readRotationReach(source, s);
}


double rbfq::RigidMotionRbfMethod::rotationMismatch() const
{
    // Each moving body's mean rotation vector
    std::vector<Vec3> mean(nMovingBodies_, Vec3::Zero());
    std::vector<int> count(nMovingBodies_, 0);
    for (std::size_t j = 0; j < bodyIndex_.size(); ++j)
    {
        if (bodyIndex_[j] >= 0)
        {
            mean[bodyIndex_[j]] += omegaNow_[j];
            ++count[bodyIndex_[j]];
        }
    }
    for (int b = 0; b < nMovingBodies_; ++b)
    {
        mean[b] /= count[b];
    }

    // Two bodies' means, and each centre against its own body's (a body
    // that bends), over fullMismatch, capped at 1
    double m = 0;
    for (int a = 0; a < nMovingBodies_; ++a)
    {
        for (int b = a + 1; b < nMovingBodies_; ++b)
        {
            m = std::max(m, (mean[a] - mean[b]).norm());
        }
    }
    for (std::size_t j = 0; j < bodyIndex_.size(); ++j)
    {
        if (bodyIndex_[j] >= 0)
        {
            m = std::max(m, (omegaNow_[j] - mean[bodyIndex_[j]]).norm());
        }
    }
    return std::min(m/RotationTaper::fullMismatch, 1.0);
}


std::string rbfq::RigidMotionRbfMethod::type() const
{
    return "rigidMotionRbf";
}


std::string rbfq::RigidMotionRbfMethod::description() const
{
    std::ostringstream reach;
    reach.precision(3);
    if (reach_ > 0)
    {
        reach << ", rotation reach " << reach_;
    }
    if (taper_.length() <= 0)
    {
        return ", no rotation taper" + reach.str();
    }
    std::size_t nNear = 0;
    for (int j = 0; j < nCentres(); ++j)
    {
        nNear += taper_.nNear(j) > 0;
    }
    std::ostringstream os;
    os.precision(3);
    os  << ", rotation taper " << taper_.length() << " (" << nNear
        << " centres near another body)" << reach.str();
    return os.str();
}


std::string rbfq::RigidMotionRbfMethod::remedies() const
{
    return
        "a larger supportRadius (a wider blend of the bodies' rotations), a"
        " smoother kernel (e.g. WendlandC2) or finer cells where the bodies'"
        " rotations differ";
}


void rbfq::RigidMotionRbfMethod::solve
(
    const PointArray& centreDisplacements,
    const std::vector<RigidMotion>& centreMotions,
    PointArray& displacement,
    MotionTimings& timings
)
{
    checkInput(centreDisplacements, centreMotions, true);
    const int n = nCentres();

    stopWatch watch;

    // The centres' rotation vectors, each on the branch closest to its
    // last one, and the share of it each keeps (RotationTaper)
    for (int j = 0; j < n; ++j)
    {
        omegaNow_[j] =
            twist::rotationVector(centreMotions[j].rotation, omega_[j]);
    }
    taper_.shares(omegaNow_, alpha_);

    // The centres' twists
    Eigen::MatrixXd xi(n, stateSize);
    for (int j = 0; j < n; ++j)
    {
        // x -> Q x + T is y -> Q y + T + Q o - o about the origin o
        const RigidMotion& m = centreMotions[j];
        Vec3 w(omegaNow_[j]);
        Vec3 t(m.translation + (m.rotation*origin_ - origin_));
        if (alpha_[j] < 1)
        {
            // A share of the rotation, and the translation that still
            // takes the centre c to c + d
            w *= alpha_[j];
            const double angle = w.norm();
            const Eigen::Quaterniond r
            (
                angle > 0
              ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w/angle))
              : Eigen::Quaterniond::Identity()
            );
            const Vec3 c(centres_.row(j).transpose());
            const Vec3 d(centreDisplacements.row(j).transpose());
            t = c + d - r*c + (r*origin_ - origin_);
        }
        const Vec3 v(twist::moment(w, t, moment_[j]));
        xi.block<1, 3>(j, 0) = w.transpose();
        xi.block<1, 3>(j, 3) = v.transpose();
    }
    if (!xi.allFinite())
    {
        throw NumericalError
        (
            "rigidMotionRbf: a centre's motion is not finite (NaN or"
            " infinite displacement or rotation)"
        );
    }

    // With rotationReach: how far the moving bodies' rotations differ
    mismatch_ = pointShare_.empty() ? 0 : rotationMismatch();

    // Bodies that turn alike differ by round-off only: not a mismatch (a
    // jump of at most 1e-9 of the share, and no extra columns to fit)
    if (mismatch_ < 1e-9)
    {
        mismatch_ = 0;
    }

    // Where they differ: the centre displacements too (columns 6 to 8)
    const bool blend = mismatch_ > 0;
    if (blend)
    {
        xi.conservativeResize(n, stateSize + 3);
        xi.rightCols(3) = centreDisplacements;
    }

    // Only the components that are not zero everywhere (2D: three)
    std::vector<int> active;
    for (int c = 0; c < xi.cols(); ++c)
    {
        if (xi.col(c).cwiseAbs().maxCoeff() > 0)
        {
            active.push_back(c);
        }
    }

    displacement.resize(points_.rows(), 3);
    if (active.empty())
    {
        displacement.setZero();
        timings.fit = watch.lap();
        timings.evaluate = 0;
        timings.blend = 0;
    }
    else
    {
        Eigen::MatrixXd values(n, active.size());
        for (std::size_t k = 0; k < active.size(); ++k)
        {
            values.col(k) = xi.col(active[k]);
        }
        // Reduction: an error in the rotation counts as the displacement
        // it makes across the centres' extent
        std::vector<double> weights(active.size(), 1.0);
        for (std::size_t k = 0; k < active.size(); ++k)
        {
            if (active[k] < 3)
            {
                weights[k] = interpolator_->boundingBoxDiagonal();
            }
        }
        interpolator_->setColumnWeights(weights);
        interpolator_->fitColumns(values);
        timings.fit = watch.lap();

        interpolator_->evaluateAtPoints(field_);
        timings.evaluate = watch.lap();

        double full[stateSize + 3];
        for (Eigen::Index i = 0; i < points_.rows(); ++i)
        {
            for (int c = 0; c < stateSize + 3; ++c)
            {
                full[c] = 0;
            }
            for (std::size_t k = 0; k < active.size(); ++k)
            {
                full[active[k]] = field_(i, k);
            }
            Vec3 w(full[0], full[1], full[2]);
            Vec3 v(full[3], full[4], full[5]);
            if (blend && pointShare_[i] < 1)
            {
                // The twist (s omega, s v + (1 - s) d)
                const double s = 1 - (1 - pointShare_[i])*mismatch_;
                w *= s;
                v = s*v + (1 - s)*Vec3(full[6], full[7], full[8]);
            }
            const Vec3 y(points_.row(i).transpose() - origin_);
            displacement.row(i) = twist::displacement(w, v, y).transpose();
        }
        timings.blend = watch.lap();
    }

    // Only a step that succeeded moves the branches on
    for (int j = 0; j < n; ++j)
    {
        omega_[j] = omegaNow_[j];
        moment_[j] = xi.block<1, 3>(j, 3).transpose();
    }
}


std::vector<double> rbfq::RigidMotionRbfMethod::state() const
{
    std::vector<double> s;
    s.reserve(stateSize*omega_.size());
    for (std::size_t j = 0; j < omega_.size(); ++j)
    {
        for (int d = 0; d < 3; ++d)
        {
            s.push_back(omega_[j][d]);
        }
        for (int d = 0; d < 3; ++d)
        {
            s.push_back(moment_[j][d]);
        }
    }
    return s;
}


void rbfq::RigidMotionRbfMethod::setState(const std::vector<double>& s)
{
    if (s.size() != stateSize*omega_.size())
    {
        std::ostringstream msg;
        msg << "rigidMotionRbf: the state has " << s.size() << " values, "
            << stateSize*omega_.size() << " expected (" << stateSize
            << " per centre, " << omega_.size() << " centres): it was"
            << " written for other centres";
        throw InputError("state", msg.str());
    }
    for (std::size_t j = 0; j < omega_.size(); ++j)
    {
        for (int d = 0; d < 3; ++d)
        {
            omega_[j][d] = s[stateSize*j + d];
            moment_[j][d] = s[stateSize*j + 3 + d];
        }
        if (!omega_[j].allFinite() || !moment_[j].allFinite())
        {
            throw InputError("state", "rigidMotionRbf: non-finite state");
        }
    }
}

// ************************************************************************* //
