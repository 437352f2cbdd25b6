/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::DenseCholeskySolver

Description
    Dense Cholesky factorization A = L L^T (Eigen::LLT) of a symmetric
    positive definite matrix.

    In place: the factor overwrites the lower triangle of the matrix, the
    strict upper triangle keeps A and its diagonal is kept aside, so that
    multiply() can still apply A.  Memory: one N x N matrix.

    If the Cholesky factorization fails (the matrix is not numerically
    positive definite), rcond() is estimated from an LU factorization of A
    instead (LLT's own estimate is meaningless then); this costs a second
    O(N^3) factorization, on the failure path only.

SourceFiles
    DenseCholeskySolver.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_DenseCholeskySolver_H
#define rbfq_DenseCholeskySolver_H

#include "LinearSystemSolver.H"

#include <Eigen/Cholesky>

#include <memory>

namespace rbfq
{

class DenseCholeskySolver
:
    public LinearSystemSolver
{
    // Private data

        //- The factor (lower) and A (strict upper)
        Eigen::MatrixXd matrix_;

        //- The diagonal of A
        Eigen::VectorXd diagonal_;

        //- The in-place factorization, on matrix_
        std::unique_ptr<Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>>> llt_;

        //- Success of the last factorization
        bool ok_;

        //- Reciprocal condition estimate
        double rcond_;


public:

    // Constructors

        //- Construct empty; call factorize()
        DenseCholeskySolver();

        DenseCholeskySolver(const DenseCholeskySolver&) = delete;
        DenseCholeskySolver& operator=(const DenseCholeskySolver&) = delete;


    //- Destructor
    ~DenseCholeskySolver() override;


    // Member Functions

        //- Factorize the full symmetric A (both triangles are used: the
        //  lower one is factorized, the upper one kept for multiply())
        bool factorize(Eigen::MatrixXd&& A) override;

        //- Did the last factorize() succeed?
        bool succeeded() const override;

        //- Order of the system
        int size() const override;

        //- X = A^-1 B
        void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
            override;

        //- AX = A X
        void multiply(const Eigen::MatrixXd& X, Eigen::MatrixXd& AX) const
            override;

        //- Reciprocal condition estimate (from LU if Cholesky failed)
        double rcond() const override;

        //- "Cholesky (dense)"
        std::string name() const override;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
