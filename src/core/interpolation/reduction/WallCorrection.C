/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WallCorrection.H"
#include "PointSearch.H"

#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::WallCorrection::WallCorrection
(
    const PointArray& boundary,
    const PointArray& points,
    int nNeighbours,
    double radius
)
:
    start_(1, 0),
    index_(),
    weight_(),
    nBoundary_(static_cast<int>(boundary.rows()))
{
    if (nNeighbours < 1)
    {
        throw InputError
        (
            "correctionNeighbours",
            "WallCorrection: the number of neighbours must be at least 1"
        );
    }
    if (!(radius > 0))
    {
        std::ostringstream msg;
        msg << "WallCorrection: the correction radius must be > 0, not "
            << radius;
        throw InputError("correctionRadius", msg.str());
    }

    start_.reserve(points.rows() + 1);
    if (nBoundary_ == 0)
    {
        start_.resize(points.rows() + 1, 0);
        return;
    }

    const PointSearch search(boundary);
    const int k = std::min(nNeighbours, nBoundary_);
    // One more than k: its distance is where the weights reach zero
    const int kAsk = std::min(nNeighbours + 1, nBoundary_);
    std::vector<PointSearch::Hit> hits;
    std::vector<double> w;

    for (Eigen::Index i = 0; i < points.rows(); ++i)
    {
        const Vec3 x(points.row(i).transpose());
        search.kNearest(x, kAsk, hits);
        const double r1 = hits[0].second;
        const double s = r1/radius;
        if (s < 1)
        {
            const double beta = std::pow(1 - s, 4)*(4*s + 1);
            // Too few boundary points for a (k+1)-th: a reach a little
            // beyond the farthest
            const double R =
                kAsk > k ? hits[k].second : 1.01*hits[k - 1].second + radius;

            if (r1 <= 1e-14*radius || !(R > 0))
            {
                // On a boundary point: its error alone
                index_.push_back(hits[0].first);
                weight_.push_back(beta);
            }
            else
            {
                w.assign(k, 0);
                double sum = 0;
                for (int j = 0; j < k; ++j)
                {
                    const double r = hits[j].second;
                    const double q = std::max(R - r, 0.0)/(R*r);
                    w[j] = q*q;
                    sum += w[j];
                }
                for (int j = 0; j < k; ++j)
                {
                    if (w[j] > 0)
                    {
                        index_.push_back(hits[j].first);
                        weight_.push_back(beta*w[j]/sum);
                    }
                }
            }
        }
        start_.push_back(static_cast<long>(index_.size()));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::WallCorrection::add
(
    const Eigen::MatrixXd& errors,
    RowMatrix& out
) const
{
    if (errors.rows() != nBoundary_ || out.rows() != nPoints())
    {
        std::ostringstream msg;
        msg << "WallCorrection: " << errors.rows() << " errors for "
            << nBoundary_ << " boundary points, output of " << out.rows()
            << " rows for " << nPoints() << " points";
        throw Error(msg.str());
    }
    if (errors.cols() != out.cols())
    {
        throw Error("WallCorrection: errors and output differ in columns");
    }

    const Eigen::Index m = errors.cols();
    for (int i = 0; i < nPoints(); ++i)
    {
        for (long s = start_[i]; s < start_[i + 1]; ++s)
        {
            const int j = index_[s];
            const double a = weight_[s];
            for (Eigen::Index c = 0; c < m; ++c)
            {
                out(i, c) += a*errors(j, c);
            }
        }
    }
}


long rbfq::WallCorrection::nCorrected() const
{
    long n = 0;
    for (int i = 0; i < nPoints(); ++i)
    {
        n += (start_[i + 1] > start_[i]);
    }
    return n;
}

// ************************************************************************* //
