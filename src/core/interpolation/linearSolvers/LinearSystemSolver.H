/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::LinearSystemSolver

Description
    Abstract solver of one square linear system A X = B: factorize once,
    then solve for any number of right-hand sides, multiply by A (for
    residual checks and iterative refinement), estimate the conditioning.

    RbfInterpolator talks to its system only through this interface, so a
    sparse factorization (compact kernels with a small support) or an
    iterative solver can be added as another derived class without changing
    the interpolator's interface.  The dense solvers take the matrix over
    (move it in) to avoid holding two copies of an N x N matrix.

    factorize() reports failure by its return value, never by throwing: the
    caller knows what the matrix is and composes the message.

SourceFiles
    LinearSystemSolver.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_LinearSystemSolver_H
#define rbfq_LinearSystemSolver_H

#include <Eigen/Core>

#include <string>

namespace rbfq
{

class LinearSystemSolver
{
public:

    //- Destructor
    virtual ~LinearSystemSolver();


    // Member Functions

        //- Factorize the square matrix A (taken over: A is left empty).
        //  Returns false if the factorization failed.
        virtual bool factorize(Eigen::MatrixXd&& A) = 0;

        //- Did the last factorize() succeed?
        virtual bool succeeded() const = 0;

        //- Order of the system
        virtual int size() const = 0;

        //- X = A^-1 B (B: size() x k); only after a successful factorize()
        virtual void solve
        (
            const Eigen::MatrixXd& B,
            Eigen::MatrixXd& X
        ) const = 0;

        //- AX = A X with the original (unfactorized) matrix
        virtual void multiply
        (
            const Eigen::MatrixXd& X,
            Eigen::MatrixXd& AX
        ) const = 0;

        //- Estimate of the reciprocal condition number in the 1-norm
        //  (0: singular to working precision).  Also given when the
        //  factorization failed, if the solver can estimate it.
        virtual double rcond() const = 0;

        //- Name for log and error messages
        virtual std::string name() const = 0;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
