// Unit tests: Knupp's quality metrics (rbfq::KnuppMetrics), their use on
// meshes (rbfq::MeshConnectivity, rbfq::MeshQuality) and the mesh-level
// statistics (rbfq::QualityStatistics).  Expected values are computed by
// hand in the comments.

#include "KnuppMetrics.H"
#include "MeshConnectivity.H"
#include "MeshQuality.H"
#include "QualityStatistics.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

using rbfq::KnuppMetrics;
using rbfq::MeshConnectivity;
using rbfq::MeshQuality;
using rbfq::PointArray;
using rbfq::QualityStatistics;
using rbfq::Vec3;

namespace
{

const double tol = 1e-12;

//- A face: point indices, ordered so that the right-hand normal is outward
typedef std::vector<int> Face;

//- A cell: its faces
typedef std::vector<Face> Cell;


//- Connectivity in OpenFOAM's layout from cells given by outward faces:
//  shared faces matched by their point sets, internal faces first
MeshConnectivity connect(const int nPoints, const std::vector<Cell>& cells)
{
    struct Entry { Face pts; int owner; int neighbour; };
    std::vector<Entry> faces;
    std::map<Face, int> index;

    for (std::size_t c = 0; c < cells.size(); ++c)
    {
        for (const Face& f : cells[c])
        {
            Face key(f);
            std::sort(key.begin(), key.end());
            const auto it = index.find(key);
            if (it == index.end())
            {
                index[key] = static_cast<int>(faces.size());
                faces.push_back(Entry{f, static_cast<int>(c), -1});
            }
            else
            {
                faces[it->second].neighbour = static_cast<int>(c);
            }
        }
    }

    std::stable_partition
    (
        faces.begin(), faces.end(),
        [](const Entry& e) { return e.neighbour >= 0; }
    );

    std::vector<int> start(1, 0), pts, own, nei;
    for (const Entry& e : faces)
    {
        pts.insert(pts.end(), e.pts.begin(), e.pts.end());
        start.push_back(static_cast<int>(pts.size()));
        own.push_back(e.owner);
        if (e.neighbour >= 0)
        {
            nei.push_back(e.neighbour);
        }
    }
    return MeshConnectivity
    (
        nPoints, static_cast<int>(cells.size()), start, pts, own, nei
    );
}


//- Outward faces of a tetrahedron (a, b, c, d) of positive orientation
Cell tetCell(const int a, const int b, const int c, const int d)
{
    return Cell{{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}};
}


//- Outward faces of a hexahedron in OpenFOAM's point order
Cell hexCell(const int v[8])
{
    return Cell
    {
        {v[0], v[4], v[7], v[3]}, {v[1], v[2], v[6], v[5]},
        {v[0], v[1], v[5], v[4]}, {v[3], v[7], v[6], v[2]},
        {v[0], v[3], v[2], v[1]}, {v[4], v[5], v[6], v[7]}
    };
}


//- Outward faces of a prism: (v0 v1 v2) counter-clockwise seen from the
//  side of (v3 v4 v5), which lie above them
Cell prismCell(const int v[6])
{
    return Cell
    {
        {v[0], v[2], v[1]}, {v[3], v[4], v[5]},
        {v[0], v[1], v[4], v[3]}, {v[1], v[2], v[5], v[4]},
        {v[2], v[0], v[3], v[5]}
    };
}


//- A structured block of n^3 cells on [0,1]^3: its points, and the
//  indices of the 8 corners of block cell (i, j, k)
struct Block
{
    int n;
    PointArray points;

    explicit Block(const int n_)
    :
        n(n_),
        points((n_ + 1)*(n_ + 1)*(n_ + 1), 3)
    {
        for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
        {
            points.row(id(i, j, k)) << double(i)/n, double(j)/n, double(k)/n;
        }
    }

    int id(const int i, const int j, const int k) const
    {
        return i + (n + 1)*(j + (n + 1)*k);
    }

    void corners(const int i, const int j, const int k, int v[8]) const
    {
        v[0] = id(i, j, k);         v[1] = id(i + 1, j, k);
        v[2] = id(i + 1, j + 1, k); v[3] = id(i, j + 1, k);
        v[4] = id(i, j, k + 1);     v[5] = id(i + 1, j, k + 1);
        v[6] = id(i + 1, j + 1, k + 1); v[7] = id(i, j + 1, k + 1);
    }

    //- Hexahedra
    std::vector<Cell> hexes() const
    {
        std::vector<Cell> cells;
        int v[8];
        for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            corners(i, j, k, v);
            cells.push_back(hexCell(v));
        }
        return cells;
    }

    //- Two prisms per hexahedron, split along the same diagonal everywhere
    std::vector<Cell> prisms() const
    {
        std::vector<Cell> cells;
        int v[8];
        for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            corners(i, j, k, v);
            const int p[6] = {v[0], v[1], v[2], v[4], v[5], v[6]};
            const int q[6] = {v[0], v[2], v[3], v[4], v[6], v[7]};
            cells.push_back(prismCell(p));
            cells.push_back(prismCell(q));
        }
        return cells;
    }

    //- Kuhn's six tetrahedra per hexahedron (conforming everywhere)
    std::vector<Cell> tets() const
    {
        std::vector<Cell> cells;
        int perm[3] = {0, 1, 2};
        for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            std::sort(perm, perm + 3);
            do
            {
                int x[3] = {i, j, k};
                int t[4];
                t[0] = id(x[0], x[1], x[2]);
                for (int s = 0; s < 3; ++s)
                {
                    ++x[perm[s]];
                    t[s + 1] = id(x[0], x[1], x[2]);
                }
                const double vol = KnuppMetrics::tetAlpha
                (
                    points.row(t[0]).transpose(), points.row(t[1]).transpose(),
                    points.row(t[2]).transpose(), points.row(t[3]).transpose()
                );
                if (vol < 0)
                {
                    std::swap(t[1], t[2]);
                }
                cells.push_back(tetCell(t[0], t[1], t[2], t[3]));
            } while (std::next_permutation(perm, perm + 3));
        }
        return cells;
    }
};


//- A one-cell-thick 2D mesh: a planar mesh of polygons (counter-clockwise
//  about +z) extruded from z = 0 to z = 1; the in-plane faces are the top
//  faces (z = 1)
struct Extruded
{
    PointArray points;
    std::vector<Cell> cells;
    std::vector<int> topFace;   // index in cells[c] of the in-plane face

    Extruded
    (
        const std::vector<std::pair<double, double>>& xy,
        const std::vector<std::vector<int>>& polygons
    )
    :
        points(2*xy.size(), 3)
    {
        const int n = static_cast<int>(xy.size());
        for (int i = 0; i < n; ++i)
        {
            points.row(i) << xy[i].first, xy[i].second, 0;
            points.row(n + i) << xy[i].first, xy[i].second, 1;
        }
        for (const std::vector<int>& p : polygons)
        {
            Cell c;
            const int m = static_cast<int>(p.size());
            Face bottom(p.rbegin(), p.rend());
            c.push_back(bottom);
            for (int i = 0; i < m; ++i)
            {
                const int a = p[i];
                const int b = p[(i + 1) % m];
                c.push_back(Face{a, b, n + b, n + a});
            }
            Face top;
            for (const int a : p)
            {
                top.push_back(n + a);
            }
            topFace.push_back(static_cast<int>(c.size()));
            c.push_back(top);
            cells.push_back(c);
        }
    }

