/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "BoundarySurface.H"
#include "unionFind.H"
#include "PointSearch.H"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace
{

//- Lexicographic order of two rows (x, then y, then z)
bool lexLess(const rbfq::PointArray& a, int i, const rbfq::PointArray& b, int j)
{
    for (int d = 0; d < 3; ++d)
    {
        if (a(i, d) < b(j, d)) return true;
        if (b(j, d) < a(i, d)) return false;
    }
    return false;
}


//- Rotate a face to start at its smallest index (orientation kept)
rbfq::BoundarySurface::Face canonical(const rbfq::BoundarySurface::Face& f)
{
    const std::size_t start = static_cast<std::size_t>
    (
        std::min_element(f.begin(), f.end()) - f.begin()
    );
    rbfq::BoundarySurface::Face g(f.size());
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        g[k] = f[(start + k) % f.size()];
    }
    return g;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void rbfq::BoundarySurface::buildAddressing()
{
    const int n = size();
    pointFaces_.assign(n, std::vector<int>());
    pointNeighbours_.assign(n, std::vector<int>());

    for (std::size_t fi = 0; fi < faces_.size(); ++fi)
    {
        const Face& f = faces_[fi];
        if (f.size() < 3)
        {
            std::ostringstream msg;
            msg << "BoundarySurface: face " << fi << " has " << f.size()
                << " points, at least 3 needed";
            throw InputError("faces", msg.str());
        }
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            if (f[k] < 0 || f[k] >= n)
            {
                std::ostringstream msg;
                msg << "BoundarySurface: face " << fi << " uses point "
                    << f[k] << ", out of range [0, " << n << ")";
                throw InputError("faces", msg.str());
            }
        }
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            const int a = f[k];
            const int b = f[(k + 1) % f.size()];
            pointFaces_[a].push_back(static_cast<int>(fi));
            if (a != b)
            {
                pointNeighbours_[a].push_back(b);
                pointNeighbours_[b].push_back(a);
            }
        }
    }

    for (int i = 0; i < n; ++i)
    {
        std::vector<int>& pf = pointFaces_[i];
        std::sort(pf.begin(), pf.end());
        pf.erase(std::unique(pf.begin(), pf.end()), pf.end());

        std::vector<int>& nb = pointNeighbours_[i];
        std::sort(nb.begin(), nb.end());
        nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::BoundarySurface::BoundarySurface()
:
    points_(0, 3),
    faces_(),
    pointFaces_(),
    pointNeighbours_()
{}


rbfq::BoundarySurface::BoundarySurface
(
    const PointArray& points,
    const FaceList& faces
)
:
    points_(points),
    faces_(faces),
    pointFaces_(),
    pointNeighbours_()
{
    buildAddressing();
}


rbfq::BoundarySurface rbfq::BoundarySurface::merged
(
    const std::vector<PointArray>& pieces,
    const std::vector<FaceList>& pieceFaces,
    double mergeTolerance,
    std::vector<std::vector<int>>& pieceToMerged
)
{
    if (!(mergeTolerance >= 0))
    {
        throw InputError
        (
            "mergeTolerance",
            "BoundarySurface::merged: the merge tolerance must be >= 0"
        );
    }
    if (pieces.size() != pieceFaces.size())
    {
        throw InputError
        (
            "faces",
            "BoundarySurface::merged: as many face lists as point pieces"
            " are needed"
        );
    }

    // All points, piece after piece
    std::vector<int> offset(pieces.size() + 1, 0);
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
        offset[p + 1] = offset[p] + static_cast<int>(pieces[p].rows());
    }
    const int nAll = offset.back();
    PointArray all(nAll, 3);
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
        if (pieces[p].rows())
        {
            all.middleRows(offset[p], pieces[p].rows()) = pieces[p];
        }
    }

    // Clusters of points within the tolerance (union-find: independent of
    // the order in which the pairs are found)
    std::vector<int> parent(nAll);
    std::iota(parent.begin(), parent.end(), 0);
    if (nAll)
    {
        const PointSearch search(all);
        std::vector<PointSearch::Hit> hits;
        for (int i = 0; i < nAll; ++i)
        {
            search.withinRadius(all.row(i).transpose(), mergeTolerance, hits);
            for (std::size_t h = 0; h < hits.size(); ++h)
            {
                unionFind::join(parent, i, hits[h].first);
            }
        }
    }

    // Representative of each cluster: its lexicographically smallest point
    std::vector<int> rep(nAll, -1);
    std::vector<int> roots;
    for (int i = 0; i < nAll; ++i)
    {
        const int r = unionFind::root(parent, i);
        if (rep[r] < 0)
        {
            rep[r] = i;
            roots.push_back(r);
        }
        else if (lexLess(all, i, all, rep[r]))
        {
            rep[r] = i;
        }
    }

    // Merged points sorted lexicographically (distinct clusters have
    // distinct representatives, so the order is total)
    std::vector<int> order(roots.size());
    std::iota(order.begin(), order.end(), 0);
    {
        struct RepLess
        {
            const PointArray& pts;
            const std::vector<int>& rep;
            const std::vector<int>& roots;
            bool operator()(int a, int b) const
            {
                return lexLess(pts, rep[roots[a]], pts, rep[roots[b]]);
            }
        };
        const RepLess less = {all, rep, roots};
        std::sort(order.begin(), order.end(), less);
    }

    const int nMerged = static_cast<int>(roots.size());
    PointArray mergedPoints(nMerged, 3);
    std::vector<int> rootToMerged(nAll, -1);
    for (int m = 0; m < nMerged; ++m)
    {
        const int r = roots[order[m]];
        rootToMerged[r] = m;
        mergedPoints.row(m) = all.row(rep[r]);
    }

    pieceToMerged.assign(pieces.size(), std::vector<int>());
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
        const int np = static_cast<int>(pieces[p].rows());
        pieceToMerged[p].resize(np);
        for (int i = 0; i < np; ++i)
        {
            pieceToMerged[p][i] =
                rootToMerged[unionFind::root(parent, offset[p] + i)];
        }
    }

    // Faces, renumbered and in canonical order
    FaceList faces;
    for (std::size_t p = 0; p < pieceFaces.size(); ++p)
    {
        const int np = static_cast<int>(pieces[p].rows());
        for (std::size_t fi = 0; fi < pieceFaces[p].size(); ++fi)
        {
            const Face& f = pieceFaces[p][fi];
            Face g(f.size());
            for (std::size_t k = 0; k < f.size(); ++k)
            {
                if (f[k] < 0 || f[k] >= np)
                {
                    std::ostringstream msg;
                    msg << "BoundarySurface::merged: face " << fi
                        << " of piece " << p << " uses point " << f[k]
                        << ", out of range [0, " << np << ")";
                    throw InputError("faces", msg.str());
                }
                g[k] = pieceToMerged[p][f[k]];
            }
            for (std::size_t k = 0; k < g.size(); ++k)
            {
                if (g[k] == g[(k + 1) % g.size()])
                {
                    std::ostringstream msg;
                    msg << "BoundarySurface::merged: face " << fi
                        << " of piece " << p << " loses a vertex: two of its"
                        << " points are closer than the merge tolerance "
                        << mergeTolerance;
                    throw InputError("mergeTolerance", msg.str());
                }
            }
            faces.push_back(canonical(g));
        }
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());

    return BoundarySurface(mergedPoints, faces);
}


