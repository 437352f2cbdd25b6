/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::QualityStatistics

Description
    Mesh-level statistics of the cell metrics (METHOD.md section 5): the
    number of cells, mean, standard deviation and minimum of f_ss, minimum
    of f_shape and the number of inverted cells, over all cells or over a
    subset.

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
    all.mean(); all.standardDeviation(); all.minSizeShape(); all.nInverted();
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
            const long nInverted
        );

        //- Of all cells, or of the cells c with (*mask)[c] != 0.
        //  Throws InputError when the mask has the wrong size.
        explicit QualityStatistics
        (
            const MeshQuality::Values& values,
            const std::vector<char>* mask = nullptr
        );


    // Member Functions

        //- Add one cell
        void add(const double sizeShape, const double shape, const bool inverted);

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

        //- Number of inverted cells
        long nInverted() const { return nInverted_; }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
