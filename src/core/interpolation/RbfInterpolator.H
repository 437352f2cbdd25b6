/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RbfInterpolator

Description
    Radial basis function interpolation of a vector field (e.g. boundary
    displacements) given at N centres c_j:

        f(x) = sum_j w_j phi(|x - c_j|)  [+ a + B x]

    The system Phi W = D, Phi_ij = phi(|c_i - c_j|), is assembled from the
    centres (reference positions) and factorized ONCE, in the constructor;
    fit() then costs O(N^2) per call (one solve of three right-hand sides
    and one residual check), so the same interpolator serves every time
    step.  With the polynomial the system is the saddle point

        [Phi  P] [W]   [D]
        [P^T  0] [c] = [0]

    solved, for positive definite kernels, through the Cholesky factor of
    Phi and the small Schur complement S = P^T Phi^-1 P (factorized once
    too), and for the conditionally positive definite kernels (multiquadric,
    thinPlateSpline) by an LU factorization of the whole saddle matrix.
    Those two kernels require the polynomial (InputError otherwise).

    The polynomial is linear: 1 and the coordinates of the directions
    switched on in polynomialDirections (switch off the empty direction of a
    one-cell-thick 2D case, whose centres all have the same z: otherwise
    P is rank deficient and the constructor throws InputError).  It is
    internally expressed in coordinates centred and scaled on the centres'
    bounding box, which does not change the interpolant.

    Checks, all in the constructor unless stated:
    - centres must be finite and distinct: two centres closer than 1e-12
      times the bounding-box diagonal -> NumericalError naming both indices;
    - a failed factorization, or a condition number estimate (1/rcond in
      the 1-norm, Phi for Cholesky, the saddle matrix for LU) above
      maxConditionNumber -> NumericalError naming the kernel, its
      parameter, the estimate, the number of centres and the remedies;
    - fit(): the relative residual |Phi W + P c - D| / |D| above 1e-6 ->
      NumericalError (skipped when regularization > 0).  The residual is
      checked after every solve (one multiplication); only when it is above
      1e-10 are up to two steps of iterative refinement made before judging
      it (refinements() tells how many the last fit made).

    Regularization: regularization * max_ij |Phi_ij| is added to the
    diagonal of Phi (so the value is relative to the largest entry of Phi,
    which is phi(0) = 1 for every positive definite kernel of the library).
    The condition number then stays below about N / regularization, but the
    interpolant NO LONGER REPRODUCES THE CENTRE VALUES EXACTLY (it smooths
    them, more so for larger values): switch it on knowingly, with a small
    value such as 1e-8.  fitResidual() reports the misfit at the centres.

    Sparse path: for a positive definite compact kernel whose support radius
    is less than a fifth of the centres' bounding-box diagonal (and N >= 64;
    RbfOptions::storage forces either way) Phi holds only the pairs of
    centres within the support and is factorized by a sparse Cholesky
    (SparseCholeskySolver); its condition number is estimated by power
    iterations.  Dense global kernels keep the dense path.

    Evaluation: at points given once to setEvaluationPoints() (the mesh
    points to move), with a compact kernel and the tree, each point's
    centres within the support and their kernel values are found once
    (stencils) and evaluateAtPoints() is then a sparse product per step.
    Without the tree, the kernel values at the evaluation points, in
    blocks of 256 points ((evaluation points) x N doubles in all), are
    computed once there too for as many blocks as fit in
    RbfOptions::evaluationCacheMiB (default 512 MiB, per process: all of
    them for e.g. the few hundred centres of a data reduction on a few
    hundred thousand points), and each step is a product with them; the
    other blocks' values are computed every step by the same code, so a
    point's value is the same to the bit whether its block is stored, and
    the cost of a step falls steadily with the memory given.  With no
    block stored (evaluationCacheMiB below one block) every point is
    evaluated on the fly, with nothing of size (evaluation points) x N
    stored.  For a compact
    kernel whose support radius is less than a fifth of the centres'
    bounding-box diagonal (and N >= 64) the centres within
    the support are found with a k-d tree (PointSearch); otherwise all
    centres are looped over with the batched kernel values.
    RbfOptions::evaluation forces either way (for tests).  Every path sums
    each point's terms in an order of its own, independent of the other
    points: a point gets the same value whichever processor holds it.

    Not thread-safe for concurrent fit(); evaluate() is const and
    reentrant.