rbfq::PointArray rbfq::BoundarySurface::mergedPositions
(
    const std::vector<PointArray>& pieces,
    const std::vector<std::vector<int>>& pieceToMerged,
    int nMerged
)
{
    if (pieces.size() != pieceToMerged.size())
    {
        throw InputError
        (
            "pieceToMerged",
            "BoundarySurface::mergedPositions: one map per piece is needed"
        );
    }

    PointArray result = PointArray::Zero(nMerged, 3);
    std::vector<bool> set(nMerged, false);
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
        const std::vector<int>& map = pieceToMerged[p];
        if (static_cast<std::size_t>(pieces[p].rows()) != map.size())
        {
            throw InputError
            (
                "pieceToMerged",
                "BoundarySurface::mergedPositions: a piece and its map"
                " differ in size"
            );
        }
        for (std::size_t i = 0; i < map.size(); ++i)
        {
            const int m = map[i];
            if (m < 0 || m >= nMerged)
            {
                throw InputError
                (
                    "pieceToMerged",
                    "BoundarySurface::mergedPositions: merged index out"
                    " of range"
                );
            }
            const int pi = static_cast<int>(i);
            if (!set[m] || lexLess(pieces[p], pi, result, m))
            {
                result.row(m) = pieces[p].row(pi);
                set[m] = true;
            }
        }
    }
    for (int m = 0; m < nMerged; ++m)
    {
        if (!set[m])
        {
            throw InputError
            (
                "pieceToMerged",
                "BoundarySurface::mergedPositions: a merged point has no"
                " copy in the pieces"
            );
        }
    }
    return result;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

rbfq::Vec3 rbfq::BoundarySurface::faceAreaVector
(
    const PointArray& positions,
    const Face& f
)
{
    const std::size_t n = f.size();
    if (n == 3)
    {
        const Vec3 a = positions.row(f[0]).transpose();
        const Vec3 b = positions.row(f[1]).transpose();
        const Vec3 c = positions.row(f[2]).transpose();
        return 0.5*(b - a).cross(c - a);
    }

    Vec3 centre = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k)
    {
        centre += positions.row(f[k]).transpose();
    }
    centre /= static_cast<double>(n);

    Vec3 area = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Vec3 a = positions.row(f[k]).transpose() - centre;
        const Vec3 b = positions.row(f[(k + 1) % n]).transpose() - centre;
        area += a.cross(b);
    }
    return 0.5*area;
}


rbfq::PointArray rbfq::BoundarySurface::pointNormals
(
    const PointArray& positions
) const
{
    if (positions.rows() != points_.rows())
    {
        std::ostringstream msg;
        msg << "BoundarySurface::pointNormals: " << positions.rows()
            << " positions given for " << points_.rows() << " points";
        throw InputError("positions", msg.str());
    }

    std::vector<Vec3> faceAreas(faces_.size());
    std::vector<double> faceMags(faces_.size());
    for (std::size_t fi = 0; fi < faces_.size(); ++fi)
    {
        faceAreas[fi] = faceAreaVector(positions, faces_[fi]);
        faceMags[fi] = faceAreas[fi].norm();
    }

    PointArray normals(points_.rows(), 3);
    for (int i = 0; i < size(); ++i)
    {
        Vec3 sum = Vec3::Zero();
        double mags = 0;
        for (std::size_t k = 0; k < pointFaces_[i].size(); ++k)
        {
            sum += faceAreas[pointFaces_[i][k]];
            mags += faceMags[pointFaces_[i][k]];
        }
        const double len = sum.norm();
        if (!(len > 1e-12*mags) || !std::isfinite(len))
        {
            std::ostringstream msg;
            msg << "BoundarySurface::pointNormals: the area vectors of the "
                << pointFaces_[i].size() << " face(s) around point " << i
                << " at (" << positions(i, 0) << ' ' << positions(i, 1) << ' '
                << positions(i, 2) << ") sum to zero: no normal";
            throw NumericalError(msg.str());
        }
        normals.row(i) = (sum/len).transpose();
    }
    return normals;
}

// ************************************************************************* //
