/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "CentreMerge.H"
#include "PointSearch.H"
#include "unionFind.H"

#include <algorithm>
#include <numeric>
#include <sstream>



// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::CentreMerge::CentreMerge
(
    const PointArray& points,
    const std::vector<double>& localLength,
    const std::vector<int>& priority,
    double relTol,
    double absTol
)
:
    keptAs_(points.rows()),
    nKept_(0)
{
    const int n = static_cast<int>(points.rows());
    if
    (
        static_cast<int>(localLength.size()) != n
     || static_cast<int>(priority.size()) != n
    )
    {
        std::ostringstream msg;
        msg << "CentreMerge: " << n << " points, " << localLength.size()
            << " local lengths, " << priority.size() << " priorities";
        throw Error(msg.str());
    }
    if (!(relTol >= 0 && absTol >= 0))
    {
        throw InputError
        (
            "mergeTolerance", "CentreMerge: tolerances must be >= 0"
        );
    }
    if (n == 0)
    {
        return;
    }

    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);

    const PointSearch search(points);
    std::vector<PointSearch::Hit> hits;
    for (int i = 0; i < n; ++i)
    {
        const double ri = std::max(absTol, relTol*localLength[i]);
        if (!(ri > 0))
        {
            continue;
        }
        search.withinRadius(points.row(i).transpose(), ri, hits);
        for (const PointSearch::Hit& h : hits)
        {
            const int j = h.first;
            if (j == i)
            {
                continue;
            }
            const double tol = std::max
            (
                absTol,
                relTol*std::min(localLength[i], localLength[j])
            );
            if (h.second <= tol)
            {
                unionFind::join(parent, i, j);
            }
        }
    }

    // Each cluster's member of lowest (priority, index)
    std::vector<int> best(n, -1);
    for (int i = 0; i < n; ++i)
    {
        const int r = unionFind::root(parent, i);
        const int b = best[r];
        if (b < 0 || priority[i] < priority[b])
        {
            best[r] = i;
        }
    }
    for (int i = 0; i < n; ++i)
    {
        keptAs_[i] = best[unionFind::root(parent, i)];
        nKept_ += (keptAs_[i] == i);
    }
}

// ************************************************************************* //