Usage
    \verbatim
    rbfq::RbfOptions opt;
    opt.polynomial = true;
    opt.polynomialDirections[2] = false;    // 2D case, empty z
    std::shared_ptr<const rbfq::Kernel> k
    (
        rbfq::Kernel::New("WendlandC2", rbfq::KernelParameters(1, 11))
    );
    rbfq::RbfInterpolator rbf(centres0, k, opt);    // factorizes

    // every time step:
    rbf.fit(boundaryDisplacements);
    rbf.evaluate(interiorPoints0, interiorDisplacements);
    \endverbatim

    \table
        Property           | Description                     | Type | Reqd | Deflt
        polynomial         | add the linear polynomial       | bool | no  | false
        solver             | automatic, cholesky, indefinite | word | no  | automatic
        regularization     | diagonal shift, rel. max Phi_ij | scalar | no | 0
        maxConditionNumber | reject worse-conditioned systems | scalar | no | 1e12
    \endtable

SourceFiles
    RbfInterpolator.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RbfInterpolator_H
#define rbfq_RbfInterpolator_H

#include "rbfqTypes.H"
#include "Kernel.H"
#include "LinearSystemSolver.H"
#include "PointSearch.H"

#include <Eigen/Cholesky>

#include <memory>
#include <string>
#include <vector>

namespace rbfq
{

//- Settings of an RbfInterpolator
struct RbfOptions
{
    //- How to solve the system
    enum Solver
    {
        automatic,      //!< cholesky for positive definite kernels, else LU
        cholesky,       //!< Cholesky (+ Schur complement with polynomial)
        indefinite      //!< LU with partial pivoting of the whole system
    };

    //- How to evaluate (only matters for compact kernels)
    enum Evaluation
    {
        automaticEvaluation,    //!< k-d tree if the support is small
        directEvaluation,       //!< loop over all centres
        treeEvaluation          //!< k-d tree (compact kernels only)
    };

    //- Add the linear polynomial a + B x
    bool polynomial;

    //- Directions x, y, z that the polynomial's B x uses (switch off the
    //  empty direction of a 2D case)
    bool polynomialDirections[3];

    //- Solver choice
    Solver solver;

    //- Diagonal shift, relative to max |Phi_ij| (0: none).  The interpolant
    //  then no longer reproduces the centre values exactly.
    double regularization;

    //- Systems with a larger condition number estimate are rejected
    double maxConditionNumber;

    //- Evaluation choice
    Evaluation evaluation;

    //- How the matrix is stored (positive definite compact kernels)
    enum Storage
    {
        automaticStorage,   //!< sparse if the support is small
        denseStorage,       //!< always dense
        sparseStorage       //!< sparse (compact kernel, Cholesky)
    };

    //- Storage choice
    Storage storage;

    //- Without the tree, the kernel values at the evaluation points are
    //  stored when they take at most this many MiB (0: never)
    double evaluationCacheMiB;

    //- Factors applied to the x, y and z components of every position
    //  before the kernel sees it (> 0; all 1: the Euclidean distance).  A
    //  factor below 1 shortens distances in that direction, so the motion
    //  spreads further along it (an anisotropic interpolation).  The
    //  centre values are still reproduced exactly.
    double distanceScale[3];

    //- Construct with the defaults: no polynomial (all directions on when
    //  switched on), automatic solver, no regularization, 1e12, a cache of
    //  at most 512 MiB, no distance scaling
    RbfOptions();

    //- Is any distanceScale factor not 1?
    bool anisotropic() const;

    //- The positions x with the distance scaling applied
    PointArray scaled(const PointArray& x) const;

    //- The position x with the distance scaling applied
    Vec3 scaled(const Vec3& x) const;

    //- The solver names: automatic, cholesky, indefinite
    static std::vector<std::string> solverNames();

    //- Solver by name; InputError("solver") listing the names if unknown
    static Solver solverFromName(const std::string& name);

    //- Name of a solver choice
    static std::string solverName(Solver s);
};


class RbfInterpolator
{
    // Private data

        //- Centre positions (reference), with the distance scaling applied
        PointArray centres_;

        //- The kernel
        std::shared_ptr<const Kernel> kernel_;

        //- The settings
        RbfOptions options_;

        //- Centre coordinates, one array per direction (vectorized loops)
        Eigen::ArrayXd cx_, cy_, cz_;

        //- Diagonal of the centres' bounding box
        double diagonal_;

        //- Polynomial: centre of the bounding box
        Vec3 polyOrigin_;

        //- Polynomial: 1/(half the largest extent)
        double polyInvScale_;

        //- Polynomial: amplitude of the basis (max |Phi_ij|)
        double polyAmplitude_;

