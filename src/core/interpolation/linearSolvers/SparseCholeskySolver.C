/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "SparseCholeskySolver.H"

#include <cmath>

// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * * //

namespace
{

//- Power iterations for the extreme eigenvalues
const int powerIterations = 30;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::SparseCholeskySolver::SparseCholeskySolver()
:
    matrix_(),
    llt_(),
    ok_(false),
    rcond_(0)
{}


rbfq::SparseCholeskySolver::~SparseCholeskySolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool rbfq::SparseCholeskySolver::factorizeSparse(SparseMatrix&& A)
{
    matrix_ = std::move(A);
    matrix_.makeCompressed();
    llt_.compute(matrix_);
    ok_ = (llt_.info() == Eigen::Success);
    rcond_ = 0;
    if (!ok_ || matrix_.rows() == 0)
    {
        return ok_;
    }

    // Largest eigenvalue: power iteration on A; smallest: on A^-1.  A
    // fixed, deterministic start vector (the same answer on every
    // processor and every run)
    const int n = size();
    Eigen::VectorXd x(Eigen::VectorXd::LinSpaced(n, 1.0, 2.0));
    x.normalize();
    double lMax = 0;
    for (int k = 0; k < powerIterations; ++k)
    {
        const Eigen::VectorXd y(matrix_*x);
        lMax = y.norm();
        if (!(lMax > 0)) break;
        x = y/lMax;
    }
    x = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0).normalized();
    double lInvMax = 0;
    for (int k = 0; k < powerIterations; ++k)
    {
        const Eigen::VectorXd y(llt_.solve(x));
        lInvMax = y.norm();
        if (!(lInvMax > 0) || !std::isfinite(lInvMax)) break;
        x = y/lInvMax;
    }
    rcond_ = (lMax > 0 && lInvMax > 0 && std::isfinite(lInvMax))
        ? 1/(lMax*lInvMax) : 0;
    return ok_;
}


bool rbfq::SparseCholeskySolver::factorize(Eigen::MatrixXd&& A)
{
    SparseMatrix s(A.sparseView());
    A.resize(0, 0);
    return factorizeSparse(std::move(s));
}


bool rbfq::SparseCholeskySolver::succeeded() const
{
    return ok_;
}


int rbfq::SparseCholeskySolver::size() const
{
    return static_cast<int>(matrix_.rows());
}


void rbfq::SparseCholeskySolver::solve
(
    const Eigen::MatrixXd& B,
    Eigen::MatrixXd& X
) const
{
    X = llt_.solve(B);
}


void rbfq::SparseCholeskySolver::multiply
(
    const Eigen::MatrixXd& X,
    Eigen::MatrixXd& AX
) const
{
    AX = matrix_*X;
}


double rbfq::SparseCholeskySolver::rcond() const
{
    return rcond_;
}


std::string rbfq::SparseCholeskySolver::name() const
{
    return "Cholesky (sparse)";
}

// ************************************************************************* //
