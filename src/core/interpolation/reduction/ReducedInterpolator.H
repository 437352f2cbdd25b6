/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::ReducedInterpolator

Description
    The RBF interpolation of values given at every boundary point, through
    a subset of them chosen greedily (data reduction, thesis section 2.3,
    after Rendall and Allen), with the walls still matched exactly.

    Without reduction it is the plain RbfInterpolator of all the points.
    With it:

      - selection: starting from a spread seed (farthest-point order from
        the point of the largest value), the boundary points where the
        current interpolant errs most are added in batches until the error
        at every boundary point is at most `tolerance` times the largest
        boundary value.  A batch takes the worst points that are farther
        from one another than from the centres already chosen, so that it
        does not add a cluster of neighbours (and near-coincident points,
        which make the full system singular, are never both chosen);
        batches grow with the set (at most half of it), and stop at
        maxCentres.  If adding a batch makes the system too ill-conditioned
        (maxConditionNumber), the previous set is kept;
      - each step: one fit of the chosen set, and the error at every
        boundary point (the chosen set's system evaluates at the points and
        then at the boundary points: with few centres their kernel values
        are stored once, see RbfInterpolator, and a step is two products).
        In parallel each process measures the error at its share of the
        boundary points only (ReductionOptions::shareBegin, shareCount) and
        one sum over the processes (sumOverProcesses) completes it, the
        same on every process: that part of a step is divided among the
        processes instead of repeated on each.  If that error has grown
        past `reselectTolerance` (the motion has changed its shape), the
        selection goes on from the current set, and lastEvent() says so;
      - the walls: the error left at the boundary points is carried into
        the domain by a WallCorrection (exact on the walls, continuous,
        zero beyond the correction radius).

    The error of a boundary point is the norm of its error row, relative to
    the largest norm of a row of values; the columns may be weighted in
    both (a twist's rotation by a length, so that rotation and moment are
    measured as the displacement they make).

    Everything is computed from the values alone, in a fixed order, so
    every processor that holds the same boundary points makes the same
    choice.  The choice is a state: selection() and setSelection() let a
    restart reproduce an uninterrupted run.

SourceFiles
    ReducedInterpolator.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_ReducedInterpolator_H
#define rbfq_ReducedInterpolator_H

