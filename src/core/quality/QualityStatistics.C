/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "QualityStatistics.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::QualityStatistics::QualityStatistics()
:
    count_(0),
    sum_(0),
    sumSquares_(0),
    minSizeShape_(1),
    minShape_(1),
    nInverted_(0),
    nWrongPyramids_(0),
    nWrongPyramidCells_(0),
    nInvalid_(0)
{}


rbfq::QualityStatistics::QualityStatistics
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
)
:
    count_(count),
    sum_(sum),
    sumSquares_(sumSquares),
    minSizeShape_(minSizeShape),
    minShape_(minShape),
    nInverted_(nInverted),
    nWrongPyramids_(nWrongPyramids),
    nWrongPyramidCells_(nWrongPyramidCells),
    nInvalid_(nInvalid)
{}


rbfq::QualityStatistics::QualityStatistics
(
    const MeshQuality::Values& values,
    const std::vector<char>* mask
)
:
    QualityStatistics()
{
    const std::size_t n = values.sizeShape.size();
    if (mask && mask->size() != n)
    {
        throw InputError("mask", "expected one entry per cell");
    }
    const bool pyramids = values.wrongPyramids.size() == n;
    for (std::size_t c = 0; c < n; ++c)
    {
        if (!mask || (*mask)[c])
        {
            add
            (
                values.sizeShape[c],
                values.shape[c],
                values.inverted[c] != 0,
                pyramids ? values.wrongPyramids[c] : 0
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::QualityStatistics::add
(
    const double sizeShape,
    const double shape,
    const bool inverted,
    const int wrongPyramids
)
{
    ++count_;
    sum_ += sizeShape;
    sumSquares_ += sizeShape*sizeShape;
    minSizeShape_ = std::min(minSizeShape_, sizeShape);
    minShape_ = std::min(minShape_, shape);
    if (inverted)
    {
        ++nInverted_;
    }
    nWrongPyramids_ += wrongPyramids;
    if (wrongPyramids > 0)
    {
        ++nWrongPyramidCells_;
    }
    if (inverted || wrongPyramids > 0)
    {
        ++nInvalid_;
    }
}


void rbfq::QualityStatistics::merge(const QualityStatistics& other)
{
    count_ += other.count_;
    sum_ += other.sum_;
    sumSquares_ += other.sumSquares_;
    minSizeShape_ = std::min(minSizeShape_, other.minSizeShape_);
    minShape_ = std::min(minShape_, other.minShape_);
    nInverted_ += other.nInverted_;
    nWrongPyramids_ += other.nWrongPyramids_;
    nWrongPyramidCells_ += other.nWrongPyramidCells_;
    nInvalid_ += other.nInvalid_;
}


double rbfq::QualityStatistics::mean() const
{
    return count_ ? sum_/count_ : 0;
}


double rbfq::QualityStatistics::standardDeviation() const
{
    if (!count_)
    {
        return 0;
    }
    const double m = mean();
    const double var = sumSquares_/count_ - m*m;
    return var > 0 ? std::sqrt(var) : 0;
}


// ************************************************************************* //