    //- The connectivity with the in-plane faces set
    MeshConnectivity connectivity() const
    {
        MeshConnectivity m = connect(static_cast<int>(points.rows()), cells);
        // Find each top face among the mesh faces by its point set
        std::map<Face, int> index;
        for (int f = 0; f < m.nFaces(); ++f)
        {
            Face key(m.facePoints(f), m.facePoints(f) + m.faceSize(f));
            std::sort(key.begin(), key.end());
            index[key] = f;
        }
        std::vector<int> plane;
        for (std::size_t c = 0; c < cells.size(); ++c)
        {
            Face key(cells[c][topFace[c]]);
            std::sort(key.begin(), key.end());
            plane.push_back(index.at(key));
        }
        m.setPlaneFaces(plane);
        return m;
    }
};


//- A structured planar grid of n x n points on [0,1]^2, as quadrilaterals
//  or as triangles (each quadrilateral split along one diagonal)
Extruded grid2D(const int n, const bool triangles)
{
    std::vector<std::pair<double, double>> xy;
    for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
        xy.push_back(std::make_pair(double(i)/n, double(j)/n));
    }
    std::vector<std::vector<int>> polys;
    for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
        const int a = i + (n + 1)*j;
        const int b = a + 1;
        const int c = b + n + 1;
        const int d = a + n + 1;
        if (triangles)
        {
            polys.push_back({a, b, c});
            polys.push_back({a, c, d});
        }
        else
        {
            polys.push_back({a, b, c, d});
        }
    }
    return Extruded(xy, polys);
}


//- Move every interior point at random by up to h (in the xy plane only
//  when planar), boundary points stay
PointArray jitter
(
    const PointArray& p,
    const double h,
    const unsigned seed,
    const bool planar
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-h, h);
    PointArray q = p;
    for (int i = 0; i < p.rows(); ++i)
    {
        bool interior = true;
        for (int d = 0; d < (planar ? 2 : 3); ++d)
        {
            interior = interior && p(i, d) > 1e-9 && p(i, d) < 1 - 1e-9;
        }
        if (!interior)
        {
            continue;
        }
        const double dx = u(gen);
        const double dy = u(gen);
        const double dz = u(gen);
        q(i, 0) += dx;
        q(i, 1) += dy;
        if (!planar)
        {
            q(i, 2) += dz;
        }
    }
    return q;
}


//- The points after the rigid motion x -> R x + t
PointArray rigidlyMoved
(
    const PointArray& p,
    const Eigen::Matrix3d& R,
    const Vec3& t
)
{
    PointArray q(p.rows(), 3);
    for (int i = 0; i < p.rows(); ++i)
    {
        q.row(i) = (R*p.row(i).transpose() + t).transpose();
    }
    return q;
}


//- An arbitrary rotation: 1.1 rad about (1, -2, 0.5)
Eigen::Matrix3d someRotation()
{
    return Eigen::AngleAxisd(1.1, Vec3(1, -2, 0.5).normalized())
        .toRotationMatrix();
}


//- The unit equilateral tetrahedron
void equilateralTet(Vec3& a, Vec3& b, Vec3& c, Vec3& d)
{
    a << 0, 0, 0;
    b << 1, 0, 0;
    c << 0.5, std::sqrt(3.0)/2, 0;
    d << 0.5, std::sqrt(3.0)/6, std::sqrt(2.0/3.0);
}


//- A single tetrahedron cell with points 0..3 (positive when p is)
MeshConnectivity singleTet()
{
    return connect(4, std::vector<Cell>{tetCell(0, 1, 2, 3)});
}


//- OpenFOAM's face centre and area vector (primitiveMeshFaceCentresAndAreas)
//  written out: triangles fanned about the point average, centres weighted
//  by the triangles' area magnitudes
void foamFace(const PointArray& p, const Face& f, Vec3& centre, Vec3& area)
{
    const auto x = [&](const int i) -> Vec3 { return p.row(f[i]).transpose(); };
    const int n = static_cast<int>(f.size());
    Vec3 avg = Vec3::Zero();
    for (int i = 0; i < n; ++i)
    {
        avg += x(i);
    }
    avg /= n;
    Vec3 sumN = Vec3::Zero(), sumAc = Vec3::Zero();
    double sumA = 0;
    for (int i = 0; i < n; ++i)
    {
        const Vec3 t = (x((i + 1) % n) - x(i)).cross(avg - x(i));
        sumN += t;
        sumA += t.norm();
        sumAc += t.norm()*(x(i) + x((i + 1) % n) + avg);
    }
    centre = n == 3 ? avg : Vec3(sumAc/(3*sumA));
    area = 0.5*sumN;
}


//- OpenFOAM's cell centre and volume (primitiveMeshCellCentresAndVols) of a
//  cell given by outward faces
Vec3 foamCellCentre(const PointArray& p, const Cell& cell, double& volume)
{
    Vec3 cEst = Vec3::Zero();
    std::vector<Vec3> fc(cell.size()), fa(cell.size());
    for (std::size_t i = 0; i < cell.size(); ++i)
    {
        foamFace(p, cell[i], fc[i], fa[i]);
        cEst += fc[i];
    }
    cEst /= double(cell.size());
    double v3 = 0;
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < cell.size(); ++i)
    {
        const double pyr3 = fa[i].dot(fc[i] - cEst);
        v3 += pyr3;
        sum += pyr3*(0.75*fc[i] + 0.25*cEst);
    }
    volume = v3/3;
    return sum/v3;
}


//- Harmonic mean of the tetrahedron shapes of OpenFOAM's decomposition of
//  a cell: (cell centre, edge, face centre), written out.  A face with a
//  tetrahedron that is not positive: 0, or with warpedAsPiece one piece,
//  Knupp's formula on the means of its tetrahedra's det T and trace(T^T T)
double decompositionShape
(
    const PointArray& p,
    const Cell& cell,
    const bool warpedAsPiece = false
)
{
    const auto x = [&](const int i) -> Vec3 { return p.row(i).transpose(); };
    double volume;
    const Vec3 cc = foamCellCentre(p, cell, volume);
    double sumInverse = 0;
    int n = 0;
    for (const Face& f : cell)
    {
        Vec3 fc, fa;
        foamFace(p, f, fc, fa);
        const int m = static_cast<int>(f.size());
        std::vector<double> shapes;
        double sumDet = 0, sumTrace = 0;
        for (int i = 0; i < m; ++i)
        {
            const Vec3 a = x(f[i]), b = x(f[(i + 1) % m]);
            shapes.push_back(KnuppMetrics::tetShape(cc, a, b, fc));
            // T = A W^-1: det T = det A / det W, det W = 1/sqrt(2);
            // trace(T^T T) = |A W^-1|^2
            Eigen::Matrix3d A;
            A << a - cc, b - cc, fc - cc;
            const Eigen::Matrix3d W = KnuppMetrics::equilateralTetJacobian();
            sumDet += A.determinant()*std::sqrt(2.0);
            sumTrace += (A*W.inverse()).squaredNorm();
        }
        const bool allPositive =
            *std::min_element(shapes.begin(), shapes.end()) > 0;
        if (!allPositive && !warpedAsPiece)
        {
            return 0;
        }
        if (allPositive)
        {
            for (const double s : shapes)
            {
                sumInverse += 1/s;
                ++n;
            }
        }
        else
        {
            const double d = sumDet/m, t = sumTrace/m;
            sumInverse += t/(3*std::cbrt(d*d));
            ++n;
        }
    }
    return n/sumInverse;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Triangles * * * * * * * * * * * * * * * //

TEST(QualityTriangle, EquilateralIsOne)
{
    // Side 1: alpha = sqrt(3)/2, lambda11 = lambda22 = 1, lambda12 = 1/2,
    // f = sqrt(3) (sqrt(3)/2) / (1 + 1 - 1/2) = (3/2)/(3/2) = 1
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0)/2, 0);
    const Vec3 z(0, 0, 1);
    EXPECT_NEAR(KnuppMetrics::triangleShape(a, b, c, z), 1, tol);

    // Any size, any place, any orientation in space
    const Eigen::Matrix3d R = someRotation();
    const Vec3 t(3, -1, 2);
    EXPECT_NEAR
    (
        KnuppMetrics::triangleShape(R*(7*a) + t, R*(7*b) + t, R*(7*c) + t, R*z),
        1, tol
    );
}


