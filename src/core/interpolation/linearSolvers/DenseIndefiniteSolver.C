/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "DenseIndefiniteSolver.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::DenseIndefiniteSolver::DenseIndefiniteSolver()
:
    matrix_(),
    lu_(),
    ok_(false),
    rcond_(0)
{}


rbfq::DenseIndefiniteSolver::~DenseIndefiniteSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool rbfq::DenseIndefiniteSolver::factorize(Eigen::MatrixXd&& A)
{
    matrix_ = std::move(A);
    A.resize(0, 0);
    lu_.compute(matrix_);

    const auto& lu = lu_.matrixLU();
    ok_ = lu.allFinite() && (lu.diagonal().array() != 0).all();
    rcond_ = ok_ ? lu_.rcond() : 0;
    return ok_;
}


bool rbfq::DenseIndefiniteSolver::succeeded() const
{
    return ok_;
}


int rbfq::DenseIndefiniteSolver::size() const
{
    return static_cast<int>(matrix_.rows());
}


void rbfq::DenseIndefiniteSolver::solve
(
    const Eigen::MatrixXd& B,
    Eigen::MatrixXd& X
) const
{
    X = lu_.solve(B);
}


void rbfq::DenseIndefiniteSolver::multiply
(
    const Eigen::MatrixXd& X,
    Eigen::MatrixXd& AX
) const
{
    AX.noalias() = matrix_*X;
}


double rbfq::DenseIndefiniteSolver::rcond() const
{
    return rcond_;
}


std::string rbfq::DenseIndefiniteSolver::name() const
{
    return "LU with partial pivoting (dense)";
}

// ************************************************************************* //
