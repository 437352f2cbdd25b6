/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RigidMotionRbfMethod.H"
#include "Twist.H"
#include "stopWatch.H"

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
    field_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::MethodKeywords rbfq::RigidMotionRbfMethod::keywords()
{
    MethodKeywords k;
    k.names = {"rotationTaper"};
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
}


std::string rbfq::RigidMotionRbfMethod::type() const
{
    return "rigidMotionRbf";
}


std::string rbfq::RigidMotionRbfMethod::description() const
{
    if (taper_.length() <= 0)
    {
        return ", no rotation taper";
    }
    std::size_t nNear = 0;
    for (int j = 0; j < nCentres(); ++j)
    {
        nNear += taper_.nNear(j) > 0;
    }
    std::ostringstream os;
    os.precision(3);
    os  << ", rotation taper " << taper_.length() << " (" << nNear
        << " centres near another body)";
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

    // Only the components that are not zero everywhere (2D: three)
    std::vector<int> active;
    for (int c = 0; c < stateSize; ++c)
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

        double full[stateSize];
        for (Eigen::Index i = 0; i < points_.rows(); ++i)
        {
            for (int c = 0; c < stateSize; ++c)
            {
                full[c] = 0;
            }
            for (std::size_t k = 0; k < active.size(); ++k)
            {
                full[active[k]] = field_(i, k);
            }
            const Vec3 w(full[0], full[1], full[2]);
            const Vec3 v(full[3], full[4], full[5]);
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