TEST(QualityTriangle, RightIsoscelesByHand)
{
    // Legs 1, right angle at a = (0,0): the Jacobian at a is A = [b-a, c-a]
    // = I, so lambda11 = 1, lambda22 = 1, lambda12 = 0, alpha = det A = 1:
    //     f_shape = sqrt(3)*1 / (1 + 1 - 0) = sqrt(3)/2 = 0.8660254037844386
    // At b = (1,0), with the same orientation (b, c, a): u = c-b = (-1,1),
    // v = a-b = (-1,0): lambda11 = 2, lambda22 = 1, lambda12 = 1, alpha = 1:
    //     f_shape = sqrt(3) / (2 + 1 - 1) = sqrt(3)/2 again.
    const double expected = 0.8660254037844386;
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), z(0, 0, 1);
    EXPECT_NEAR(KnuppMetrics::triangleShape(a, b, c, z), expected, tol);
    EXPECT_NEAR(KnuppMetrics::triangleShape(b, c, a, z), expected, tol);
    EXPECT_NEAR(KnuppMetrics::triangleShape(c, a, b, z), expected, tol);
}


TEST(QualityTriangle, DegenerateAndInvertedAreZero)
{
    const Vec3 z(0, 0, 1);
    // Three points on a line
    EXPECT_EQ
    (
        KnuppMetrics::triangleShape(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), z),
        0
    );
    // A point twice
    EXPECT_EQ
    (
        KnuppMetrics::triangleShape(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), z),
        0
    );
    // Clockwise about the normal: turned over
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0)/2, 0);
    EXPECT_EQ(KnuppMetrics::triangleShape(a, c, b, z), 0);
    EXPECT_NEAR(KnuppMetrics::triangleShape(a, c, b, -z), 1, tol);
    EXPECT_LT(KnuppMetrics::triangleAlpha(a, c, b, z), 0);
}


// * * * * * * * * * * * * * * * * Tetrahedra  * * * * * * * * * * * * * * //

TEST(QualityTet, EquilateralIsOne)
{
    Vec3 a, b, c, d;
    equilateralTet(a, b, c, d);
    EXPECT_NEAR(KnuppMetrics::tetShape(a, b, c, d), 1, tol);

    // Every corner, any size, place and orientation
    const Eigen::Matrix3d R = someRotation();
    const Vec3 t(-2, 5, 1);
    const Vec3 A = R*(0.1*a) + t, B = R*(0.1*b) + t;
    const Vec3 C = R*(0.1*c) + t, D = R*(0.1*d) + t;
    EXPECT_NEAR(KnuppMetrics::tetShape(A, B, C, D), 1, tol);
    EXPECT_NEAR(KnuppMetrics::tetShape(B, A, D, C), 1, tol);
    EXPECT_NEAR(KnuppMetrics::tetShape(C, D, A, B), 1, tol);
}


TEST(QualityTet, RightCornerTetByHand)
{
    // (0, e_x, e_y, e_z): A = I, W^-1 from W = [[1, 1/2, 1/2],
    // [0, sqrt3/2, sqrt3/6], [0, 0, sqrt(2/3)]]: det T = 1/det W = sqrt 2,
    // trace(T^T T) = |W^-1|_F^2 = trace((W^T W)^-1), W^T W = (I + 1 1^T)/2,
    // whose inverse is 2 (I - 1 1^T / 4): trace = 2 (3 - 3/4) = 9/2, so
    //     f_shape = 3 (sqrt 2)^(2/3) / (9/2) = (2/3) 2^(1/3) = 0.8399473665965821
    const double expected = 2.0/3.0*std::cbrt(2.0);
    EXPECT_NEAR(expected, 0.8399473665965821, tol);
    EXPECT_NEAR
    (
        KnuppMetrics::tetShape
        (
            Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)
        ),
        expected, tol
    );
}


TEST(QualityTet, DegenerateAndInvertedAreZero)
{
    Vec3 a, b, c, d;
    equilateralTet(a, b, c, d);
    // Flat: d in the plane of a, b, c
    EXPECT_EQ(KnuppMetrics::tetShape(a, b, c, Vec3(0.3, 0.2, 0)), 0);
    // Inverted: two points swapped, or d mirrored through abc
    EXPECT_EQ(KnuppMetrics::tetShape(a, c, b, d), 0);
    EXPECT_EQ(KnuppMetrics::tetShape(a, b, c, Vec3(d.x(), d.y(), -d.z())), 0);
    EXPECT_LT(KnuppMetrics::tetAlpha(a, c, b, d), 0);
}


TEST(QualityTet, CornerMetricWithTriangleTargetIsTheTetFormula)
{
    // The generic corner metric with three 60-degree faces must be the
    // tetrahedron formula, at any corner
    KnuppMetrics::CornerTarget t;
    const double b60 = KnuppMetrics::regularPolygonAngle(3);
    ASSERT_TRUE(KnuppMetrics::cornerTarget(b60, b60, b60, t));
    EXPECT_NEAR(t.detW, KnuppMetrics::equilateralTetJacobian().determinant(), tol);

    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int n = 0; n < 200; ++n)
    {
        Vec3 p[4];
        for (Vec3& x : p)
        {
            x << u(gen), u(gen), u(gen);
        }
        if (KnuppMetrics::tetAlpha(p[0], p[1], p[2], p[3]) < 0)
        {
            std::swap(p[1], p[2]);
        }
        const double f = KnuppMetrics::tetShape(p[0], p[1], p[2], p[3]);
        // Corners in even permutations keep the orientation
        const int corner[4][4] = {{0,1,2,3}, {1,0,3,2}, {2,3,0,1}, {3,2,1,0}};
        for (const auto& k : corner)
        {
            const Vec3& v = p[k[0]];
            EXPECT_NEAR
            (
                KnuppMetrics::cornerShape3D
                (
                    p[k[1]] - v, p[k[2]] - v, p[k[3]] - v, t
                ),
                f, 1e-10
            );
            EXPECT_NEAR
            (
                KnuppMetrics::tetShape(v, p[k[1]], p[k[2]], p[k[3]]), f, 1e-10
            );
        }
    }
}


// * * * * * * * * * * * * * * * * * Size  * * * * * * * * * * * * * * * * //

