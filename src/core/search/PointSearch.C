/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "PointSearch.H"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

namespace
{

//- nanoflann dataset adaptor over a PointArray (must outlive the tree)
struct CloudAdaptor
{
    const rbfq::PointArray& pts;

    explicit CloudAdaptor(const rbfq::PointArray& p) : pts(p) {}

    std::size_t kdtree_get_point_count() const
    {
        return static_cast<std::size_t>(pts.rows());
    }

    double kdtree_get_pt(const std::size_t i, const std::size_t d) const
    {
        return pts(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
    }

    template<class BBox>
    bool kdtree_get_bbox(BBox&) const
    {
        return false;
    }
};

typedef nanoflann::KDTreeSingleIndexAdaptor
<
    nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
    CloudAdaptor,
    3,
    std::size_t
> KdTree;

#if NANOFLANN_VERSION >= 0x150
typedef nanoflann::SearchParameters SearchParams;
typedef std::vector<nanoflann::ResultItem<std::size_t, double>> RadiusMatches;
#else
typedef nanoflann::SearchParams SearchParams;
typedef std::vector<std::pair<std::size_t, double>> RadiusMatches;
#endif

inline std::size_t matchIndex(const RadiusMatches::value_type& m)
{
    return m.first;
}

inline double matchDistSqr(const RadiusMatches::value_type& m)
{
    return m.second;
}

} // End anonymous namespace


struct rbfq::PointSearch::Tree
{
    CloudAdaptor adaptor;
    KdTree tree;

    explicit Tree(const PointArray& pts)
    :
        adaptor(pts),
        tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10))
    {
        tree.buildIndex();
    }
};


rbfq::PointSearch::PointSearch(const PointArray& points)
:
    points_(points),
    tree_()
{
    if (points_.rows() == 0)
    {
        throw InputError("points", "PointSearch: empty point cloud");
    }
    tree_.reset(new Tree(points_));
}


rbfq::PointSearch::~PointSearch()
{}


rbfq::PointSearch::Hit rbfq::PointSearch::nearest(const Vec3& x) const
{
    const double q[3] = {x[0], x[1], x[2]};

    // Ask for two, so that an exact tie can be broken by index
    const std::size_t k = std::min<std::size_t>(2, points_.rows());
    std::size_t idx[2] = {0, 0};
    double d2[2] = {0, 0};
    nanoflann::KNNResultSet<double, std::size_t> result(k);
    result.init(idx, d2);
    tree_->tree.findNeighbors(result, q, SearchParams());

    std::size_t best = idx[0];
    if (k == 2 && d2[1] == d2[0])
    {
        // A tie (of two or more: the 2-nearest search keeps only two):
        // all points at exactly that distance, the lowest index wins
        RadiusMatches matches;
        SearchParams params;
        params.sorted = false;
        tree_->tree.radiusSearch(q, d2[0], matches, params);
        for (const auto& m : matches)
        {
            if (matchDistSqr(m) == d2[0] && matchIndex(m) < best)
            {
                best = matchIndex(m);
            }
        }
        if (idx[1] < best)
        {
            best = idx[1];
        }
    }
    return Hit(static_cast<int>(best), std::sqrt(d2[0]));
}


void rbfq::PointSearch::withinRadius
(
    const Vec3& x,
    double r,
    std::vector<Hit>& hits
) const
{
    hits.clear();
    const double q[3] = {x[0], x[1], x[2]};
    RadiusMatches matches;
    SearchParams params;
    params.sorted = false;
    // Tiny relative slack so that points exactly at distance r are kept
    const double r2 = r*r*(1 + 1e-14);
    tree_->tree.radiusSearch(q, r2, matches, params);

    hits.reserve(matches.size());
    for (const auto& m : matches)
    {
        hits.push_back
        (
            Hit(static_cast<int>(matchIndex(m)), std::sqrt(matchDistSqr(m)))
        );
    }
    std::sort(hits.begin(), hits.end());
}


void rbfq::PointSearch::kNearest
(
    const Vec3& x,
    int k,
    std::vector<Hit>& hits
) const
{
    hits.clear();
    const std::size_t n =
        std::min<std::size_t>(std::max(k, 0), points_.rows());
    if (n == 0)
    {
        return;
    }
    const double q[3] = {x[0], x[1], x[2]};
    std::vector<std::size_t> idx(n);
    std::vector<double> d2(n);
    nanoflann::KNNResultSet<double, std::size_t> result(n);
    result.init(idx.data(), d2.data());
    tree_->tree.findNeighbors(result, q, SearchParams());

    const std::size_t found = result.size();
    hits.reserve(found);
    for (std::size_t i = 0; i < found; ++i)
    {
        hits.push_back(Hit(static_cast<int>(idx[i]), std::sqrt(d2[i])));
    }
    std::sort
    (
        hits.begin(),
        hits.end(),
        [](const Hit& a, const Hit& b)
        {
            return a.second < b.second
                || (a.second == b.second && a.first < b.first);
        }
    );
}

// ************************************************************************* //
