/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "ReducedInterpolator.H"
#include "PointSearch.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

// * * * * * * * * * * * * * * * ReductionOptions  * * * * * * * * * * * * * //

rbfq::ReductionOptions::ReductionOptions()
:
    mode(off),
    autoMinPoints(2000),
    active(false),
    tolerance(1e-3),
    reselectTolerance(1e-2),
    minCentres(32),
    maxCentres(4000),
    correctionRadius(0),
    correctionNeighbours(8),
    shareBegin(0),
    shareCount(-1),
    sumOverProcesses()
{}


std::vector<std::string> rbfq::ReductionOptions::modeNames()
{
    return std::vector<std::string>({"off", "on", "auto"});
}


rbfq::ReductionOptions::Mode rbfq::ReductionOptions::modeFromName
(
    const std::string& name
)
{
    if (name == "off" || name == "no" || name == "false")
    {
        return off;
    }
    if (name == "on" || name == "yes" || name == "true")
    {
        return on;
    }
    if (name == "auto")
    {
        return automatic;
    }
    throw InputError
    (
        "reduction", "Unknown reduction choice '" + name + "'", modeNames()
    );
}


void rbfq::ReductionOptions::check() const
{
    if (!(tolerance > 0 && tolerance < 1))
    {
        throw InputError
        (
            "reductionTolerance",
            "the reduction tolerance must be in (0, 1), not "
          + std::to_string(tolerance)
        );
    }
    if (!(reselectTolerance >= tolerance))
    {
        throw InputError
        (
            "reselectTolerance",
            "reselectTolerance must be at least reductionTolerance ("
          + std::to_string(tolerance) + "), not "
          + std::to_string(reselectTolerance)
        );
    }
    if (minCentres < 1 || maxCentres < minCentres)
    {
        throw InputError
        (
            "maxCentres",
            "need 1 <= minCentres <= maxCentres, not minCentres "
          + std::to_string(minCentres) + ", maxCentres "
          + std::to_string(maxCentres)
        );
    }
    if (!(correctionRadius >= 0))
    {
        throw InputError
        (
            "correctionRadius",
            "the correction radius must be > 0 (or 0: automatic), not "
          + std::to_string(correctionRadius)
        );
    }
    if (correctionNeighbours < 1)
    {
        throw InputError
        (
            "correctionNeighbours",
            "correctionNeighbours must be at least 1, not "
          + std::to_string(correctionNeighbours)
        );
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::unique_ptr<rbfq::RbfInterpolator> rbfq::ReducedInterpolator::system
(
    const std::vector<int>& idx
) const
{
    PointArray c(idx.size(), 3);
    for (std::size_t k = 0; k < idx.size(); ++k)
    {
        c.row(k) = boundary_.row(idx[k]);
    }
    return std::unique_ptr<RbfInterpolator>
    (
        new RbfInterpolator(c, kernel_, options_)
    );
}


Eigen::VectorXd rbfq::ReducedInterpolator::weightedNorms
(
    const Eigen::MatrixXd& m
) const
{
    if (columnWeights_.empty())
    {
        return m.rowwise().norm();
    }
    Eigen::RowVectorXd w(m.cols());
    for (Eigen::Index c = 0; c < m.cols(); ++c)
    {
        w[c] = columnWeights_[c];
    }
    return (m.array().rowwise()*w.array()).matrix().rowwise().norm();
}


Eigen::VectorXd rbfq::ReducedInterpolator::pointErrors
(
    const Eigen::MatrixXd& e,
    double scale
) const
{
    if (!(scale > 0))
    {
        return Eigen::VectorXd::Zero(e.rows());
    }
    return weightedNorms(e)/scale;
}


void rbfq::ReducedInterpolator::fitSubset
(
    RbfInterpolator& rbf,
    const std::vector<int>& idx,
    const Eigen::MatrixXd& values,
    Eigen::MatrixXd& e
) const
{
    Eigen::MatrixXd sub(idx.size(), values.cols());
    for (std::size_t k = 0; k < idx.size(); ++k)
    {
        sub.row(k) = values.row(idx[k]);
    }
    rbf.fitColumns(sub);

    RowMatrix at;
    if (&rbf == rbf_.get() && reduction_.active)
    {
        // The installed system evaluates at this process's share of the
        // boundary points too, after the points (install): its kernel
        // values there may be stored.  The other rows come from the other
        // processes: each fills its own and the sum completes the matrix
        const Eigen::Index first = shareFirst();
        const Eigen::Index count = shareSize();
        rbf.evaluateAtPoints(points_.rows(), count, at);
        if (reduction_.shareCount < 0)
        {
            e = values - at;
            return;
        }
        // Every process joins the sum, whatever its share (a collective)
        e.setZero(values.rows(), values.cols());
        e.middleRows(first, count) = values.middleRows(first, count) - at;
        reduction_.sumOverProcesses(e);
    }
    else
    {
        rbf.evaluate(boundary_, at);
        e = values - at;
    }
}


Eigen::Index rbfq::ReducedInterpolator::shareFirst() const
{
    return reduction_.shareCount < 0 ? 0 : reduction_.shareBegin;
}


Eigen::Index rbfq::ReducedInterpolator::shareSize() const
{
    return reduction_.shareCount < 0 ? nBoundary() : reduction_.shareCount;
}


std::vector<int> rbfq::ReducedInterpolator::seed
(
    const Eigen::MatrixXd& values
) const
{
    const int n = nBoundary();
    const int m = std::min(reduction_.minCentres, n);

    // The first: the largest value (lowest index on a tie)
    const Eigen::VectorXd mag = weightedNorms(values);
    int first = 0;
    for (int i = 1; i < n; ++i)
    {
        if (mag[i] > mag[first])
        {
            first = i;
        }
    }

    // Then each the farthest from those chosen
    std::vector<int> chosen(1, first);
    Eigen::VectorXd d =
        (boundary_.rowwise() - boundary_.row(first)).rowwise().norm();
    while (static_cast<int>(chosen.size()) < m)
    {
        int far = 0;
        for (int i = 1; i < n; ++i)
        {
            if (d[i] > d[far])
            {
                far = i;
            }
        }
        if (!(d[far] > 0))
        {
            break;
        }
        chosen.push_back(far);
        d = d.cwiseMin
        (
            (boundary_.rowwise() - boundary_.row(far)).rowwise().norm()
        );
    }
    return chosen;
}


void rbfq::ReducedInterpolator::select(const Eigen::MatrixXd& values)
{
    const int n = nBoundary();
    const double scale = weightedNorms(values).maxCoeff();

    std::vector<int> current = selected_.empty() ? seed(values) : selected_;
    std::unique_ptr<RbfInterpolator> rbf;
    std::vector<int> good;
    std::unique_ptr<RbfInterpolator> goodRbf;
    Eigen::MatrixXd e, goodE;
    double goodError = 0;
    std::string stop;

    while (true)
    {
        try
        {
            rbf = system(current);
            fitSubset(*rbf, current, values, e);
        }
        catch (const NumericalError&)
        {
            if (goodRbf)
            {
                stop = ", stopped: the next set is too ill-conditioned";
                break;
            }
            throw;
        }
        good = current;
        goodRbf = std::move(rbf);
        goodE = e;

        const Eigen::VectorXd err = pointErrors(e, scale);
        const double worst = err.maxCoeff();
        goodError = worst;
        const int size = static_cast<int>(current.size());
        if (worst <= reduction_.tolerance || size >= n)
        {
            break;
        }
        if (size >= reduction_.maxCentres)
        {
            stop = ", stopped at maxCentres before reductionTolerance";
            break;
        }

        // The candidates: worst first (lowest index on a tie)
        std::vector<char> inSet(n, 0);
        for (const int i : current)
        {
            inSet[i] = 1;
        }
        std::vector<int> order;
        for (int i = 0; i < n; ++i)
        {
            if (!inSet[i] && err[i] > reduction_.tolerance)
            {
                order.push_back(i);
            }
        }
        std::stable_sort
        (
            order.begin(),
            order.end(),
            [&err](int a, int b) { return err[a] > err[b]; }
        );

        // A batch of well separated ones
        const int room = reduction_.maxCentres - size;
        const int batch = std::min(room, std::max(1, size/2));
        PointArray cur(size, 3);
        for (int k = 0; k < size; ++k)
        {
            cur.row(k) = boundary_.row(current[k]);
        }
        const PointSearch inCurrent(cur);
        std::vector<int> added;
        for (const int i : order)
        {
            if (static_cast<int>(added.size()) >= batch)
            {
                break;
            }
            const Vec3 x(boundary_.row(i).transpose());
            const double spacing = inCurrent.nearest(x).second;
            bool apart = true;
            for (const int j : added)
            {
                if ((boundary_.row(j).transpose() - x).norm() <= spacing)
                {
                    apart = false;
                    break;
                }
            }
            if (apart)
            {
                added.push_back(i);
            }
        }
        if (added.empty())
        {
            break;
        }
        current.insert(current.end(), added.begin(), added.end());
    }

    selected_ = good;
    errors_ = goodE;
    error_ = goodError;
    install(std::move(goodRbf));

    std::ostringstream msg;
    msg << "selected " << selected_.size() << " of " << n
        << " centres, boundary error " << std::setprecision(2)
        << std::scientific << error_ << stop;
    event_ = msg.str();
}


void rbfq::ReducedInterpolator::install(std::unique_ptr<RbfInterpolator> rbf)
{
    rbf_ = std::move(rbf);
    if (reduction_.active)
    {
        // The points, then the boundary points, at which each step's fit
        // measures its error (fitSubset)
        PointArray at(points_.rows() + shareSize(), 3);
        at.topRows(points_.rows()) = points_;
        at.bottomRows(shareSize()) =
            boundary_.middleRows(shareFirst(), shareSize());
        rbf_->setEvaluationPoints(at);
    }
    else
    {
        rbf_->setEvaluationPoints(points_);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::ReducedInterpolator::ReducedInterpolator
(
    const PointArray& boundary,
    std::shared_ptr<const Kernel> kernel,
    const RbfOptions& options,
    const ReductionOptions& reduction,
    const PointArray& points
)
:
    boundary_(boundary),
    kernel_(kernel),
    options_(options),
    reduction_(reduction),
    points_(points),
    diagonal_(0),
    columnWeights_(),
    selected_(),
    rbf_(),
    correction_(),
    errors_(),
    error_(0),
    zero_(true),
    event_()
{
    if (boundary_.rows() == 0)
    {
        throw InputError("centres", "ReducedInterpolator: no boundary points");
    }
    diagonal_ =
        (boundary_.colwise().maxCoeff() - boundary_.colwise().minCoeff())
       .norm();
    const double diagonal = diagonal_;
    reduction_.active =
        reduction_.mode == ReductionOptions::on
     || (
            reduction_.mode == ReductionOptions::automatic
         && nBoundary() >= reduction_.autoMinPoints
         && !RbfInterpolator::smallSupport(*kernel_, nBoundary(), diagonal)
        );
    // Nothing to gain below the seed's size
    if (nBoundary() <= reduction_.minCentres)
    {
        reduction_.active = false;
    }
    reduction_.check();
    if
    (
        reduction_.shareCount >= 0
     && (
            reduction_.shareBegin < 0
         || reduction_.shareBegin + reduction_.shareCount > nBoundary()
         || !reduction_.sumOverProcesses
        )
    )
    {
        throw Error
        (
            "ReducedInterpolator: a share of the boundary points needs a"
            " range within the " + std::to_string(nBoundary())
          + " points and sumOverProcesses"
        );
    }
    if (reduction_.active && reduction_.correctionRadius == 0)
    {
        reduction_.correctionRadius = 0.25*diagonal;
    }

    if (reduction_.active)
    {
        correction_.reset
        (
            new WallCorrection
            (
                boundary_,
                points_,
                reduction_.correctionNeighbours,
                reduction_.correctionRadius
            )
        );
    }
    else
    {
        selected_.resize(nBoundary());
        for (int i = 0; i < nBoundary(); ++i)
        {
            selected_[i] = i;
        }
        install(system(selected_));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::ReducedInterpolator::setColumnWeights
(
    const std::vector<double>& weights
)
{
    for (const double w : weights)
    {
        if (!(w > 0))
        {
            throw Error("ReducedInterpolator: column weights must be > 0");
        }
    }
    columnWeights_ = weights;
}


void rbfq::ReducedInterpolator::fitColumns(const Eigen::MatrixXd& values)
{
    if (values.rows() != nBoundary())
    {
        std::ostringstream msg;
        msg << "ReducedInterpolator: " << values.rows() << " values for "
            << nBoundary() << " boundary points";
        throw Error(msg.str());
    }
    if
    (
        !columnWeights_.empty()
     && static_cast<Eigen::Index>(columnWeights_.size()) != values.cols()
    )
    {
        throw Error("ReducedInterpolator: column weights do not fit the values");
    }
    event_.clear();

    if (!reduction_.active)
    {
        rbf_->fitColumns(values);
        zero_ = false;
        return;
    }

    zero_ = !(values.cwiseAbs().maxCoeff() > 0);
    if (zero_)
    {
        errors_.setZero(nBoundary(), values.cols());
        error_ = 0;
        return;
    }

    if (selected_.empty())
    {
        select(values);
        return;
    }

    fitSubset(*rbf_, selected_, values, errors_);
    error_ = pointErrors(errors_, weightedNorms(values).maxCoeff()).maxCoeff();
    if
    (
        error_ > reduction_.reselectTolerance
     && nCentres() < std::min(nBoundary(), reduction_.maxCentres)
    )
    {
        select(values);
        event_ = "error grew past reselectTolerance: " + event_;
    }
}


void rbfq::ReducedInterpolator::fit(const PointArray& values)
{
    fitColumns(Eigen::MatrixXd(values));
}


void rbfq::ReducedInterpolator::evaluateAtPoints(RowMatrix& out) const
{
    if (zero_ || !rbf_)
    {
        out.setZero(points_.rows(), std::max<Eigen::Index>(errors_.cols(), 3));
        return;
    }
    if (reduction_.active)
    {
        rbf_->evaluateAtPoints(0, points_.rows(), out);
    }
    else
    {
        rbf_->evaluateAtPoints(out);
    }
    if (correction_)
    {
        correction_->add(errors_, out);
    }
}


void rbfq::ReducedInterpolator::evaluateAtPoints(PointArray& out) const
{
    if (!correction_ && rbf_ && !zero_)
    {
        rbf_->evaluateAtPoints(out);
        return;
    }
    RowMatrix all;
    evaluateAtPoints(all);
    if (all.cols() != 3)
    {
        throw Error("ReducedInterpolator: three columns expected");
    }
    out = all;
}


void rbfq::ReducedInterpolator::setSelection(const std::vector<int>& idx)
{
    if (!reduction_.active)
    {
        if (idx.size() != selected_.size())
        {
            throw InputError
            (
                "selection",
                "a reduced selection was given, but the reduction is off"
            );
        }
        return;
    }
    std::vector<char> seen(nBoundary(), 0);
    for (const int i : idx)
    {
        if (i < 0 || i >= nBoundary() || seen[i])
        {
            throw InputError
            (
                "selection",
                "the centre selection does not fit these boundary points"
                " (index " + std::to_string(i) + " of "
              + std::to_string(nBoundary()) + ")"
            );
        }
        seen[i] = 1;
    }
    selected_ = idx;
    rbf_.reset();
    if (!selected_.empty())
    {
        install(system(selected_));
    }
}

// ************************************************************************* //
