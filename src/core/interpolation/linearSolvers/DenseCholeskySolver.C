/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "DenseCholeskySolver.H"

#include <Eigen/LU>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::DenseCholeskySolver::DenseCholeskySolver()
:
    matrix_(),
    diagonal_(),
    llt_(),
    ok_(false),
    rcond_(0)
{}


rbfq::DenseCholeskySolver::~DenseCholeskySolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool rbfq::DenseCholeskySolver::factorize(Eigen::MatrixXd&& A)
{
    llt_.reset();
    matrix_ = std::move(A);
    A.resize(0, 0);
    diagonal_ = matrix_.diagonal();

    // The factorization reads and overwrites the lower triangle only
    llt_.reset(new Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>>(matrix_));
    ok_ = (llt_->info() == Eigen::Success);

    if (ok_)
    {
        rcond_ = llt_->rcond();
    }
    else
    {
        // Rebuild A from its strict upper triangle and the diagonal
        Eigen::MatrixXd full = matrix_.triangularView<Eigen::StrictlyUpper>();
        full.triangularView<Eigen::StrictlyLower>() = full.transpose();
        full.diagonal() = diagonal_;
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(full);
        // An exactly zero pivot: singular (the estimate would divide by it)
        const bool zeroPivot =
            full.size() && lu.matrixLU().diagonal().cwiseAbs().minCoeff() == 0;
        rcond_ = zeroPivot ? 0 : lu.rcond();
    }
    return ok_;
}


bool rbfq::DenseCholeskySolver::succeeded() const
{
    return ok_;
}


int rbfq::DenseCholeskySolver::size() const
{
    return static_cast<int>(diagonal_.size());
}


void rbfq::DenseCholeskySolver::solve
(
    const Eigen::MatrixXd& B,
    Eigen::MatrixXd& X
) const
{
    X = llt_->solve(B);
}


void rbfq::DenseCholeskySolver::multiply
(
    const Eigen::MatrixXd& X,
    Eigen::MatrixXd& AX
) const
{
    const auto upper = matrix_.triangularView<Eigen::StrictlyUpper>();
    AX.noalias() = upper*X;
    AX.noalias() += upper.transpose()*X;
    AX.noalias() += diagonal_.asDiagonal()*X;
}


double rbfq::DenseCholeskySolver::rcond() const
{
    return rcond_;
}


std::string rbfq::DenseCholeskySolver::name() const
{
    return "Cholesky (dense)";
}

// ************************************************************************* //