        //- Polynomial: directions used by B x
        std::vector<int> polyDirections_;

        //- Number of polynomial terms (0 without polynomial)
        int nPoly_;

        //- Polynomial basis at the centres (N x nPoly)
        Eigen::MatrixXd P_;

        //- Added diagonal (absolute)
        double shift_;

        //- The factorized system (Phi, or the saddle matrix for LU)
        std::unique_ptr<LinearSystemSolver> solver_;

        //- Is solver_ the LU of the whole saddle system?
        bool saddle_;

        //- Cholesky path with polynomial: Phi^-1 P (N x nPoly)
        Eigen::MatrixXd phiInvP_;

        //- Cholesky path with polynomial: factor of S = P^T Phi^-1 P
        Eigen::LLT<Eigen::MatrixXd> schur_;

        //- Condition number estimate of the factorized matrix
        double condition_;

        //- k-d tree over the centres
        std::unique_ptr<PointSearch> search_;

        //- Evaluate with the tree?
        bool useTree_;

        //- Is the matrix sparse (compact kernel, small support)?
        bool sparse_;

        //- The points set by setEvaluationPoints
        PointArray evalPoints_;

        //- Their stencils (with the tree): for point i the centres
        //  stencilIndex_[stencilStart_[i] .. stencilStart_[i+1]) and the
        //  kernel values there, computed once
        std::vector<long> stencilStart_;
        std::vector<int> stencilIndex_;
        std::vector<double> stencilPhi_;

        //- Without the tree: the kernel values at the evaluation points,
        //  in blocks of cacheBlock points (column j of a block: centre j),
        //  computed once for the first blocks, those that fit in
        //  evaluationCacheMiB (storedBlocks()); empty when none does
        Eigen::MatrixXd evalPhi_;

        //- Weights w_j (N x m, m the columns fitted); zero until fit()
        Eigen::MatrixXd weights_;

        //- Polynomial coefficients (nPoly x m), in the internal basis
        Eigen::MatrixXd polyCoeffs_;

        //- Relative misfit at the centres of the last fit
        double residual_;

        //- Steps of iterative refinement the last fit needed
        int refinements_;


    // Private Member Functions

        //- Check the centres (finite, distinct) and set the bounding box
        void checkCentres();

        //- Check the options against the kernel
        void checkOptions() const;

        //- Set up the polynomial basis and check its rank
        void setPolynomial();

        //- Polynomial basis at x (nPoly_ values)
        void polynomialBasis(const Vec3& x, double* b) const;

        //- Assemble Phi (N x N)
        Eigen::MatrixXd assemblePhi() const;

        //- Assemble and factorize the system
        void factorize();

        //- Factorize Phi, sparse: the pairs of centres within the support
        bool factorizeSparse(double& maxAbs);

        //- The kernel values of the block of evaluation points from start
        //  (cacheBlock x N, column-major, into phi; rows past the last
        //  point untouched)
        void kernelBlock(Eigen::Index start, double* phi) const;

        //- How many blocks evalPhi_ holds
        Eigen::Index storedBlocks() const;

        //- The interpolant at the evaluation points first .. first +
        //  count - 1 from the blocks' kernel values, stored or computed
        //  (out resized to count x columns)
        template<class Out>
        void evaluateCached
        (
            Eigen::Index first,
            Eigen::Index count,
            Out& out
        ) const;

        //- The interpolant at evaluation point i into out
        void evaluateAt(Eigen::Index i, double* out) const;

        //- The message for a failed or ill-conditioned factorization
        std::string conditioningMessage(bool failed, double condition) const;

        //- Smallest distance between two centres (brute force; messages)
        double minimumSpacing() const;

        //- Solve [Phi P; P^T 0] [W; C] = [F; G]
        void solveSystem
        (
            const Eigen::MatrixXd& F,
            const Eigen::MatrixXd& G,
            Eigen::MatrixXd& W,
            Eigen::MatrixXd& C
        ) const;

        //- [AW; AC] = [Phi P; P^T 0] [W; C] (Phi with the shift)
        void applySystem
        (
            const Eigen::MatrixXd& W,
            const Eigen::MatrixXd& C,
            Eigen::MatrixXd& AW,
            Eigen::MatrixXd& AC
        ) const;

        //- The interpolant at every row of x, already scaled (three
        //  columns)
        void evaluateScaled(const PointArray& x, PointArray& out) const;

        //- The interpolant of every column at every row of x, already
        //  scaled
        void evaluateScaled(const PointArray& x, RowMatrix& out) const;

