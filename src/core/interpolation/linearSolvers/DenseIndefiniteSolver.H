/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::DenseIndefiniteSolver

Description
    Dense LU factorization with partial pivoting (Eigen::PartialPivLU) of
    a nonsingular, possibly indefinite matrix: the saddle-point system
    [Phi P; P^T 0] of the conditionally positive definite kernels.

    Keeps a copy of A for multiply(): memory two N x N matrices.

SourceFiles
    DenseIndefiniteSolver.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_DenseIndefiniteSolver_H
#define rbfq_DenseIndefiniteSolver_H

#include "LinearSystemSolver.H"

#include <Eigen/LU>

namespace rbfq
{

class DenseIndefiniteSolver
:
    public LinearSystemSolver
{
    // Private data

        //- The matrix
        Eigen::MatrixXd matrix_;

        //- Its factorization
        Eigen::PartialPivLU<Eigen::MatrixXd> lu_;

        //- Success of the last factorization
        bool ok_;

        //- Reciprocal condition estimate
        double rcond_;


public:

    // Constructors

        //- Construct empty; call factorize()
        DenseIndefiniteSolver();

        DenseIndefiniteSolver(const DenseIndefiniteSolver&) = delete;
        DenseIndefiniteSolver& operator=(const DenseIndefiniteSolver&) =
            delete;


    //- Destructor
    ~DenseIndefiniteSolver() override;


    // Member Functions

        //- Factorize.  PartialPivLU has no failure flag: an exactly zero
        //  pivot or a non-finite factor count as failure.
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

        //- Reciprocal condition estimate
        double rcond() const override;

        //- "LU with partial pivoting (dense)"
        std::string name() const override;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
