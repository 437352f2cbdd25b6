/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "BodySearch.H"

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::BodySearch::BodySearch
(
    const PointArray& points,
    const std::vector<int>& bodies
)
:
    labels_(),
    members_(),
    trees_()
{
    const int n = static_cast<int>(points.rows());
    if (static_cast<int>(bodies.size()) != n)
    {
        std::ostringstream msg;
        msg << "BodySearch: " << bodies.size() << " body labels for "
            << n << " points";
        throw InputError("bodies", msg.str());
    }

    std::map<int, std::vector<int>> members;
    for (int j = 0; j < n; ++j)
    {
        members[bodies[j]].push_back(j);
    }
    for (auto& body : members)
    {
        const std::vector<int>& index = body.second;
        PointArray pts(index.size(), 3);
        for (std::size_t k = 0; k < index.size(); ++k)
        {
            pts.row(k) = points.row(index[k]);
        }
        labels_.push_back(body.first);
        trees_.emplace_back(new PointSearch(pts));
        members_.push_back(std::move(body.second));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::BodySearch::nearestOfOthers
(
    const Vec3& x,
    int body,
    std::vector<Hit>& hits,
    double radius
) const
{
    hits.clear();
    for (std::size_t b = 0; b < trees_.size(); ++b)
    {
        if (labels_[b] == body)
        {
            continue;
        }
        const Hit h(trees_[b]->nearest(x));
        if (h.second < radius)
        {
            hits.push_back(Hit(members_[b][h.first], h.second));
        }
    }
}


double rbfq::BodySearch::distanceToOthers(const Vec3& x, int body) const
{
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < trees_.size(); ++b)
    {
        if (labels_[b] != body)
        {
            d = std::min(d, trees_[b]->nearest(x).second);
        }
    }
    return d;
}

// ************************************************************************* //