#include "RbfInterpolator.H"
#include "WallCorrection.H"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rbfq
{

//- Settings of the data reduction
struct ReductionOptions
{
    //- When to reduce
    enum Mode
    {
        off,            //!< every boundary point is a centre
        on,             //!< always
        automatic       //!< where it pays: at least autoMinPoints boundary
                        //   points and a kernel that is global or whose
                        //   support is not small (small supports are
                        //   already sparse and cheap)
    };

    //- The choice
    Mode mode;

    //- Boundary points from which automatic reduces
    int autoMinPoints;

    //- Is it reducing?  (set from mode by ReducedInterpolator)
    bool active;

    //- Selection stops when the boundary error is at most this, relative
    //  to the largest boundary value
    double tolerance;

    //- The selection goes on when a step's error exceeds this
    double reselectTolerance;

    //- Smallest and largest number of centres
    int minCentres;
    int maxCentres;

    //- Reach of the wall correction (0: a quarter of the diagonal of the
    //  boundary points' bounding box)
    double correctionRadius;

    //- Boundary points in each point's correction stencil
    int correctionNeighbours;

    //- Parallel: the boundary points [shareBegin, shareBegin + shareCount)
    //  at which this process measures each step's error (shareCount < 0:
    //  all of them, the serial case)
    long shareBegin;
    long shareCount;

    //- Parallel: the element-wise sum over the processes of an error
    //  matrix, each process having filled its share and left zeros
    //  elsewhere (every row comes from one process, so the sum is exact and
    //  the same everywhere); required when shareCount >= 0
    std::function<void(Eigen::MatrixXd&)> sumOverProcesses;

    //- Off (automatic from 2000 points); tolerance 1e-3,
    //  reselectTolerance 1e-2, 32 to 4000 centres, correctionRadius 0
    //  (automatic), 8 neighbours; every boundary point measured here
    ReductionOptions();

    //- The mode names: off, on, auto
    static std::vector<std::string> modeNames();

    //- Mode by name (also yes/true, no/false); InputError("reduction")
    //  listing the names if unknown
    static Mode modeFromName(const std::string& name);

    //- InputError naming the keyword if a value is out of range
    void check() const;
};


class ReducedInterpolator
{
    // Private data

        //- Every boundary point (reference)
        PointArray boundary_;

        //- The kernel
        std::shared_ptr<const Kernel> kernel_;

        //- RBF settings
        RbfOptions options_;

        //- Reduction settings
        ReductionOptions reduction_;

        //- The points evaluateAtPoints() evaluates at
        PointArray points_;

        //- Diagonal of the boundary points' bounding box
        double diagonal_;

        //- Weight of each fitted column in the error measure (empty: 1)
        std::vector<double> columnWeights_;

        //- Indices (into boundary_) of the centres, in the order chosen
        std::vector<int> selected_;

        //- The RBF system of the centres
        std::unique_ptr<RbfInterpolator> rbf_;

        //- The wall correction (reduction only)
        std::unique_ptr<WallCorrection> correction_;

        //- Error left at every boundary point by the last fit
        Eigen::MatrixXd errors_;

        //- Relative boundary error of the last fit
        double error_;

        //- Were the last values all zero?
        bool zero_;

        //- What the last fit did beyond a plain fit ("" if nothing)
        std::string event_;


    // Private Member Functions

        //- An RBF system of the boundary points idx (may throw
        //  NumericalError)
        std::unique_ptr<RbfInterpolator> system
        (
            const std::vector<int>& idx
        ) const;

        //- The weighted norm of every row
        Eigen::VectorXd weightedNorms(const Eigen::MatrixXd& m) const;

        //- Relative error of each boundary point for errors e and the
        //  values' scale (their largest weighted norm)
        Eigen::VectorXd pointErrors(const Eigen::MatrixXd& e, double scale)
            const;

        //- Fit rbf on the selected rows of values; errors at every
        //  boundary point into e
        void fitSubset
        (
            RbfInterpolator& rbf,
            const std::vector<int>& idx,
            const Eigen::MatrixXd& values,
            Eigen::MatrixXd& e
        ) const;

        //- The seed: minCentres points in farthest-point order
        std::vector<int> seed(const Eigen::MatrixXd& values) const;

        //- Greedy selection from the current set
        void select(const Eigen::MatrixXd& values);

        //- This process's share of the boundary points: the first and
        //  the number (all of them without a share)
        Eigen::Index shareFirst() const;
        Eigen::Index shareSize() const;

        //- Make rbf_ the system of selected_, evaluating at points and
        //  this process's share of the boundary
        void install(std::unique_ptr<RbfInterpolator> rbf);


public:

    // Constructors

        //- For the boundary points and the points to evaluate at.  Without
        //  reduction the RBF system of all boundary points is factorized
        //  here; with it, at the first fit of non-zero values.
        ReducedInterpolator
        (
            const PointArray& boundary,
            std::shared_ptr<const Kernel> kernel,
            const RbfOptions& options,
            const ReductionOptions& reduction,
            const PointArray& points
        );

        ReducedInterpolator(const ReducedInterpolator&) = delete;
        ReducedInterpolator& operator=(const ReducedInterpolator&) = delete;


    // Member Functions

        //- Weight of each column in the error measure of the next fits
        //  (> 0; e.g. a twist's rotation times a length, so that the error
        //  is measured as the displacement it makes)
        void setColumnWeights(const std::vector<double>& weights);

        //- Fit the values at every boundary point (nBoundary x m)
        void fitColumns(const Eigen::MatrixXd& values);

        //- Fit three columns
        void fit(const PointArray& values);

        //- The interpolant at the points (all columns), wall correction
        //  included
        void evaluateAtPoints(RowMatrix& out) const;

        //- The interpolant at the points (three columns)
        void evaluateAtPoints(PointArray& out) const;


    // Access

        //- Is the reduction on?
        bool reduced() const
        {
            return reduction_.active;
        }

        //- Diagonal of the boundary points' bounding box
        double boundingBoxDiagonal() const
        {
            return diagonal_;
        }

        //- Number of boundary points
        int nBoundary() const
        {
            return static_cast<int>(boundary_.rows());
        }

        //- Number of centres now (0 before the first selection)
        int nCentres() const
        {
            return static_cast<int>(selected_.size());
        }

        //- The centres chosen (indices of boundary points, in order)
        const std::vector<int>& selection() const
        {
            return selected_;
        }

        //- Restore a selection (InputError "selection" if invalid)
        void setSelection(const std::vector<int>& idx);

        //- The RBF system (nullptr before the first selection)
        const RbfInterpolator* interpolator() const
        {
            return rbf_.get();
        }

        //- Relative boundary error of the last fit (before the correction)
        double boundaryError() const
        {
            return error_;
        }

        //- What the last fit did beyond a plain fit ("" if nothing): e.g.
        //  "selected 412 centres, boundary error 8.1e-04"
        const std::string& lastEvent() const
        {
            return event_;
        }

        //- The reduction settings
        const ReductionOptions& reduction() const
        {
            return reduction_;
        }

        //- Number of points corrected near the walls
        long nCorrected() const
        {
            return correction_ ? correction_->nCorrected() : 0;
        }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