TEST(QualitySize, DoubleOrHalfIsOneHalf)
{
    EXPECT_NEAR(KnuppMetrics::relativeSize(2, 1), 0.5, tol);
    EXPECT_NEAR(KnuppMetrics::relativeSize(0.5, 1), 0.5, tol);
    EXPECT_NEAR(KnuppMetrics::relativeSize(3, 3), 1, tol);
    EXPECT_EQ(KnuppMetrics::relativeSize(0, 1), 0);
    EXPECT_EQ(KnuppMetrics::relativeSize(-1, 1), 0);
    EXPECT_EQ(KnuppMetrics::relativeSize(1, 0), 0);
}


TEST(QualitySize, DoubledTetVolumeAndTriangleArea)
{
    // A tetrahedron scaled by 2^(1/3): twice the volume, same shape
    Vec3 a, b, c, d;
    equilateralTet(a, b, c, d);
    PointArray ref(4, 3);
    ref << a.transpose(), b.transpose(), c.transpose(), d.transpose();
    const MeshQuality q(singleTet(), ref);
    MeshQuality::Values v;
    q.evaluate(std::cbrt(2.0)*ref, v);
    EXPECT_NEAR(v.measure[0], 2*q.referenceMeasures()[0], tol);
    EXPECT_NEAR(v.size[0], 0.5, tol);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.sizeShape[0], 0.5, tol);

    // A 2D triangle cell scaled in its plane by sqrt 2: twice the area
    const Extruded tri
    (
        {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0)/2}}, {{0, 1, 2}}
    );
    const MeshQuality q2(tri.connectivity(), tri.points);
    PointArray p = tri.points;
    p.col(0) *= std::sqrt(2.0);
    p.col(1) *= std::sqrt(2.0);
    q2.evaluate(p, v);
    EXPECT_EQ(q2.kind(0), MeshQuality::triangle2D);
    EXPECT_NEAR(v.size[0], 0.5, tol);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.sizeShape[0], 0.5, tol);
}


// * * * * * * * * * * * * * * * Other cells * * * * * * * * * * * * * * * //

TEST(QualityCells, IdealCellsAreOne)
{
    // Unit cube: Knupp's hexahedron shape, every corner A = I
    const Block cube(1);
    const MeshQuality hex(connect(8, cube.hexes()), cube.points);
    MeshQuality::Values v;
    hex.evaluate(cube.points, v);
    EXPECT_EQ(hex.kind(0), MeshQuality::cornerCell);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.measure[0], 1, tol);

    // Prism with equilateral ends of side 1 and height 1
    PointArray p(6, 3);
    const double h = std::sqrt(3.0)/2;
    p << 0, 0, 0,  1, 0, 0,  0.5, h, 0,  0, 0, 1,  1, 0, 1,  0.5, h, 1;
    const int pv[6] = {0, 1, 2, 3, 4, 5};
    const MeshQuality prism(connect(6, {prismCell(pv)}), p);
    prism.evaluate(p, v);
    EXPECT_EQ(prism.kind(0), MeshQuality::cornerCell);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.measure[0], h/2, tol);

    // 2D: a square, an equilateral triangle, a regular hexagon
    const Extruded sq({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2, 3}});
    const MeshQuality q4(sq.connectivity(), sq.points);
    q4.evaluate(sq.points, v);
    EXPECT_EQ(q4.kind(0), MeshQuality::quadrilateral2D);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.measure[0], 1, tol);

    std::vector<std::pair<double, double>> hexagon;
    for (int i = 0; i < 6; ++i)
    {
        hexagon.push_back({std::cos(i*std::acos(-1.0)/3), std::sin(i*std::acos(-1.0)/3)});
    }
    const Extruded hx(hexagon, {{0, 1, 2, 3, 4, 5}});
    const MeshQuality q6(hx.connectivity(), hx.points);
    q6.evaluate(hx.points, v);
    EXPECT_EQ(q6.kind(0), MeshQuality::polygon2D);
    EXPECT_NEAR(v.shape[0], 1, tol);
    EXPECT_NEAR(v.measure[0], 3*std::sqrt(3.0)/2, tol);
}


