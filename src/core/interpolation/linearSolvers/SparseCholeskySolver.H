/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::SparseCholeskySolver

Description
    Sparse Cholesky factorization (Eigen's SimplicialLLT, with its
    fill-reducing AMD ordering) of a symmetric positive definite sparse
    matrix: the RBF matrix of a compact kernel whose support radius is
    small against the centres' spread, where each row holds only the
    centres within the support.  Memory and work then grow with the number
    of neighbours, not with N^2 and N^3.

    The condition number is estimated in the 2-norm from the largest and
    smallest eigenvalues, by power iterations on A and on A^-1 (a few tens
    of sparse products and solves): an estimate, like the dense solvers'
    1-norm one, used for the same maxConditionNumber check.

SourceFiles
    SparseCholeskySolver.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_SparseCholeskySolver_H
#define rbfq_SparseCholeskySolver_H

#include "LinearSystemSolver.H"

#include <Eigen/SparseCore>
#include <Eigen/SparseCholesky>

namespace rbfq
{

class SparseCholeskySolver
:
    public LinearSystemSolver
{
public:

    typedef Eigen::SparseMatrix<double> SparseMatrix;

private:

    // Private data

        //- The matrix
        SparseMatrix matrix_;

        //- Its factorization
        Eigen::SimplicialLLT<SparseMatrix> llt_;

        //- Success of the last factorization
        bool ok_;

        //- Reciprocal condition estimate
        double rcond_;


public:

    // Constructors

        //- Construct empty; call factorizeSparse()
        SparseCholeskySolver();

        SparseCholeskySolver(const SparseCholeskySolver&) = delete;
        SparseCholeskySolver& operator=(const SparseCholeskySolver&) = delete;


    //- Destructor
    ~SparseCholeskySolver() override;


    // Member Functions

        //- Factorize the symmetric sparse A (taken over)
        bool factorizeSparse(SparseMatrix&& A);

        //- A dense A, made sparse (for the interface; tests)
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

        //- Reciprocal condition estimate (2-norm, power iterations)
        double rcond() const override;

        //- Number of stored non-zeros of A
        long nonZeros() const { return matrix_.nonZeros(); }

        //- "Cholesky (sparse)"
        std::string name() const override;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