        //- Evaluate at x (already scaled) into out (one value per fitted
        //  column) with caller-provided work space
        void evaluate
        (
            const Vec3& x,
            double* out,
            Eigen::ArrayXd& r,
            Eigen::ArrayXd& phi,
            std::vector<PointSearch::Hit>& hits
        ) const;


public:

    // Constructors

        //- Assemble and factorize the system for the given centres
        RbfInterpolator
        (
            const PointArray& centres,
            std::shared_ptr<const Kernel> kernel,
            const RbfOptions& options = RbfOptions()
        );

        RbfInterpolator(const RbfInterpolator&) = delete;
        RbfInterpolator& operator=(const RbfInterpolator&) = delete;


    //- Destructor
    ~RbfInterpolator();


    //- Is the support small for these centres (compact kernel, support
    //  below a fifth of the bounding-box diagonal, at least 64 centres)?
    //  Then the matrix is stored sparse and evaluated with the tree.
    static bool smallSupport(const Kernel& kernel, int nCentres, double diagonal);


    // Member Functions

        //- Fit the values at the centres (N x 3): O(N^2), no
        //  refactorization.  NumericalError if the residual is
        //  untrustworthy; the previous fit is then kept.
        void fit(const PointArray& values);

        //- Fit any number of columns at once (N x m): one solve with m
        //  right-hand sides.  Evaluate them with the RowMatrix overload.
        void fitColumns(const Eigen::MatrixXd& values);

        //- The interpolant at x (zero before the first fit())
        Vec3 evaluate(const Vec3& x) const;

        //- The interpolant at every row of x; out is resized (a fit of
        //  three columns)
        void evaluate(const PointArray& x, PointArray& out) const;

        //- The interpolant of every fitted column at every row of x
        //  (x.rows() x m); out is resized
        void evaluate(const PointArray& x, RowMatrix& out) const;

        //- Set the points evaluateAtPoints() evaluates at (e.g. the mesh
        //  points to move, in their reference positions): with the tree,
        //  each point's centres within the support and the kernel values
        //  are found once here, not every step
        void setEvaluationPoints(const PointArray& x);

        //- The interpolant (three columns) at the evaluation points
        void evaluateAtPoints(PointArray& out) const;

        //- The interpolant (all columns) at the evaluation points
        void evaluateAtPoints(RowMatrix& out) const;

        //- The interpolant (all columns) at the evaluation points first ..
        //  first + count - 1 (e.g. the part of them that is the boundary)
        void evaluateAtPoints
        (
            Eigen::Index first,
            Eigen::Index count,
            RowMatrix& out
        ) const;

        //- Is the matrix stored sparse?
        bool sparse() const
        {
            return sparse_;
        }

        //- Are the kernel values at the evaluation points stored (all of
        //  them or, past evaluationCacheMiB, the first blocks')?
        bool cachedEvaluation() const
        {
            return evalPhi_.size() > 0;
        }

        //- How many of the evaluation points' kernel values are stored
        Eigen::Index storedEvaluationPoints() const;

        //- Number of columns of the last fit (3 before the first)
        int nColumns() const
        {
            return static_cast<int>(weights_.cols());
        }


    // Access

        //- Number of centres
        int nCentres() const
        {
            return static_cast<int>(centres_.rows());
        }

        //- The centres (with the distance scaling applied)
        const PointArray& centres() const
        {
            return centres_;
        }

        //- The kernel
        const Kernel& kernel() const
        {
            return *kernel_;
        }

        //- Condition number estimate (1-norm) of the factorized matrix:
        //  Phi (Cholesky) or the saddle matrix (LU)
        double conditionEstimate() const
        {
            return condition_;
        }

        //- The solver actually used, for the log
        std::string solverName() const;

        //- The settings
        const RbfOptions& options() const
        {
            return options_;
        }

        //- Does evaluate() use the k-d tree?
        bool usesTree() const
        {
            return useTree_;
        }

        //- Diagonal of the centres' bounding box
        double boundingBoxDiagonal() const
        {
            return diagonal_;
        }

        //- Relative misfit |f(c_i) - d_i| / |d| of the last fit (round-off
        //  unless regularization > 0)
        double fitResidual() const
        {
            return residual_;
        }

        //- Steps of iterative refinement the last fit() made (0: one
        //  solve; refinement runs only when the first solve's relative
        //  residual is above 1e-10)
        int refinements() const
        {
            return refinements_;
        }

        //- The weights w_j (N x 3)
        const Eigen::MatrixXd& weights() const
        {
            return weights_;
        }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