TEST(QualityCells, BoxesByHand)
{
    // Rectangle 2 x 1: at every corner the edges are 2 and 1 at 90 deg,
    // f_k = 2 sin(90) alpha / (l11 + l22) = 2*2 / (4 + 1) = 0.8
    const Extruded rect({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {{0, 1, 2, 3}});
    const MeshQuality q4(rect.connectivity(), rect.points);
    MeshQuality::Values v;
    q4.evaluate(rect.points, v);
    EXPECT_NEAR(v.shape[0], 0.8, tol);

    // Box 2 x 1 x 1: every corner A ~ diag(2, 1, 1), det 2, |A|^2 = 6,
    // f_k = 3 2^(2/3) / 6 = 2^(2/3)/2 = 0.7937005259840998
    const Block cube(1);
    PointArray p = cube.points;
    p.col(0) *= 2;
    const MeshQuality hex(connect(8, cube.hexes()), p);
    hex.evaluate(p, v);
    EXPECT_NEAR(v.shape[0], 0.7937005259840998, tol);
    EXPECT_NEAR(v.measure[0], 2, tol);
}


TEST(QualityCells, PyramidsUseTheirBaseCorners)
{
    // Six pyramids with their apex at the centre of the unit cube.  The
    // apex has four faces, so no corner of its own; the four base corners
    // are alike: edges e_a, e_b along the base, e_c = (1/2, 1/2, 1/2) to
    // the apex.  lambda = A^T A = [[1, 0, 1/2], [0, 1, 1/2], [1/2, 1/2, 3/4]],
    // det A = 1/2.  Target: 90 degrees between e_a and e_b (the square),
    // 60 degrees between each and e_c (triangles):
    // G = [[1, 0, 1/2], [0, 1, 1/2], [1/2, 1/2, 1]], det G = 1/2,
    // G^-1 = [[3/2, 1/2, -1], [1/2, 3/2, -1], [-1, -1, 2]],
    // trace(lambda G^-1) = 3/2 + 3/2 + 3/2 - 1 - 1 = 5/2,
    // det T = det A / sqrt(det G) = 2^(-1/2), det T^(2/3) = 2^(-1/3):
    //     f_shape = 3 2^(-1/3) / (5/2) = (6/5) 2^(-1/3) = 0.9524406311809...
    const Block cube(1);
    PointArray p(9, 3);
    p.topRows(8) = cube.points;
    p.row(8) << 0.5, 0.5, 0.5;
    int v8[8];
    cube.corners(0, 0, 0, v8);
    std::vector<Cell> pyramids;
    for (const Face& base : hexCell(v8))
    {
        Cell c{base};
        for (std::size_t i = 0; i < base.size(); ++i)
        {
            c.push_back({base[(i + 1) % base.size()], base[i], 8});
        }
        pyramids.push_back(c);
    }
    const MeshQuality q(connect(9, pyramids), p);
    MeshQuality::Values v;
    q.evaluate(p, v);
    for (int c = 0; c < 6; ++c)
    {
        EXPECT_EQ(q.kind(c), MeshQuality::cornerCell);
        EXPECT_NEAR(v.measure[c], 1.0/6, tol);
        EXPECT_NEAR(v.shape[c], 1.2/std::cbrt(2.0), 1e-12);
    }

    // The apex pushed through the base of the bottom pyramid (cell 4,
    // the base z = 0): it is inverted
    PointArray down = p;
    down.row(8) << 0.5, 0.5, -0.3;
    q.evaluate(down, v);
    EXPECT_EQ(v.inverted[4], 1);

    // The square pyramid with all edges equal: 1
    PointArray r(5, 3);
    r << 0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0,  0.5, 0.5, 1/std::sqrt(2.0);
    const Cell regular{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const MeshQuality qr(connect(5, {regular}), r);
    qr.evaluate(r, v);
    EXPECT_NEAR(v.shape[0], 1, tol);
}


TEST(QualityCells, SplitFaceHexIsDecomposed)
{
    // A cube whose top face is split into four (the cell next to a refined
    // one): pentagons on the sides, so the cell is cut into tetrahedra
    // (OpenFOAM's cell centre, face edge, OpenFOAM's face centre).  Checked
    // against that decomposition written out here, on the cell's points
    // moved at random.
    const Block cube(1);
    PointArray p(13, 3);
    p.topRows(8) = cube.points;
    // top edge midpoints 8..11 (y=0, x=1, y=1, x=0) and face centre 12
    p.row(8) << 0.5, 0, 1;
    p.row(9) << 1, 0.5, 1;
    p.row(10) << 0.5, 1, 1;
    p.row(11) << 0, 0.5, 1;
    p.row(12) << 0.5, 0.5, 1;
    int v[8];
    cube.corners(0, 0, 0, v);
    const Cell cell
    {
        {v[0], v[3], v[2], v[1]},                 // bottom
        {v[0], v[4], 11, v[7], v[3]},             // x = 0
        {v[1], v[2], v[6], 9, v[5]},              // x = 1
        {v[0], v[1], v[5], 8, v[4]},              // y = 0
        {v[3], v[7], 10, v[6], v[2]},             // y = 1
        {v[4], 8, 12, 11}, {8, v[5], 9, 12},      // top, split
        {12, 9, v[6], 10}, {11, 12, 10, v[7]}
    };
    const MeshQuality q(connect(13, {cell}), p);
    EXPECT_EQ(q.kind(0), MeshQuality::decomposedCell);
    EXPECT_NEAR(q.referenceMeasures()[0], 1, tol);

    std::mt19937 gen(4);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    PointArray moved = p;
    for (int i = 0; i < moved.rows(); ++i)
    {
        moved.row(i) += Eigen::RowVector3d(u(gen), u(gen), u(gen));
    }
    MeshQuality::Values values;
    q.evaluate(moved, values);

    // Every tetrahedron positive (decompositionShape is 0 otherwise)
    const double expected = decompositionShape(moved, cell);
    ASSERT_GT(expected, 0);
    double volume;
    foamCellCentre(moved, cell, volume);
    EXPECT_NEAR(values.shape[0], expected, 1e-12);
    EXPECT_NEAR(values.measure[0], volume, 1e-12);
    EXPECT_EQ(values.nInverted, 0);
    EXPECT_EQ(values.nInvalid, 0);

    // Unmoved: the decomposition of a cube is not 1 (see MeshQuality.H)
    q.evaluate(p, values);
    EXPECT_NEAR(values.shape[0], decompositionShape(p, cell), 1e-12);
    EXPECT_LT(values.shape[0], 0.9);
    EXPECT_GT(values.shape[0], 0.7);
}


TEST(QualityCells, VolumesOfAJitteredBlockAddUp)
{
    // Interior points moved, boundary kept: the volumes sum to 1 for every
    // kind of cell (checks orientations and the pyramid volumes)
    const Block b(3);
    const PointArray p = jitter(b.points, 0.08, 11, false);
    for (const std::vector<Cell>& cells : {b.hexes(), b.prisms(), b.tets()})
    {
        const MeshQuality q(connect(int(p.rows()), cells), b.points);
        MeshQuality::Values v;
        q.evaluate(p, v);
        double sum = 0;
        for (const double m : v.measure)
        {
            sum += m;
            EXPECT_GT(m, 0);
        }
        EXPECT_NEAR(sum, 1, 1e-12);
        EXPECT_EQ(v.nInverted, 0);
        EXPECT_EQ(v.nWrongPyramids, 0);
        EXPECT_EQ(v.nInvalid, 0);
    }
}


// * * * * * * * * * * * * Degenerate and inverted cells * * * * * * * * * * //

TEST(QualityInverted, InvertedCellsGetZeroAndAreCounted)
{
    // A tetrahedron mirrored, or flattened
    Vec3 a, b, c, d;
    equilateralTet(a, b, c, d);
    PointArray ref(4, 3);
    ref << a.transpose(), b.transpose(), c.transpose(), d.transpose();
    const MeshQuality q(singleTet(), ref);
    MeshQuality::Values v;

    PointArray mirrored = ref;
    mirrored.col(2) *= -1;
    q.evaluate(mirrored, v);
    EXPECT_EQ(v.nInverted, 1);
    EXPECT_EQ(v.inverted[0], 1);
    EXPECT_EQ(v.size[0], 0);
    EXPECT_EQ(v.shape[0], 0);
    EXPECT_EQ(v.sizeShape[0], 0);

    PointArray flat = ref;
    flat(3, 2) = 0;
    q.evaluate(flat, v);
    EXPECT_EQ(v.nInverted, 1);
    EXPECT_EQ(v.sizeShape[0], 0);

    // A hexahedron block with one interior point pushed through the far
    // side of its cells: those cells have negative volumes
    const Block blk(2);
    const MeshQuality hq(connect(int(blk.points.rows()), blk.hexes()), blk.points);
    PointArray p = blk.points;
    p.row(blk.id(1, 1, 1)) << 0.5, 0.5, 3.0;
    hq.evaluate(p, v);
    EXPECT_GT(v.nInverted, 0);
    for (int cell = 0; cell < hq.nCells(); ++cell)
    {
        EXPECT_EQ(v.inverted[cell] != 0, !(v.measure[cell] > 0));
        if (v.inverted[cell])
        {
            EXPECT_EQ(v.sizeShape[cell], 0);
        }
    }
}


TEST(QualityInverted, TurnedOver2DMeshIsInverted)
{
    // Mirroring a 2D mesh in its plane turns every in-plane face over
    const Extruded tris = grid2D(3, true);
    const MeshQuality q(tris.connectivity(), tris.points);
    PointArray p = tris.points;
    p.col(0) *= -1;
    MeshQuality::Values v;
    q.evaluate(p, v);
    EXPECT_EQ(v.nInverted, q.nCells());
    for (int c = 0; c < q.nCells(); ++c)
    {
        EXPECT_EQ(v.sizeShape[c], 0);
    }

    // Quadrilaterals turned over: the centre point moved far beyond the
    // right-hand side (x = 2.5): the cells there have negative areas
    const Extruded quads = grid2D(2, false);
    const MeshQuality q4(quads.connectivity(), quads.points);
    PointArray r = quads.points;
    const int centre = 4;            // (0.5, 0.5), at z = 0 and z = 1
    r.row(centre) << 2.5, 0.5, 0;
    r.row(centre + 9) << 2.5, 0.5, 1;
    q4.evaluate(r, v);
    EXPECT_GT(v.nInverted, 0);
}


TEST(QualityInverted, ConcaveQuadIsValidAndGetsTheFanShape)
{
    // An arrowhead quadrilateral: positive area, and its centre (the
    // centroid (5/6, 1): all fan triangles of the face are positive, so
    // OpenFOAM's centres are exact) is inside, in front of every side face:
    // valid for OpenFOAM.  Knupp's quadrilateral shape is 0 at the reflex
    // corner; the cell gets the triangles fanned about its centre instead
    const Extruded arrow
    (
        {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}, {{0, 1, 2, 3}}
    );
    const MeshQuality q(arrow.connectivity(), arrow.points);
    MeshQuality::Values v;
    q.evaluate(arrow.points, v);
    EXPECT_EQ(v.nInverted, 0);
    EXPECT_EQ(v.nWrongPyramids, 0);
    EXPECT_EQ(v.nInvalid, 0);
    EXPECT_NEAR(v.measure[0], 1.5, tol);

    // The reflex corner (0.5, 1): edges to (0, 0) and (0, 2), clockwise
    EXPECT_EQ
    (
        KnuppMetrics::cornerShape2D
        (
            Vec3(-0.5, -1, 0), Vec3(-0.5, 1, 0), Vec3(0, 0, 1), std::acos(0.0)
        ),
        0
    );

    // Shoelace centroid: 2A = 0 + 4 - 1 + 0 = 3,
    // x = (2*4 + 0.5*(-1))/(3*3) = 5/6, y = (3*4 + 3*(-1))/9 = 1
    const Vec3 c(5.0/6, 1, 0);
    const double xy[4][2] = {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}};
    double sumInverse = 0;
    for (int i = 0; i < 4; ++i)
    {
        const Vec3 a(xy[i][0], xy[i][1], 0);
        const Vec3 b(xy[(i + 1) % 4][0], xy[(i + 1) % 4][1], 0);
        sumInverse += 1/KnuppMetrics::triangleShape(c, a, b, Vec3(0, 0, 1));
    }
    EXPECT_GT(v.shape[0], 0);
    EXPECT_NEAR(v.shape[0], 4/sumInverse, 1e-12);
    EXPECT_NEAR(v.sizeShape[0], v.shape[0], 1e-12);     // f_size 1
}


// * * * * * * * * * * * * OpenFOAM's validity criterion  * * * * * * * * * //

TEST(QualityValidity, FacePyramidWrongWhileVolumeIsPositive)
{
    // A dart: (0, 0), (2, 1), (0, 2) and the notch point (1.6, 1), extruded
    // to z = 1.  Area: 2A = 0 + 4 - 3.2 + 0 = 0.8, positive.  Its centroid
    // ((2*4 + 1.6*(-3.2))/2.4, (3*4 + 3*(-3.2))/2.4) = (1.2, 1) lies in the
    // notch (the cell spans x in [1.6, 2] at y = 1), so does OpenFOAM's
    // cell centre (x about 1.1; its face centres weight the fan triangles
    // by their area magnitudes): it is behind the two side faces at the
    // notch, whose pyramids are negative.  checkMesh: a positive volume,
    // "Error in face pyramids: 2 faces are incorrectly oriented".
    const Extruded dart
    (
        {{0, 0}, {2, 1}, {0, 2}, {1.6, 1}}, {{0, 1, 2, 3}}
    );

    // As a 2D cell (in-plane face) and as a 3D hexahedron
    const MeshQuality q2(dart.connectivity(), dart.points);
    const MeshQuality q3(connect(8, dart.cells), dart.points);
    EXPECT_EQ(q2.kind(0), MeshQuality::quadrilateral2D);
    EXPECT_EQ(q3.kind(0), MeshQuality::cornerCell);

    double volume;
    const Vec3 cc = foamCellCentre(dart.points, dart.cells[0], volume);
    EXPECT_NEAR(volume, 0.4, tol);
    EXPECT_LT(cc.x(), 1.6);
    EXPECT_GT(cc.x(), 0.9);

    for (const MeshQuality* q : {&q2, &q3})
    {
        MeshQuality::Values v;
        q->evaluate(dart.points, v);
        EXPECT_NEAR(v.measure[0], 0.4, tol);
        EXPECT_EQ(v.inverted[0], 0);
        EXPECT_EQ(v.nInverted, 0);
        EXPECT_EQ(v.wrongPyramids[0], 2);
        EXPECT_EQ(v.nWrongPyramids, 2);
        EXPECT_EQ(v.nWrongPyramidCells, 1);
        EXPECT_EQ(v.invalid[0], 1);
        EXPECT_EQ(v.nInvalid, 1);
        EXPECT_EQ(v.shape[0], 0);
        EXPECT_EQ(v.sizeShape[0], 0);
        EXPECT_NEAR(v.size[0], 1, tol);          // against itself

        const QualityStatistics s(v);
        EXPECT_EQ(s.nInverted(), 0);
        EXPECT_EQ(s.nWrongPyramids(), 2);
        EXPECT_EQ(s.nWrongPyramidCells(), 1);
        EXPECT_EQ(s.nInvalid(), 1);
    }

    // The same dart with a shallower notch (0.7, 1): 2A = 4 - 1.4 = 2.6,
    // the centroid ((8 + 0.7*(-1.4))/7.8, (12 - 4.2)/7.8) = (0.9, 1) is
    // inside, behind no face: valid
    const Extruded shallow
    (
        {{0, 0}, {2, 1}, {0, 2}, {0.7, 1}}, {{0, 1, 2, 3}}
    );
    const MeshQuality qs(connect(8, shallow.cells), shallow.points);
    MeshQuality::Values vs;
    qs.evaluate(shallow.points, vs);
    EXPECT_EQ(vs.nWrongPyramids, 0);
    EXPECT_EQ(vs.nInvalid, 0);
    EXPECT_GT(vs.shape[0], 0);
}


TEST(QualityValidity, OwnerAndNeighbourSidesAreChecked)
{
    // The dart of FacePyramidWrongWhileVolumeIsPositive with the triangle
    // (0, 0), (1.6, 1), (0, 2) filling its notch: the two notch faces are
    // internal, the dart's centre lies inside the triangle's cell.  The
    // dart's pyramids on them are wrong, the triangle's right: 2 wrong
    // pyramids whether the dart owns those faces (listed first) or is
    // their neighbour (listed second).
    const std::vector<std::pair<double, double>> xy
        {{0, 0}, {2, 1}, {0, 2}, {1.6, 1}};
    for (const bool dartFirst : {true, false})
    {
        const std::vector<std::vector<int>> polygons =
            dartFirst
          ? std::vector<std::vector<int>>{{0, 1, 2, 3}, {0, 3, 2}}
          : std::vector<std::vector<int>>{{0, 3, 2}, {0, 1, 2, 3}};
        const int dart = dartFirst ? 0 : 1;
        const Extruded m(xy, polygons);
        const MeshConnectivity conn = connect(8, m.cells);
        EXPECT_EQ(conn.nInternalFaces(), 2);
        const MeshQuality q(conn, m.points);
        MeshQuality::Values v;
        q.evaluate(m.points, v);
        EXPECT_EQ(v.nInverted, 0);
        EXPECT_EQ(v.wrongPyramids[dart], 2) << "dart first " << dartFirst;
        EXPECT_EQ(v.wrongPyramids[1 - dart], 0) << "dart first " << dartFirst;
        EXPECT_EQ(v.nWrongPyramids, 2);
        EXPECT_EQ(v.nInvalid, 1);
        EXPECT_GT(v.shape[1 - dart], 0);
    }
}


TEST(QualityValidity, ValidHexahedraWithNonPositiveCornerJacobianArePositive)
{
    // 1. The arrowhead of ConcaveQuadIsValidAndGetsTheFanShape as a 3D
    //    hexahedron: the corner Jacobians at the reflex corner (0.5, 1, 0)
    //    and (0.5, 1, 1) are negative, the cell is valid.
    {
        const Extruded arrow
        (
            {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}, {{0, 1, 2, 3}}
        );
        const MeshQuality q(connect(8, arrow.cells), arrow.points);
        EXPECT_EQ(q.kind(0), MeshQuality::cornerCell);
        // The bottom reflex corner: edges to (0, 0, 0), (0, 2, 0) and up
        EXPECT_LT
        (
            KnuppMetrics::tetAlpha
            (
                Vec3(0.5, 1, 0), Vec3(0, 0, 0), Vec3(0, 2, 0), Vec3(0.5, 1, 1)
            )
          * KnuppMetrics::tetAlpha
            (
                Vec3(0.5, 1, 0), Vec3(0, 2, 0), Vec3(0, 0, 0), Vec3(0.5, 1, 1)
            ),
            1e-300      // one orientation or the other: not both positive
        );
        MeshQuality::Values v;
        q.evaluate(arrow.points, v);
        EXPECT_EQ(v.nInvalid, 0);
        EXPECT_GT(v.shape[0], 0.1);
        EXPECT_NEAR
        (
            v.shape[0], decompositionShape(arrow.points, arrow.cells[0]), 1e-12
        );
    }

    // 2. A snapped unit cube: its corner (1, 1, 1) moved onto the plane of
    //    its three neighbours (x + y + z = 2: a flat corner, Jacobian 0) and
    //    beyond it (a concave corner, Jacobian negative), as snapping onto
    //    a flat or curved surface leaves cells (0.666666666667: flat up to
    //    a rounding, det A = 1e-12, still flat).  Valid for OpenFOAM.
    const Block cube(1);
    int c8[8];
    cube.corners(0, 0, 0, c8);
    const int corner = c8[6];
    ASSERT_NEAR((cube.points.row(corner) - Eigen::RowVector3d(1, 1, 1)).norm(), 0, tol);
    const MeshQuality q(connect(8, cube.hexes()), cube.points);
    for (const double t : {2.0/3, 0.666666666667, 0.6, 0.5})
    {
        PointArray p = cube.points;
        p.row(corner) << t, t, t;
        const Vec3 v6(t, t, t);
        const double detA = KnuppMetrics::tetAlpha
        (
            v6,
            p.row(c8[7]).transpose(),       // (0, 1, 1)
            p.row(c8[5]).transpose(),       // (1, 0, 1)
            p.row(c8[2]).transpose()        // (1, 1, 0)
        );
        // det of the edges (t-1)(1, 1, 1) + unit vectors: 3t - 2 (up to
        // the orientation): 0 at t = 2/3, negative beyond
        EXPECT_NEAR(std::abs(detA), std::abs(3*t - 2), 1e-12);

        MeshQuality::Values v;
        q.evaluate(p, v);
        EXPECT_EQ(v.nInvalid, 0) << "t = " << t;
        EXPECT_GT(v.measure[0], 0);
        EXPECT_GT(v.shape[0], 0.1) << "t = " << t;
        EXPECT_NEAR(v.shape[0], decompositionShape(p, cube.hexes()[0]), 1e-12);

        // As the reference mesh: a positive shape from the start
        const MeshQuality qr(connect(8, cube.hexes()), p);
        qr.evaluate(p, v);
        EXPECT_GT(v.shape[0], 0.1);
        EXPECT_NEAR(v.sizeShape[0], v.shape[0], 1e-12);
    }
}


TEST(QualityValidity, WarpedFaceIsOnePiece)
{
    // A valid cell whose decomposition has tetrahedra that are not
    // positive: a unit square base at z = 0, its top points at heights
    // 0.5, 0.25, 0.35 and -0.1 (a strongly twisted top face, one corner
    // below the base's plane; found by a search over heights).  Volume
    // 0.25, every face pyramid positive (the smallest 0.024): valid.  Two
    // tetrahedra of one face are not positive, so the face counts as one
    // piece, and the shape is positive.
    const Block cube(1);
    int c8[8];
    cube.corners(0, 0, 0, c8);
    PointArray p = cube.points;
    p(c8[4], 2) = 0.5;              // (0, 0)
    p(c8[5], 2) = 0.25;             // (1, 0)
    p(c8[6], 2) = 0.35;             // (1, 1)
    p(c8[7], 2) = -0.1;             // (0, 1)
    const Cell hex = cube.hexes()[0];
    const MeshQuality q(connect(8, {hex}), cube.points);
    MeshQuality::Values v;
    q.evaluate(p, v);
    EXPECT_NEAR(v.measure[0], 0.25, 1e-12);
    EXPECT_EQ(v.nInvalid, 0);
    EXPECT_EQ(decompositionShape(p, hex), 0);   // a tetrahedron is not positive
    const double expected = decompositionShape(p, hex, true);
    EXPECT_GT(expected, 0);
    EXPECT_GT(v.shape[0], 0);
    EXPECT_NEAR(v.shape[0], expected, 1e-12);
}


// * * * * * * * * * * * * * * Rigid motions * * * * * * * * * * * * * * * //

namespace
{

//- f_size, f_shape, f_ss of the deformed mesh equal those of its rigid
//  rotation + translation, cell by cell
void expectRigidInvariance
(
    const MeshConnectivity& conn,
    const PointArray& reference,
    const PointArray& deformed
)
{
    const MeshQuality q(conn, reference);
    MeshQuality::Values v0, v1;
    q.evaluate(deformed, v0);
    q.evaluate(rigidlyMoved(deformed, someRotation(), Vec3(4, -3, 2)), v1);

    ASSERT_EQ(v0.sizeShape.size(), v1.sizeShape.size());
    double minShape = 1;
    for (std::size_t c = 0; c < v0.sizeShape.size(); ++c)
    {
        EXPECT_NEAR(v0.sizeShape[c], v1.sizeShape[c], 1e-12) << "cell " << c;
        EXPECT_NEAR(v0.shape[c], v1.shape[c], 1e-12) << "cell " << c;
        EXPECT_NEAR(v0.size[c], v1.size[c], 1e-12) << "cell " << c;
        minShape = std::min(minShape, v0.shape[c]);
    }
    EXPECT_EQ(v0.nInverted, v1.nInverted);
    // The deformation did something
    EXPECT_LT(minShape, 0.99);
}

} // End anonymous namespace


TEST(QualityRigid, RotationLeavesEveryCellUnchanged3D)
{
    const Block b(3);
    const PointArray p = jitter(b.points, 0.1, 5, false);
    const int n = static_cast<int>(b.points.rows());
    expectRigidInvariance(connect(n, b.hexes()), b.points, p);
    expectRigidInvariance(connect(n, b.prisms()), b.points, p);
    expectRigidInvariance(connect(n, b.tets()), b.points, p);
}


TEST(QualityRigid, RotationLeavesEveryCellUnchanged2D)
{
    for (const bool triangles : {true, false})
    {
        const Extruded m = grid2D(4, triangles);
        PointArray p = jitter(m.points.topRows(m.points.rows()/2), 0.08, 3, true);
        PointArray full = m.points;
        const int half = static_cast<int>(p.rows());
        full.topRows(half) = p;
        full.bottomRows(half) = p;
        full.bottomRows(half).col(2).setOnes();
        expectRigidInvariance(m.connectivity(), m.points, full);
    }
}


TEST(QualityRigid, RotationLeavesPyramidsAndDecomposedCellsUnchanged)
{
    // Six pyramids about the centre of the unit cube (corner cells with an
    // apex) and one cube with a split top face (decomposed), all points moved
    const Block cube(1);
    PointArray p(14, 3);
    p.topRows(8) = cube.points;
    p.row(8) << 0.5, 0.5, 0.5;          // pyramids' apex
    p.row(9) << 0.5, 0, 1;              // split face: edge midpoints
    p.row(10) << 1, 0.5, 1;
    p.row(11) << 0.5, 1, 1;
    p.row(12) << 0, 0.5, 1;
    p.row(13) << 0.5, 0.5, 1;           // and centre
    int v[8];
    cube.corners(0, 0, 0, v);
    std::vector<Cell> pyramids;
    for (const Face& base : hexCell(v))
    {
        Cell c{base};
        for (std::size_t i = 0; i < base.size(); ++i)
        {
            c.push_back({base[(i + 1) % base.size()], base[i], 8});
        }
        pyramids.push_back(c);
    }
    const std::vector<Cell> split
    {{
        {v[0], v[3], v[2], v[1]},
        {v[0], v[4], 12, v[7], v[3]}, {v[1], v[2], v[6], 10, v[5]},
        {v[0], v[1], v[5], 9, v[4]}, {v[3], v[7], 11, v[6], v[2]},
        {v[4], 9, 13, 12}, {9, v[5], 10, 13},
        {13, 10, v[6], 11}, {12, 13, 11, v[7]}
    }};

    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    PointArray moved = p;
    for (int i = 0; i < moved.rows(); ++i)
    {
        moved.row(i) += Eigen::RowVector3d(u(gen), u(gen), u(gen));
    }
    expectRigidInvariance(connect(14, pyramids), p, moved);
    expectRigidInvariance(connect(14, split), p, moved);
}


TEST(QualityRigid, RotatedReferenceIsPerfectSize)
{
    const Block b(2);
    const MeshQuality q(connect(int(b.points.rows()), b.tets()), b.points);
    MeshQuality::Values v;
    q.evaluate(rigidlyMoved(b.points, someRotation(), Vec3(1, 2, 3)), v);
    for (int c = 0; c < q.nCells(); ++c)
    {
        EXPECT_NEAR(v.size[c], 1, 1e-12);
        // Kuhn tetrahedra: right-corner tets in a cube, A = a permutation
        // of [e_x, e_x + e_y, e_x + e_y + e_z] up to scale
        EXPECT_GT(v.shape[c], 0.5);
    }
}


// * * * * * * * * * * * * * * * Statistics  * * * * * * * * * * * * * * * //

TEST(QualityStatistics, ByHand)
{
    MeshQuality::Values v;
    v.sizeShape = {0.2, 0.4, 0.6, 0.0};
    v.shape = {0.5, 0.9, 0.7, 0.0};
    v.inverted = {0, 0, 0, 1};
    const QualityStatistics s(v);
    // mean 0.3; squares 0.04 + 0.16 + 0.36 = 0.56, 0.56/4 - 0.09 = 0.05
    EXPECT_EQ(s.count(), 4);
    EXPECT_NEAR(s.mean(), 0.3, tol);
    EXPECT_NEAR(s.standardDeviation(), std::sqrt(0.05), tol);
    EXPECT_EQ(s.minSizeShape(), 0.0);
    EXPECT_EQ(s.minShape(), 0.0);
    EXPECT_EQ(s.nInverted(), 1);

    const std::vector<char> mask = {1, 1, 0, 0};
    const QualityStatistics m(v, &mask);
    EXPECT_EQ(m.count(), 2);
    EXPECT_NEAR(m.mean(), 0.3, tol);
    EXPECT_NEAR(m.standardDeviation(), 0.1, tol);
    EXPECT_NEAR(m.minSizeShape(), 0.2, tol);
    EXPECT_NEAR(m.minShape(), 0.5, tol);
    EXPECT_EQ(m.nInverted(), 0);

    const std::vector<char> wrong = {1};
    EXPECT_THROW(QualityStatistics(v, &wrong), rbfq::InputError);
}


TEST(QualityStatistics, MergeEqualsWholeAndEmptyIsNeutral)
{
    std::mt19937 gen(2);
    std::uniform_real_distribution<double> u(0, 1);
    QualityStatistics whole, a, b;
    for (int i = 0; i < 1000; ++i)
    {
        const double ss = u(gen), sh = u(gen);
        const bool inv = u(gen) < 0.1;
        const int wrong = u(gen) < 0.2 ? 1 + i % 3 : 0;
        whole.add(ss, sh, inv, wrong);
        (i % 3 ? a : b).add(ss, sh, inv, wrong);
    }
    a.merge(b);
    EXPECT_EQ(a.count(), whole.count());
    EXPECT_NEAR(a.mean(), whole.mean(), 1e-12);
    EXPECT_NEAR(a.standardDeviation(), whole.standardDeviation(), 1e-12);
    EXPECT_EQ(a.minSizeShape(), whole.minSizeShape());
    EXPECT_EQ(a.minShape(), whole.minShape());
    EXPECT_EQ(a.nInverted(), whole.nInverted());
    EXPECT_EQ(a.nWrongPyramids(), whole.nWrongPyramids());
    EXPECT_EQ(a.nWrongPyramidCells(), whole.nWrongPyramidCells());
    EXPECT_EQ(a.nInvalid(), whole.nInvalid());

    const QualityStatistics empty;
    EXPECT_EQ(empty.count(), 0);
    EXPECT_EQ(empty.mean(), 0);
    EXPECT_EQ(empty.standardDeviation(), 0);
    EXPECT_EQ(empty.minSizeShape(), 1);
    a.merge(empty);
    EXPECT_EQ(a.count(), whole.count());
}


// * * * * * * * * * * * * * * * * Input errors  * * * * * * * * * * * * * * //

TEST(QualityInput, BadConnectivityAndPointsThrow)
{
    // Owner out of range
    EXPECT_THROW
    (
        MeshConnectivity(4, 1, {0, 3, 6, 9, 12},
            {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2}, {0, 0, 0, 1}, {}),
        rbfq::InputError
    );
    // Point out of range
    EXPECT_THROW
    (
        MeshConnectivity(3, 1, {0, 3, 6, 9, 12},
            {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2}, {0, 0, 0, 0}, {}),
        rbfq::InputError
    );
    // Wrong number of points for the evaluation
    PointArray ref(4, 3);
    Vec3 a, b, c, d;
    equilateralTet(a, b, c, d);
    ref << a.transpose(), b.transpose(), c.transpose(), d.transpose();
    const MeshQuality q(singleTet(), ref);
    MeshQuality::Values v;
    EXPECT_THROW(q.evaluate(PointArray(3, 3), v), rbfq::InputError);
    EXPECT_THROW(MeshQuality(singleTet(), PointArray(5, 3)), rbfq::InputError);

    // An in-plane face the cell does not own
    MeshConnectivity conn = singleTet();
    EXPECT_THROW(conn.setPlaneFaces({7}), rbfq::InputError);
    EXPECT_THROW(conn.setPlaneFaces({0, 1}), rbfq::InputError);
}
