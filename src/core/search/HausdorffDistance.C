/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "HausdorffDistance.H"
#include "PointSearch.H"

#include <algorithm>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The rows of p mapped by projection (copied as they are without one)
rbfq::PointArray mapped
(
    const rbfq::PointArray& p,
    const rbfq::PointProjection& projection
)
{
    rbfq::PointArray q(p);
    if (projection)
    {
        for (int i = 0; i < int(q.rows()); ++i)
        {
            q.row(i) = projection(p.row(i).transpose()).transpose();
        }
    }
    return q;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

double rbfq::largestNearestDistance
(
    const PointArray& from,
    const PointArray& to,
    const PointProjection& projection
)
{
    if (from.rows() == 0)
    {
        return 0;
    }
    if (to.rows() == 0)
    {
        std::ostringstream msg;
        msg << "largestNearestDistance: " << from.rows()
            << " points but none to measure the distance to";
        throw InputError("points", msg.str());
    }
    const PointSearch search(mapped(to, projection));
    const PointArray f(mapped(from, projection));
    double largest = 0;
    for (int i = 0; i < int(f.rows()); ++i)
    {
        largest = std::max(largest, search.nearest(f.row(i).transpose()).second);
    }
    return largest;
}


double rbfq::staticToMovingDistance
(
    const PointArray& centres,
    const std::vector<int>& bodies,
    const PointProjection& projection
)
{
    if (int(bodies.size()) != int(centres.rows()))
    {
        std::ostringstream msg;
        msg << "staticToMovingDistance: " << bodies.size()
            << " body labels for " << centres.rows() << " centres";
        throw InputError("bodies", msg.str());
    }
    std::vector<int> fixedRows;
    std::vector<int> movingRows;
    for (int i = 0; i < int(bodies.size()); ++i)
    {
        (bodies[i] < 0 ? fixedRows : movingRows).push_back(i);
    }
    const auto rows = [&](const std::vector<int>& idx)
    {
        PointArray p(idx.size(), 3);
        for (std::size_t k = 0; k < idx.size(); ++k)
        {
            p.row(k) = centres.row(idx[k]);
        }
        return p;
    };
    return largestNearestDistance(rows(fixedRows), rows(movingRows), projection);
}

// ************************************************************************* //
