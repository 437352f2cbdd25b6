/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RbfInterpolator.H"
#include "DenseCholeskySolver.H"
#include "DenseIndefiniteSolver.H"
#include "SparseCholeskySolver.H"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * * //

namespace
{

//- Centres closer than this times the bounding-box diagonal are duplicates
const double duplicateTolerance = 1e-12;

//- fit(): a larger relative residual is untrustworthy
const double residualTolerance = 1e-6;

//- fit(): refine only when the relative residual of the first solve is
//  above this (far below residualTolerance, far above round-off for any
//  system the condition limit lets through: one solve per step otherwise)
const double refineTolerance = 1e-10;

//- fit(): at most this many steps of iterative refinement
const int maxRefinements = 2;

//- Polynomial: smallest accepted ratio of P's singular values
const double rankTolerance = 1e-10;

//- Tree evaluation when the support radius is below this fraction of the
//  centres' bounding-box diagonal ...
const double treeFraction = 0.2;

//- ... and there are at least this many centres
const int treeMinCentres = 64;

//- Points per block of the product with the stored values
const Eigen::Index cacheBlock = 256;

//- Format a number for messages
std::string str(double x)
{
    std::ostringstream os;
    os.precision(3);
    os << x;
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * RbfOptions  * * * * * * * * * * * * * * * //

rbfq::RbfOptions::RbfOptions()
:
    polynomial(false),
    polynomialDirections{true, true, true},
    solver(automatic),
    regularization(0),
    maxConditionNumber(1e12),
    evaluation(automaticEvaluation),
    storage(automaticStorage),
    evaluationCacheMiB(512),
    distanceScale{1, 1, 1}
{}


bool rbfq::RbfOptions::anisotropic() const
{
    return
        distanceScale[0] != 1 || distanceScale[1] != 1 || distanceScale[2] != 1;
}


rbfq::PointArray rbfq::RbfOptions::scaled(const PointArray& x) const
{
    PointArray s(x);
    if (anisotropic())
    {
        for (int d = 0; d < 3; ++d)
        {
            s.col(d) *= distanceScale[d];
        }
    }
    return s;
}


rbfq::Vec3 rbfq::RbfOptions::scaled(const Vec3& x) const
{
    return Vec3
    (
        x[0]*distanceScale[0], x[1]*distanceScale[1], x[2]*distanceScale[2]
    );
}


std::vector<std::string> rbfq::RbfOptions::solverNames()
{
    return std::vector<std::string>{"automatic", "cholesky", "indefinite"};
}


rbfq::RbfOptions::Solver rbfq::RbfOptions::solverFromName
(
    const std::string& name
)
{
    const std::vector<std::string> names = solverNames();
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        if (names[i] == name)
        {
            return static_cast<Solver>(i);
        }
    }
    throw InputError
    (
        "solver",
        "Unknown solver '" + name + "'. Valid choices: " + joinNames(names),
        names
    );
}


std::string rbfq::RbfOptions::solverName(Solver s)
{
    return solverNames()[static_cast<std::size_t>(s)];
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void rbfq::RbfInterpolator::checkCentres()
{
    const int n = nCentres();
    if (n == 0)
    {
        throw InputError("centres", "RbfInterpolator: no centres given");
    }
    for (int i = 0; i < n; ++i)
    {
        if (!centres_.row(i).allFinite())
        {
            throw NumericalError
            (
                "RbfInterpolator: centre " + std::to_string(i)
              + " has a non-finite coordinate"
            );
        }
    }

    const Vec3 lo = centres_.colwise().minCoeff().transpose();
    const Vec3 hi = centres_.colwise().maxCoeff().transpose();
    diagonal_ = (hi - lo).norm();
    polyOrigin_ = 0.5*(lo + hi);
    const double halfExtent = 0.5*(hi - lo).maxCoeff();
    polyInvScale_ = halfExtent > 0 ? 1/halfExtent : 1;

    cx_ = centres_.col(0).array();
    cy_ = centres_.col(1).array();
    cz_ = centres_.col(2).array();

    search_.reset(new PointSearch(centres_));

    // Duplicates
    const double tol = duplicateTolerance*diagonal_;
    std::vector<PointSearch::Hit> hits;
    for (int i = 0; i < n; ++i)
    {
        int j = -1;
        double d = 0;
        if (tol == 0)
        {
            j = (i == 0 && n > 1) ? 1 : -1;
        }
        else
        {
            search_->withinRadius(centres_.row(i).transpose(), tol, hits);
            for (const auto& h : hits)
            {
                if (h.first != i)
                {
                    j = h.first;
                    d = h.second;
                    break;
                }
            }
        }
        if (j >= 0)
        {
            std::ostringstream msg;
            msg << "RbfInterpolator: centres " << std::min(i, j) << " and "
                << std::max(i, j) << " coincide (distance " << d
                << ", below " << duplicateTolerance
                << " times the centres' bounding-box diagonal " << diagonal_
                << "): the RBF system would be singular.  Remove duplicate"
                << " points (e.g. points shared by two patches) first.";
            throw NumericalError(msg.str());
        }
    }
}


void rbfq::RbfInterpolator::checkOptions() const
{
    const std::string k = kernel_->name();
    const bool cpd = kernel_->conditionallyPositiveDefinite();

    if (cpd && !options_.polynomial)
    {
        throw InputError
        (
            "polynomial",
            "Kernel " + k + " is only conditionally positive definite: its"
            " RBF system is singular or indefinite without the linear"
            " polynomial.  Set polynomial true, or choose a positive definite"
            " kernel (e.g. WendlandC2, Gaussian, inverseMultiquadric)."
        );
    }
    if (cpd && options_.solver == RbfOptions::cholesky)
    {
        throw InputError
        (
            "solver",
            "Kernel " + k + " is only conditionally positive definite: its"
            " system is indefinite and has no Cholesky factorization.  Use"
            " solver indefinite (or automatic).",
            RbfOptions::solverNames()
        );
    }
    if (!(options_.regularization >= 0 && options_.regularization < 1e300))
    {
        throw InputError
        (
            "regularization",
            "regularization " + str(options_.regularization)
          + " is invalid: it must be finite and >= 0 (0: none)"
        );
    }
    if (!(options_.maxConditionNumber > 1))
    {
        throw InputError
        (
            "maxConditionNumber",
            "maxConditionNumber " + str(options_.maxConditionNumber)
          + " is invalid: it must be > 1"
        );
    }
    for (int d = 0; d < 3; ++d)
    {
        const double f = options_.distanceScale[d];
        if (!(f > 0 && f < 1e300))
        {
            throw InputError
            (
                "distanceScaling",
                "distanceScaling factor " + str(f) + " (component "
              + std::to_string(d) + ") is invalid: every factor must be"
                " finite and > 0 (1: no scaling)"
            );
        }
    }
    if
    (
        options_.evaluation == RbfOptions::treeEvaluation
     && !kernel_->compact()
    )
    {
        throw InputError
        (
            "evaluation",
            "Tree evaluation needs a compact kernel; " + k + " is global"
        );
    }
}


void rbfq::RbfInterpolator::setPolynomial()
{
    polyDirections_.clear();
    nPoly_ = 0;
    if (!options_.polynomial)
    {
        P_.resize(nCentres(), 0);
        return;
    }
    for (int d = 0; d < 3; ++d)
    {
        if (options_.polynomialDirections[d])
        {
            polyDirections_.push_back(d);
        }
    }
    nPoly_ = 1 + static_cast<int>(polyDirections_.size());

    const int n = nCentres();
    P_.resize(n, nPoly_);
    for (int i = 0; i < n; ++i)
    {
        double b[4];
        polynomialBasis(centres_.row(i).transpose(), b);
        for (int k = 0; k < nPoly_; ++k)
        {
            P_(i, k) = b[k];
        }
    }

    // Rank: the centres must determine the polynomial
    bool deficient = n < nPoly_;
    if (!deficient)
    {
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P_);
        const Eigen::VectorXd& s = svd.singularValues();
        deficient = !(s(s.size() - 1) > rankTolerance*s(0));
    }
    if (deficient)
    {
        std::ostringstream msg;
        msg << "RbfInterpolator: the linear polynomial (1";
        const char* xyz[3] = {"x", "y", "z"};
        for (const int d : polyDirections_)
        {
            msg << ", " << xyz[d];
        }
        msg << ") is not determined by the " << n << " centres: they lie"
            << " on a plane, a line or a point.  For a one-cell-thick 2D"
            << " case switch off the empty direction in polynomialDirections"
            << " (e.g. (1 1 0)).";
        throw InputError("polynomialDirections", msg.str());
    }
}


void rbfq::RbfInterpolator::polynomialBasis(const Vec3& x, double* b) const
{
    b[0] = polyAmplitude_;
    for (std::size_t k = 0; k < polyDirections_.size(); ++k)
    {
        const int d = polyDirections_[k];
        b[k + 1] = polyAmplitude_*(x[d] - polyOrigin_[d])*polyInvScale_;
    }
}


Eigen::MatrixXd rbfq::RbfInterpolator::assemblePhi() const
{
    const int n = nCentres();
    Eigen::MatrixXd phi(n, n);
    Eigen::ArrayXd r(n);
    for (int j = 0; j < n; ++j)
    {
        r =
        (
            (cx_ - cx_[j]).square()
          + (cy_ - cy_[j]).square()
          + (cz_ - cz_[j]).square()
        ).sqrt();
        // exact zero on the diagonal, symmetric to the last bit
        r[j] = 0;
        kernel_->values(r.data(), phi.col(j).data(), n);
    }
    // Make it exactly symmetric (the distance is computed both ways)
    phi.triangularView<Eigen::StrictlyLower>() = phi.transpose();
    return phi;
}


void rbfq::RbfInterpolator::factorize()
{
    const int n = nCentres();
    const bool cpd = kernel_->conditionallyPositiveDefinite();
    bool useCholesky = !cpd;
    if (options_.solver == RbfOptions::indefinite)
    {
        useCholesky = false;
    }

    sparse_ =
        useCholesky
     && kernel_->compact()
     && options_.storage != RbfOptions::denseStorage
     && (
            options_.storage == RbfOptions::sparseStorage
         || smallSupport(*kernel_, n, diagonal_)
        );

    bool ok = false;
    if (sparse_)
    {
        saddle_ = false;
        double maxAbs = 0;
        ok = factorizeSparse(maxAbs);
        polyAmplitude_ = maxAbs > 0 ? maxAbs : 1;
        setPolynomial();
    }
    else
    {
    Eigen::MatrixXd phi = assemblePhi();
    const double maxAbs = phi.cwiseAbs().maxCoeff();
    shift_ = options_.regularization*maxAbs;
    phi.diagonal().array() += shift_;

    polyAmplitude_ = maxAbs > 0 ? maxAbs : 1;
    setPolynomial();

    if (useCholesky)
    {
        saddle_ = false;
        solver_.reset(new DenseCholeskySolver());
        ok = solver_->factorize(std::move(phi));
    }
    else
    {
        saddle_ = true;
        const int m = nPoly_;
        Eigen::MatrixXd a(n + m, n + m);
        a.topLeftCorner(n, n) = phi;
        phi.resize(0, 0);
        a.topRightCorner(n, m) = P_;
        a.bottomLeftCorner(m, n) = P_.transpose();
        a.bottomRightCorner(m, m).setZero();
        solver_.reset(new DenseIndefiniteSolver());
        ok = solver_->factorize(std::move(a));
    }
    }

    const double rc = solver_->rcond();
    condition_ =
        rc > 0 ? 1/rc : std::numeric_limits<double>::infinity();

    if (!ok || !(condition_ <= options_.maxConditionNumber))
    {
        throw NumericalError(conditioningMessage(!ok, condition_));
    }

    // Schur complement of the polynomial, Cholesky path
    if (!saddle_ && nPoly_ > 0)
    {
        solver_->solve(P_, phiInvP_);
        const Eigen::MatrixXd s = P_.transpose()*phiInvP_;
        schur_.compute(s);
        if
        (
            schur_.info() != Eigen::Success
         || !(schur_.rcond()*options_.maxConditionNumber >= 1)
        )
        {
            throw NumericalError
            (
                "RbfInterpolator: the Schur complement P^T Phi^-1 P of the"
                " polynomial is singular or ill-conditioned (kernel "
              + kernel_->name() + ", " + kernel_->parameterDescription()
              + "): check the centres and polynomialDirections"
            );
        }
    }
}


bool rbfq::RbfInterpolator::factorizeSparse(double& maxAbs)
{
    const int n = nCentres();
    const double rs = kernel_->supportRadius();
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<PointSearch::Hit> hits;
    std::vector<double> r, phi;
    const double zero = 0;
    double phi0 = 0;
    kernel_->values(&zero, &phi0, 1);
    maxAbs = std::abs(phi0);
    for (int j = 0; j < n; ++j)
    {
        search_->withinRadius(centres_.row(j).transpose(), rs, hits);
        r.clear();
        std::vector<int> idx;
        for (const PointSearch::Hit& h : hits)
        {
            // each pair once (i >= j), mirrored: exactly symmetric
            if (h.first > j)
            {
                idx.push_back(h.first);
                r.push_back(h.second);
            }
        }
        phi.resize(r.size());
        kernel_->values(r.data(), phi.data(), static_cast<int>(r.size()));
        for (std::size_t k = 0; k < idx.size(); ++k)
        {
            if (phi[k] != 0)
            {
                triplets.push_back(Eigen::Triplet<double>(idx[k], j, phi[k]));
                triplets.push_back(Eigen::Triplet<double>(j, idx[k], phi[k]));
                maxAbs = std::max(maxAbs, std::abs(phi[k]));
            }
        }
        triplets.push_back(Eigen::Triplet<double>(j, j, phi0));
    }
    shift_ = options_.regularization*maxAbs;
    SparseCholeskySolver::SparseMatrix a(n, n);
    a.setFromTriplets(triplets.begin(), triplets.end());
    triplets.clear();
    if (shift_ > 0)
    {
        for (int j = 0; j < n; ++j)
        {
            a.coeffRef(j, j) += shift_;
        }
    }
    std::unique_ptr<SparseCholeskySolver> s(new SparseCholeskySolver());
    const bool ok = s->factorizeSparse(std::move(a));
    solver_.reset(s.release());
    return ok;
}


void rbfq::RbfInterpolator::kernelBlock
(
    const Eigen::Index start,
    double* phi
) const
{
    const int n = nCentres();
    const Eigen::Index len = std::min(cacheBlock, evalPoints_.rows() - start);
    const auto px = evalPoints_.col(0).segment(start, len).array();
    const auto py = evalPoints_.col(1).segment(start, len).array();
    const auto pz = evalPoints_.col(2).segment(start, len).array();
    Eigen::ArrayXd r(cacheBlock);
    for (int j = 0; j < n; ++j)
    {
        r.head(len) =
        (
            (cx_[j] - px).square()
          + (cy_[j] - py).square()
          + (cz_[j] - pz).square()
        ).sqrt();
        kernel_->values(r.data(), phi + j*cacheBlock, int(len));
    }
}


void rbfq::RbfInterpolator::setEvaluationPoints(const PointArray& x)
{
    evalPoints_ = options_.scaled(x);
    stencilStart_.clear();
    stencilIndex_.clear();
    stencilPhi_.clear();
    evalPhi_.resize(0, 0);
    if (!useTree_)
    {
        // The kernel values of as many blocks of cacheBlock points as fit
        // in evaluationCacheMiB, once, instead of every step; the other
        // blocks' are computed each step by the same code (so a point's
        // value is the same, to the bit, whether its block is stored)
        const int n = nCentres();
        const Eigen::Index nBlocks = (x.rows() + cacheBlock - 1)/cacheBlock;
        const double blockMiB =
            double(cacheBlock)*n*sizeof(double)/(1024.0*1024.0);
        const Eigen::Index nStored = std::min
        (
            nBlocks,
            Eigen::Index(std::floor(options_.evaluationCacheMiB/blockMiB))
        );
        if (nStored > 0)
        {
            // Block b: columns b*n .. b*n + n - 1, contiguous, so that each
            // step reads it in one sweep
            evalPhi_.setZero(cacheBlock, nStored*n);
            for (Eigen::Index b = 0; b < nStored; ++b)
            {
                kernelBlock(b*cacheBlock, evalPhi_.col(b*n).data());
            }
        }
        return;
    }
    const double rs = kernel_->supportRadius();
    std::vector<PointSearch::Hit> hits;
    std::vector<double> r, phi;
    stencilStart_.reserve(x.rows() + 1);
    stencilStart_.push_back(0);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
    {
        search_->withinRadius(evalPoints_.row(i).transpose(), rs, hits);
        r.resize(hits.size());
        phi.resize(hits.size());
        for (std::size_t k = 0; k < hits.size(); ++k)
        {
            r[k] = hits[k].second;
        }
        kernel_->values(r.data(), phi.data(), static_cast<int>(r.size()));
        for (std::size_t k = 0; k < hits.size(); ++k)
        {
            if (phi[k] != 0)
            {
                stencilIndex_.push_back(hits[k].first);
                stencilPhi_.push_back(phi[k]);
            }
        }
        stencilStart_.push_back(static_cast<long>(stencilIndex_.size()));
    }
}


template<class Out>
void rbfq::RbfInterpolator::evaluateCached
(
    const Eigen::Index first,
    const Eigen::Index count,
    Out& out
) const
{
    const Eigen::Index end = first + count;
    const int n = nCentres();
    const int m = static_cast<int>(weights_.cols());
    out.resize(count, m);
    // Each point's sum runs over the centres in order, whatever block it is
    // in: a point gets the same value whichever processor holds it
    Eigen::MatrixXd acc(cacheBlock, m);
    Eigen::MatrixXd computed;
    double b[4];
    for
    (
        Eigen::Index start = (first/cacheBlock)*cacheBlock;
        start < end;
        start += cacheBlock
    )
    {
        const Eigen::Index from = std::max(first, start);
        const Eigen::Index to = std::min(end, start + cacheBlock);
        const Eigen::Index block = start/cacheBlock;
        const double* phi = nullptr;
        if (block < storedBlocks())
        {
            phi = evalPhi_.col(block*n).data();
        }
        else
        {
            // Beyond the stored blocks: this block's values, now, by the
            // code that stored the others (rows past the last point are
            // not used)
            if (computed.rows() == 0)
            {
                computed.setZero(cacheBlock, n);
            }
            kernelBlock(start, computed.data());
            phi = computed.data();
        }
        acc.setZero();
        int j = 0;
        // Four centres at a time (the same sums, fewer loads and stores)
        for (; j + 4 <= n; j += 4, phi += 4*cacheBlock)
        {
            const double* p0 = phi;
            const double* p1 = phi + cacheBlock;
            const double* p2 = phi + 2*cacheBlock;
            const double* p3 = phi + 3*cacheBlock;
            for (int c = 0; c < m; ++c)
            {
                const double w0 = weights_(j, c);
                const double w1 = weights_(j + 1, c);
                const double w2 = weights_(j + 2, c);
                const double w3 = weights_(j + 3, c);
                double* a = acc.col(c).data();
                for (Eigen::Index i = 0; i < cacheBlock; ++i)
                {
                    a[i] = (((a[i] + w0*p0[i]) + w1*p1[i]) + w2*p2[i])
                      + w3*p3[i];
                }
            }
        }
        for (; j < n; ++j, phi += cacheBlock)
        {
            for (int c = 0; c < m; ++c)
            {
                const double w = weights_(j, c);
                double* a = acc.col(c).data();
                for (Eigen::Index i = 0; i < cacheBlock; ++i)
                {
                    a[i] += w*phi[i];
                }
            }
        }
        for (Eigen::Index i = from; i < to; ++i)
        {
            auto o = out.row(i - first);
            o = acc.row(i - start);
            if (nPoly_ > 0)
            {
                polynomialBasis(evalPoints_.row(i).transpose(), b);
                for (int k = 0; k < nPoly_; ++k)
                {
                    o += b[k]*polyCoeffs_.row(k);
                }
            }
        }
    }
}


Eigen::Index rbfq::RbfInterpolator::storedEvaluationPoints() const
{
    return std::min(storedBlocks()*cacheBlock, evalPoints_.rows());
}


Eigen::Index rbfq::RbfInterpolator::storedBlocks() const
{
    return nCentres() > 0 ? evalPhi_.cols()/nCentres() : 0;
}


void rbfq::RbfInterpolator::evaluateAt(Eigen::Index i, double* out) const
{
    const int nc = static_cast<int>(weights_.cols());
    Eigen::Map<Eigen::VectorXd> o(out, nc);
    const Vec3 x(evalPoints_.row(i).transpose());
    o.setZero();
    for (long k = stencilStart_[i]; k < stencilStart_[i + 1]; ++k)
    {
        o += stencilPhi_[k]*weights_.row(stencilIndex_[k]).transpose();
    }
    if (nPoly_ > 0)
    {
        double b[4];
        polynomialBasis(x, b);
        for (int k = 0; k < nPoly_; ++k)
        {
            o += b[k]*polyCoeffs_.row(k).transpose();
        }
    }
}


void rbfq::RbfInterpolator::evaluateAtPoints(RowMatrix& out) const
{
    evaluateAtPoints(0, evalPoints_.rows(), out);
}


void rbfq::RbfInterpolator::evaluateAtPoints
(
    const Eigen::Index first,
    const Eigen::Index count,
    RowMatrix& out
) const
{
    if (first < 0 || count < 0 || first + count > evalPoints_.rows())
    {
        throw Error
        (
            "RbfInterpolator::evaluateAtPoints: points "
          + std::to_string(first) + " to " + std::to_string(first + count)
          + " asked of " + std::to_string(evalPoints_.rows())
        );
    }
    if (evalPhi_.size())
    {
        evaluateCached(first, count, out);
        return;
    }
    if (stencilStart_.empty())
    {
        const PointArray x(evalPoints_.middleRows(first, count));
        evaluateScaled(x, out);
        return;
    }
    out.resize(count, weights_.cols());
    for (Eigen::Index i = 0; i < count; ++i)
    {
        evaluateAt(first + i, out.row(i).data());
    }
}


void rbfq::RbfInterpolator::evaluateAtPoints(PointArray& out) const
{
    if (stencilStart_.empty() && !evalPhi_.size())
    {
        evaluateScaled(evalPoints_, out);
        return;
    }
    if (weights_.cols() != 3)
    {
        throw InputError
        (
            "values",
            "RbfInterpolator::evaluateAtPoints: the fit has "
          + std::to_string(weights_.cols()) + " columns, not 3"
        );
    }
    if (evalPhi_.size())
    {
        evaluateCached(0, evalPoints_.rows(), out);
        return;
    }
    out.resize(evalPoints_.rows(), 3);
    for (Eigen::Index i = 0; i < evalPoints_.rows(); ++i)
    {
        evaluateAt(i, out.row(i).data());
    }
}


double rbfq::RbfInterpolator::minimumSpacing() const
{
    const int n = nCentres();
    double best = std::numeric_limits<double>::infinity();
    for (int j = 1; j < n; ++j)
    {
        const int m = j;
        const double d2 =
        (
            (cx_.head(m) - cx_[j]).square()
          + (cy_.head(m) - cy_[j]).square()
          + (cz_.head(m) - cz_[j]).square()
        ).minCoeff();
        best = std::min(best, d2);
    }
    return std::sqrt(best);
}


std::string rbfq::RbfInterpolator::conditioningMessage
(
    bool failed,
    double condition
) const
{
    const std::string k = kernel_->name();
    const std::string par = kernel_->parameterName();
    const double L = diagonal_;
    const double q = minimumSpacing();

    std::ostringstream m;
    m << "RbfInterpolator: the RBF system is "
      << (failed ? "numerically singular: its " + solver_->name()
          + " factorization failed" : std::string("ill-conditioned"))
      << ".\n"
      << "    kernel " << k << " (" << kernel_->parameterDescription()
      << "), " << nCentres() << " centres"
      << (options_.polynomial ? ", with the linear polynomial" : "")
      << (shift_ > 0 ? ", regularization " + str(options_.regularization) : "")
      << "\n    estimated condition number: ";
    if (failed && !saddle_)
    {
        m << "not estimated by Cholesky (factorization failed); LU estimate ";
    }
    if (std::isfinite(condition))
    {
        m << str(condition);
    }
    else
    {
        m << "infinite";
    }
    m << " (maxConditionNumber " << str(options_.maxConditionNumber) << ")\n"
      << "    Weights from this system would be garbage: refusing to use it."
      << "\n    The centres span a bounding-box diagonal L = " << str(L)
      << "; the closest two are q = " << str(q) << " apart.\n"
      << "    Remedies:\n";

    if (par == "shapeParameter")
    {
        const double eps = kernel_->parameter();
        m << "    - a shape parameter scaled to the geometry: the conditioning"
          << " of " << k << " degrades as shapeParameter*q -> 0 (now "
          << str(eps*q) << "; shapeParameter*L = " << str(eps*L) << ").  A"
          << " larger shapeParameter (try " << str(std::max(10*eps, 1/L))
          << ") conditions better but narrows the kernel; about 1/L = "
          << str(1/L) << " gives the smoothest motion and is the worst"
          << " conditioned.\n";
    }
    else if (par == "supportRadius")
    {
        m << "    - a smaller supportRadius: the conditioning degrades as"
          << " supportRadius/q grows (now " << str(kernel_->parameter()/q)
          << "); keep it above the largest distance from a mesh point to its"
          << " closest boundary point.\n";
    }
    else
    {
        m << "    - " << k << " has no parameter to tune: choose another"
          << " kernel.\n";
    }
    if (!kernel_->compact())
    {
        m << "    - a compact kernel, e.g. kernel WendlandC2 with supportRadius"
          << " about the domain size (here about " << str(L) << "): its"
          << " conditioning degrades only algebraically.\n";
    }
    m << "    - a small diagonal regularization switched on knowingly, e.g."
      << " regularization 1e-8 (relative to the largest entry of Phi): the"
      << " motion then no longer matches the boundary values exactly.\n"
      << "    - or raise maxConditionNumber knowingly: the weights lose about"
      << " log10(condition number) digits.";
    return m.str();
}


void rbfq::RbfInterpolator::solveSystem
(
    const Eigen::MatrixXd& F,
    const Eigen::MatrixXd& G,
    Eigen::MatrixXd& W,
    Eigen::MatrixXd& C
) const
{
    const int n = nCentres();
    const int m = nPoly_;
    if (saddle_)
    {
        Eigen::MatrixXd rhs(n + m, F.cols());
        rhs.topRows(n) = F;
        rhs.bottomRows(m) = G;
        Eigen::MatrixXd x;
        solver_->solve(rhs, x);
        W = x.topRows(n);
        C = x.bottomRows(m);
    }
    else if (m > 0)
    {
        // Phi W + P C = F, P^T W = G:
        // W = Phi^-1 (F - P C), S C = P^T Phi^-1 F - G
        Eigen::MatrixXd z;
        solver_->solve(F, z);
        C = schur_.solve(P_.transpose()*z - G);
        W = z;
        W.noalias() -= phiInvP_*C;
    }
    else
    {
        solver_->solve(F, W);
        C.resize(0, F.cols());
    }
}


void rbfq::RbfInterpolator::applySystem
(
    const Eigen::MatrixXd& W,
    const Eigen::MatrixXd& C,
    Eigen::MatrixXd& AW,
    Eigen::MatrixXd& AC
) const
{
    const int n = nCentres();
    const int m = nPoly_;
    if (saddle_)
    {
        Eigen::MatrixXd x(n + m, W.cols());
        x.topRows(n) = W;
        x.bottomRows(m) = C;
        Eigen::MatrixXd ax;
        solver_->multiply(x, ax);
        AW = ax.topRows(n);
        AC = ax.bottomRows(m);
    }
    else
    {
        solver_->multiply(W, AW);
        if (m > 0)
        {
            AW.noalias() += P_*C;
        }
        AC.noalias() = P_.transpose()*W;
    }
}


void rbfq::RbfInterpolator::evaluate
(
    const Vec3& x,
    double* out,
    Eigen::ArrayXd& r,
    Eigen::ArrayXd& phi,
    std::vector<PointSearch::Hit>& hits
) const
{
    const int nc = static_cast<int>(weights_.cols());
    Eigen::Map<Eigen::VectorXd> o(out, nc);
    if (useTree_)
    {
        search_->withinRadius(x, kernel_->supportRadius(), hits);
        const int k = static_cast<int>(hits.size());
        for (int i = 0; i < k; ++i)
        {
            r[i] = hits[i].second;
        }
        kernel_->values(r.data(), phi.data(), k);
        o.setZero();
        for (int i = 0; i < k; ++i)
        {
            o += phi[i]*weights_.row(hits[i].first).transpose();
        }
    }
    else
    {
        r =
        (
            (cx_ - x[0]).square()
          + (cy_ - x[1]).square()
          + (cz_ - x[2]).square()
        ).sqrt();
        kernel_->values(r.data(), phi.data(), nCentres());
        o.noalias() = weights_.transpose()*phi.matrix();
    }

    if (nPoly_ > 0)
    {
        double b[4];
        polynomialBasis(x, b);
        for (int k = 0; k < nPoly_; ++k)
        {
            o += b[k]*polyCoeffs_.row(k).transpose();
        }
    }
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

bool rbfq::RbfInterpolator::smallSupport
(
    const Kernel& kernel,
    int nCentres,
    double diagonal
)
{
    return
        kernel.compact()
     && nCentres >= treeMinCentres
     && kernel.supportRadius() < treeFraction*diagonal;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RbfInterpolator::RbfInterpolator
(
    const PointArray& centres,
    std::shared_ptr<const Kernel> kernel,
    const RbfOptions& options
)
:
    centres_(options.scaled(centres)),
    kernel_(kernel),
    options_(options),
    cx_(),
    cy_(),
    cz_(),
    diagonal_(0),
    polyOrigin_(Vec3::Zero()),
    polyInvScale_(1),
    polyAmplitude_(1),
    polyDirections_(),
    nPoly_(0),
    P_(),
    shift_(0),
    solver_(),
    saddle_(false),
    phiInvP_(),
    schur_(),
    condition_(0),
    search_(),
    useTree_(false),
    sparse_(false),
    evalPoints_(),
    stencilStart_(),
    stencilIndex_(),
    stencilPhi_(),
    evalPhi_(),
    weights_(),
    polyCoeffs_(),
    residual_(0),
    refinements_(0)
{
    if (!kernel_)
    {
        throw InputError("kernel", "RbfInterpolator: no kernel given");
    }
    checkOptions();
    checkCentres();
    factorize();

    weights_.setZero(nCentres(), 3);
    polyCoeffs_.setZero(nPoly_, 3);

    if (kernel_->compact())
    {
        switch (options_.evaluation)
        {
            case RbfOptions::treeEvaluation:
                useTree_ = true;
                break;
            case RbfOptions::directEvaluation:
                useTree_ = false;
                break;
            default:
                useTree_ =
                    nCentres() >= treeMinCentres
                 && kernel_->supportRadius() < treeFraction*diagonal_;
        }
    }
}


rbfq::RbfInterpolator::~RbfInterpolator()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::RbfInterpolator::fit(const PointArray& values)
{
    fitColumns(Eigen::MatrixXd(values));
}


void rbfq::RbfInterpolator::fitColumns(const Eigen::MatrixXd& values)
{
    const int n = nCentres();
    if (values.rows() != n)
    {
        throw InputError
        (
            "values",
            "RbfInterpolator::fit: " + std::to_string(values.rows())
          + " values for " + std::to_string(n) + " centres"
        );
    }
    if (!values.allFinite())
    {
        throw NumericalError("RbfInterpolator::fit: non-finite values");
    }

    if (values.cols() < 1)
    {
        throw InputError("values", "RbfInterpolator::fit: no values");
    }
    const Eigen::MatrixXd& d = values;
    const Eigen::MatrixXd g = Eigen::MatrixXd::Zero(nPoly_, values.cols());
    const double dNorm =
        std::max(d.norm(), std::numeric_limits<double>::min());

    Eigen::MatrixXd w, c, aw, ac, dw, dc;
    solveSystem(d, g, w, c);

    double rel = 0;
    refinements_ = 0;
    for (int iter = 0; ; ++iter)
    {
        applySystem(w, c, aw, ac);
        const Eigen::MatrixXd rw = d - aw;
        rel = rw.norm()/dNorm;
        if
        (
            !std::isfinite(rel)
         || rel <= refineTolerance
         || iter == maxRefinements
        )
        {
            break;
        }
        solveSystem(rw, -ac, dw, dc);
        w += dw;
        c += dc;
        ++refinements_;
    }

    // Misfit at the centres, without the regularization shift
    if (shift_ > 0)
    {
        rel = (d - aw + shift_*w).norm()/dNorm;
    }

    if (shift_ == 0 && !(rel <= residualTolerance))
    {
        std::ostringstream msg;
        msg << "RbfInterpolator::fit: untrustworthy solution: relative"
            << " residual " << str(rel) << " > " << residualTolerance
            << " (kernel " << kernel_->name() << ", "
            << kernel_->parameterDescription() << ", " << n
            << " centres, estimated condition number " << str(condition_)
            << ").  Lower maxConditionNumber to reject such systems up front,"
            << " or use a better conditioned kernel or parameter.";
        throw NumericalError(msg.str());
    }

    residual_ = rel;
    weights_ = w;
    polyCoeffs_ = c;
}


rbfq::Vec3 rbfq::RbfInterpolator::evaluate(const Vec3& x) const
{
    if (weights_.cols() != 3)
    {
        throw InputError
        (
            "values",
            "RbfInterpolator::evaluate: the fit has "
          + std::to_string(weights_.cols()) + " columns, not 3"
        );
    }
    Eigen::ArrayXd r(nCentres()), phi(nCentres());
    std::vector<PointSearch::Hit> hits;
    Vec3 out;
    evaluate(options_.scaled(x), out.data(), r, phi, hits);
    return out;
}


void rbfq::RbfInterpolator::evaluateScaled
(
    const PointArray& x,
    PointArray& out
) const
{
    if (weights_.cols() != 3)
    {
        throw InputError
        (
            "values",
            "RbfInterpolator::evaluate: the fit has "
          + std::to_string(weights_.cols()) + " columns, not 3"
        );
    }
    out.resize(x.rows(), 3);
    Eigen::ArrayXd r(nCentres()), phi(nCentres());
    std::vector<PointSearch::Hit> hits;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
    {
        // PointArray is row-major: a row is three contiguous values
        evaluate(x.row(i).transpose(), out.row(i).data(), r, phi, hits);
    }
}


void rbfq::RbfInterpolator::evaluateScaled
(
    const PointArray& x,
    RowMatrix& out
) const
{
    out.resize(x.rows(), weights_.cols());
    Eigen::ArrayXd r(nCentres()), phi(nCentres());
    std::vector<PointSearch::Hit> hits;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
    {
        evaluate(x.row(i).transpose(), out.row(i).data(), r, phi, hits);
    }
}


void rbfq::RbfInterpolator::evaluate
(
    const PointArray& x,
    PointArray& out
) const
{
    if (options_.anisotropic())
    {
        evaluateScaled(options_.scaled(x), out);
    }
    else
    {
        evaluateScaled(x, out);
    }
}


void rbfq::RbfInterpolator::evaluate
(
    const PointArray& x,
    RowMatrix& out
) const
{
    if (options_.anisotropic())
    {
        evaluateScaled(options_.scaled(x), out);
    }
    else
    {
        evaluateScaled(x, out);
    }
}


std::string rbfq::RbfInterpolator::solverName() const
{
    std::string s = solver_->name();
    if (!saddle_ && nPoly_ > 0)
    {
        s += " + Schur complement of the polynomial";
    }
    return s;
}

// ************************************************************************* //
