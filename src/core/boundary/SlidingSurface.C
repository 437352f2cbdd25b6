/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

\*---------------------------------------------------------------------------*/

#include "SlidingSurface.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::SlidingSurface::SlidingSurface
(
    const BoundarySurface& surface,
    const double planarTolerance
)
{
    const PointArray& pts = surface.points();
    const BoundarySurface::FaceList& faces = surface.faces();
    if (faces.empty())
    {
        throw InputError("faces", "a sliding surface needs faces");
    }

    // Corners: the points, then one vertex average per face
    const int nPts = static_cast<int>(pts.rows());
    vertices_.resize(nPts + static_cast<int>(faces.size()), 3);
    vertices_.topRows(nPts) = pts;
    Vec3 area = Vec3::Zero();
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
        const BoundarySurface::Face& face = faces[f];
        Vec3 c = Vec3::Zero();
        for (const int p : face)
        {
            c += pts.row(p).transpose();
        }
        c /= double(face.size());
        const int ci = nPts + static_cast<int>(f);
        vertices_.row(ci) = c.transpose();
        for (std::size_t i = 0; i < face.size(); ++i)
        {
            triangles_.push_back
            (
                std::array<int, 3>
                {{face[i], face[(i + 1) % face.size()], ci}}
            );
        }
        area += BoundarySurface::faceAreaVector(pts, face);
    }

    // The centroids searched, and how far a corner is from its centroid
    PointArray centroids(static_cast<int>(triangles_.size()), 3);
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        Vec3 g = Vec3::Zero();
        for (const int v : triangles_[t])
        {
            g += vertices_.row(v).transpose();
        }
        g /= 3.0;
        centroids.row(static_cast<int>(t)) = g.transpose();
        for (const int v : triangles_[t])
        {
            maxRadius_ =
                std::max(maxRadius_, (vertices_.row(v).transpose() - g).norm());
        }
    }
    centroids_.reset(new PointSearch(centroids));

    extent_ = (pts.colwise().maxCoeff() - pts.colwise().minCoeff()).norm();

    // Planar: every point on the plane of the summed area vector
    const double a = area.norm();
    if (a > 0)
    {
        normal_ = area/a;
        origin_ = pts.colwise().mean().transpose();
        double off = 0;
        for (int i = 0; i < nPts; ++i)
        {
            off = std::max
            (
                off, std::abs((pts.row(i).transpose() - origin_).dot(normal_))
            );
        }
        planar_ = off <= planarTolerance*extent_;
    }
    if (!planar_)
    {
        normal_.setZero();
        origin_.setZero();
    }
}


rbfq::SlidingSurface::~SlidingSurface() = default;

rbfq::SlidingSurface::SlidingSurface(SlidingSurface&&) noexcept = default;

rbfq::SlidingSurface& rbfq::SlidingSurface::operator=
(
    SlidingSurface&&
) noexcept = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::Vec3 rbfq::SlidingSurface::closestOnTriangle
(
    const Vec3& x,
    const Vec3& a,
    const Vec3& b,
    const Vec3& c
)
{
    // Ericson, Real-Time Collision Detection, 5.1.5: the Voronoi region of
    // the triangle's features that holds x
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    const Vec3 ap = x - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return a;
    }
    const Vec3 bp = x - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return b;
    }
    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        return a + (d1/(d1 - d3))*ab;
    }
    const Vec3 cp = x - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return c;
    }
    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        return a + (d2/(d2 - d6))*ac;
    }
    const double va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        return b + ((d4 - d3)/((d4 - d3) + (d5 - d6)))*(c - b);
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0))
    {
        // A degenerate (zero-area) triangle: its closest edge point
        Vec3 best = a;
        const Vec3 cand[3] =
        {
            closestOnTriangle(x, a, b, b),
            closestOnTriangle(x, b, c, c),
            closestOnTriangle(x, c, a, a)
        };
        for (const Vec3& q : cand)
        {
            if ((q - x).squaredNorm() < (best - x).squaredNorm())
            {
                best = q;
            }
        }
        return best;
    }
    const double v = vb/denom;
    const double w = vc/denom;
    return a + v*ab + w*ac;
}


void rbfq::SlidingSurface::nearerOnTriangle
(
    const Vec3& x,
    const int t,
    Vec3& best,
    double& bestD
) const
{
    const std::array<int, 3>& v = triangles_[t];
    const Vec3 q = closestOnTriangle
    (
        x,
        vertices_.row(v[0]).transpose(),
        vertices_.row(v[1]).transpose(),
        vertices_.row(v[2]).transpose()
    );
    const double d = (q - x).squaredNorm();
    if (bestD < 0 || d < bestD)
    {
        bestD = d;
        best = q;
    }
}


rbfq::Vec3 rbfq::SlidingSurface::closestOnTriangles(const Vec3& x) const
{
    // The nearest centroid's triangle contains a point at distance <= dc,
    // so the closest triangle has its centroid within dc + maxRadius_
    const PointSearch::Hit nearest = centroids_->nearest(x);
    std::vector<PointSearch::Hit> hits;
    centroids_->withinRadius
    (
        x, nearest.second + maxRadius_*(1 + 1e-12) + 1e-300, hits
    );

    Vec3 best = Vec3::Zero();
    double bestD = -1;
    for (const PointSearch::Hit& h : hits)
    {
        nearerOnTriangle(x, h.first, best, bestD);
    }
    return best;
}


rbfq::Vec3 rbfq::SlidingSurface::closestPointBruteForce(const Vec3& x) const
{
    Vec3 best = Vec3::Zero();
    double bestD = -1;
    for (int t = 0; t < nTriangles(); ++t)
    {
        nearerOnTriangle(x, t, best, bestD);
    }
    return best;
}


rbfq::Vec3 rbfq::SlidingSurface::closestPoint(const Vec3& x) const
{
    if (planar_)
    {
        return x - (x - origin_).dot(normal_)*normal_;
    }
    return closestOnTriangles(x);
}


rbfq::Vec3 rbfq::SlidingSurface::slide
(
    const Vec3& x0,
    const Vec3& d,
    const Eigen::Matrix3d& P,
    const std::vector<const SlidingSurface*>& surfaces,
    const double tolerance,
    const int maxPasses
)
{
    Vec3 x = x0 + P*d;
    for (int pass = 0; pass < maxPasses && !surfaces.empty(); ++pass)
    {
        double moved = 0;
        for (const SlidingSurface* s : surfaces)
        {
            const Vec3 y = s->closestPoint(x);
            moved = std::max(moved, (y - x).norm());
            x = y;
        }
        if (moved <= tolerance || surfaces.size() == 1)
        {
            break;
        }
    }
    return x - x0;
}

// ************************************************************************* //
