/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::QualityStatistics

Description
    Mesh-level statistics of the cell metrics (doc/method.md): the
    number of cells, mean, standard deviation and minimum of f_ss, minimum
    of f_shape, the number of inverted cells (measure not positive), of
    wrongly oriented face pyramids, of cells with one, and of invalid cells
    (either; OpenFOAM's criterion, see MeshQuality), over all cells or over
    a subset.

    Kept as sums (count, sum, sum of squares) and minima, so that the
    statistics of the parts of a decomposed mesh combine exactly: merge()
    here, or a sum/min reduction of the raw members across processors
    followed by the raw constructor.  The standard deviation is the
    population one, sqrt(mean(f^2) - mean(f)^2) (f_ss lies in [0, 1], so
    the difference loses nothing that matters).  An empty set has mean 0,
    standard deviation 0 and minima 1 (the neutral value of a minimum over
    metrics in [0, 1]).

Usage
    \verbatim
    rbfq::QualityStatistics all(values);           // every cell
    rbfq::QualityStatistics near(values, &mask);   // cells with mask[c] != 0
    all.mean(); all.standardDeviation(); all.minSizeShape(); all.nInvalid();
    \endverbatim

SourceFiles
    QualityStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_QualityStatistics_H
#define rbfq_QualityStatistics_H

#include "MeshQuality.H"

#include <vector>

namespace rbfq
{

class QualityStatistics
{
    // Private data

        //- Number of cells
        long count_;

        //- Sum of f_ss
        double sum_;

        //- Sum of f_ss^2
        double sumSquares_;

        //- Minimum f_ss
        double minSizeShape_;

        //- Minimum f_shape
        double minShape_;

        //- Number of inverted cells
        long nInverted_;

        //- Number of wrongly oriented face pyramids
        long nWrongPyramids_;

        //- Number of cells with a wrongly oriented face pyramid
        long nWrongPyramidCells_;

        //- Number of invalid cells (inverted or a wrong face pyramid)
        long nInvalid_;


public:

    // Constructors

        //- Empty statistics
        QualityStatistics();

        //- From raw members (e.g. after a parallel reduction)
        QualityStatistics
        (
            const long count,
            const double sum,
            const double sumSquares,
            const double minSizeShape,
            const double minShape,
            const long nInverted,
            const long nWrongPyramids,
            const long nWrongPyramidCells,
            const long nInvalid
        );

        //- Of all cells, or of the cells c with (*mask)[c] != 0.
        //  Throws InputError when the mask has the wrong size.
        explicit QualityStatistics
        (
            const MeshQuality::Values& values,
            const std::vector<char>* mask = nullptr
        );


    // Member Functions

        //- Add one cell: its f_ss, f_shape, whether inverted, and its
        //  number of wrongly oriented face pyramids
        void add
        (
            const double sizeShape,
            const double shape,
            const bool inverted,
            const int wrongPyramids = 0
        );

        //- Add the cells of other statistics
        void merge(const QualityStatistics& other);

        //- Number of cells
        long count() const { return count_; }

        //- Sum of f_ss
        double sum() const { return sum_; }

        //- Sum of f_ss^2
        double sumSquares() const { return sumSquares_; }

        //- Mean of f_ss (0 when empty)
        double mean() const;

        //- Population standard deviation of f_ss (0 when empty)
        double standardDeviation() const;

        //- Minimum f_ss (1 when empty)
        double minSizeShape() const { return minSizeShape_; }

        //- Minimum f_shape (1 when empty)
        double minShape() const { return minShape_; }

        //- Number of inverted cells (measure not positive)
        long nInverted() const { return nInverted_; }

        //- Number of wrongly oriented face pyramids
        long nWrongPyramids() const { return nWrongPyramids_; }

        //- Number of cells with a wrongly oriented face pyramid
        long nWrongPyramidCells() const { return nWrongPyramidCells_; }

        //- Number of invalid cells (inverted or a wrong face pyramid)
        long nInvalid() const { return nInvalid_; }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
