// Unit tests: the shape repair's optimiser (rbfq::ShapeOptimiser) on blocks
// of hexahedra, its elements the face pyramids of OpenFOAM's mesh checks.

#include "ShapeOptimiser.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using rbfq::PointArray;
using rbfq::ShapeOptimiser;
using rbfq::Vec3;

namespace
{

//- n x n x n points of unit spacing and the hexahedra between them, each
//  with its own six faces turned out of it
struct Block
{
    int n;
    PointArray points;
    std::vector<ShapeOptimiser::Face> faces;
    std::vector<ShapeOptimiser::Cell> cells;

    int id(int i, int j, int k) const { return i + n*(j + n*k); }

    bool interior(int p) const
    {
        const int i = p % n, j = (p/n) % n, k = p/(n*n);
        return i > 0 && j > 0 && k > 0 && i < n - 1 && j < n - 1 && k < n - 1;
    }

    explicit Block(int nPts)
    :
        n(nPts),
        points(nPts*nPts*nPts, 3)
    {
        for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            points.row(id(i, j, k)) << i, j, k;
        }
        for (int k = 0; k + 1 < n; ++k)
        for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i)
        {
            const int c[8] =
            {
                id(i, j, k), id(i+1, j, k), id(i+1, j+1, k), id(i, j+1, k),
                id(i, j, k+1), id(i+1, j, k+1), id(i+1, j+1, k+1),
                id(i, j+1, k+1)
            };
            // Outward (right-hand rule)
            const int f[6][4] =
            {
                {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}
            };
            ShapeOptimiser::Cell cell;
            for (const auto& q : f)
            {
                cell.push_back({static_cast<int>(faces.size()), 1});
                faces.push_back({c[q[0]], c[q[1]], c[q[2]], c[q[3]]});
            }
            cells.push_back(cell);
        }
    }

    //- Interior points free (one variable each, unprojected)
    void freeInterior
    (
        std::vector<int>& variable,
        std::vector<Eigen::Matrix3d>& projection
    ) const
    {
        variable.assign(points.rows(), -1);
        projection.clear();
        for (int p = 0; p < points.rows(); ++p)
        {
            if (interior(p))
            {
                variable[p] = static_cast<int>(projection.size());
                projection.push_back(Eigen::Matrix3d::Identity());
            }
        }
    }
};


//- A block, its optimiser and its interior points free
struct FreeBlock
{
    Block b;
    ShapeOptimiser opt;
    std::vector<int> variable;
    std::vector<Eigen::Matrix3d> projection;

    explicit FreeBlock(int nPts)
    :
        b(nPts),
        opt(b.points, b.faces, b.cells)
    {
        b.freeInterior(variable, projection);
    }

    ShapeOptimiser::Result optimise
    (
        PointArray& x,
        const ShapeOptimiser::Settings& s = ShapeOptimiser::Settings()
    ) const
    {
        return opt.optimise(x, variable, projection, s);
    }
};


double smallest(const std::vector<double>& q)
{
    return *std::min_element(q.begin(), q.end());
}

} // End anonymous namespace


TEST(ShapeOptimiser, GeometryIsOpenFOAMs)
{
    // A parallelepiped (the unit cube through a linear map A): centre A c,
    // six pyramids of volume det(A)/6 (the cell centre is the cube's, mapped)
    Block b(2);
    Eigen::Matrix3d A;
    A << 1.2, 0.3, -0.1,
         0.0, 0.8, 0.4,
         0.2, 0.0, 1.5;
    PointArray x(b.points.rows(), 3);
    for (int p = 0; p < x.rows(); ++p)
    {
        x.row(p) = (A*b.points.row(p).transpose()).transpose();
    }
    const ShapeOptimiser opt(b.points, b.faces, b.cells);
    EXPECT_EQ(opt.nPyramids(), 6);
    const ShapeOptimiser::Geometry g = opt.geometry(x);
    EXPECT_LT((g.cellCentres.row(0).transpose() - A*Vec3(0.5, 0.5, 0.5)).norm(), 1e-14);
    for (const double v : g.pyramidVolumes)
    {
        EXPECT_NEAR(v, A.determinant()/6, 1e-14);
    }
    for (const double q : opt.qualities(x))
    {
        EXPECT_NEAR(q, A.determinant(), 1e-14);
    }

    // A frustum (planar faces: square bottom of side 2, top of side 1,
    // height 1): volume 7/3, centroid at z = 11/28, where the volume-
    // weighted centre is (the mean of the face centres is at 0.463)
    PointArray frustum(b.points);
    for (int p = 0; p < frustum.rows(); ++p)
    {
        const double z = b.points(p, 2);
        const double half = z > 0.5 ? 0.5 : 1.0;
        frustum(p, 0) = (2*b.points(p, 0) - 1)*half;
        frustum(p, 1) = (2*b.points(p, 1) - 1)*half;
    }
    const ShapeOptimiser::Geometry gf = opt.geometry(frustum);
    double volume = 0;
    for (const double v : gf.pyramidVolumes)
    {
        EXPECT_GT(v, 0);
        volume += v;
    }
    EXPECT_NEAR(volume, 7.0/3.0, 1e-14);
    EXPECT_NEAR(gf.cellCentres(0, 2), 11.0/28.0, 1e-14);
    EXPECT_NEAR(gf.cellCentres(0, 0), 0, 1e-14);

    // A warped quadrilateral: its centre is the area-weighted one over the
    // triangles about the mean of its points, not that mean
    PointArray quad(4, 3);
    quad << 0, 0, 0,  3, 0, 0,  1, 1, 0.2,  0, 1, 0;
    Vec3 c, a;
    ShapeOptimiser::faceGeometry(quad, {0, 1, 2, 3}, c, a);
    const Vec3 m = 0.25*(quad.colwise().sum()).transpose();
    Vec3 sumAc = Vec3::Zero(), sumN = Vec3::Zero();
    double sumA = 0;
    for (int i = 0; i < 4; ++i)
    {
        const Vec3 p = quad.row(i).transpose(), q = quad.row((i + 1) % 4).transpose();
        const Vec3 t = (q - p).cross(m - p);
        sumN += t;
        sumA += t.norm();
        sumAc += t.norm()*(p + q + m);
    }
    EXPECT_LT((c - sumAc/(3*sumA)).norm(), 1e-15);
    EXPECT_LT((a - 0.5*sumN).norm(), 1e-15);
    EXPECT_GT((c - m).norm(), 0.05);
}


TEST(ShapeOptimiser, ObjectiveIsASmoothMaximumAndItsGradientIsRight)
{
    Block b(3);
    const ShapeOptimiser opt(b.points, b.faces, b.cells);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    PointArray at(b.points), x(b.points);
    for (int p = 0; p < x.rows(); ++p)
    {
        for (int k = 0; k < 3; ++k)
        {
            at(p, k) += u(gen);
            x(p, k) = at(p, k) + 0.3*u(gen);
        }
    }
    std::vector<int> all(b.cells.size());
    for (std::size_t c = 0; c < all.size(); ++c) all[c] = int(c);

    // At its own weights the objective is a smooth maximum of -log q: at
    // least -log of the smallest quality, at most log(n)/p above it
    const double p = 32;
    const double F = opt.objective(at, at, all, 1e-3, p, nullptr);
    const std::vector<double> q(opt.qualities(at));
    const double top = -std::log(smallest(q));
    EXPECT_GE(F, top - 1e-6);
    EXPECT_LE(F, top + std::log(double(q.size()))/p + 1e-6);

    // The gradient against central differences, weights frozen at "at"
    PointArray g;
    opt.objective(x, at, all, 1e-3, p, &g);
    const double h = 1e-6;
    double worst = 0, scale = 0;
    for (int n = 0; n < x.rows(); ++n)
    {
        for (int k = 0; k < 3; ++k)
        {
            PointArray xp(x), xm(x);
            xp(n, k) += h;
            xm(n, k) -= h;
            const double fd =
            (
                opt.objective(xp, at, all, 1e-3, p, nullptr)
              - opt.objective(xm, at, all, 1e-3, p, nullptr)
            )/(2*h);
            worst = std::max(worst, std::abs(fd - g(n, k)));
            scale = std::max(scale, std::abs(fd));
        }
    }
    EXPECT_GT(scale, 1e-3);
    EXPECT_LT(worst, 1e-5*scale);
}


TEST(ShapeOptimiser, TheReferenceMovedRigidlyIsAFixedPoint)
{
    const FreeBlock fb(4);
    const Block& b = fb.b;
    const ShapeOptimiser& opt = fb.opt;
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    PointArray x(b.points.rows(), 3);
    for (int p = 0; p < x.rows(); ++p)
    {
        x.row(p) = (R*b.points.row(p).transpose() + Vec3(3, -1, 2)).transpose();
    }
    const PointArray start(x);
    const ShapeOptimiser::Result r = fb.optimise(x);
    EXPECT_NEAR(r.minQualityBefore, 1, 1e-12);
    EXPECT_FALSE(r.applied);
    EXPECT_EQ(x, start);
}


TEST(ShapeOptimiser, RaisesTheWorstPyramidToTheMaxMinPoint)
{
    // One free point (the middle of 2 x 2 x 2 cells), the others displaced
    // at random and the free one pushed towards a corner: the optimiser
    // must raise the worst pyramid and come close to the best worst
    // pyramid a search over the free point's positions finds (the
    // max-min point, which the smooth maximum approaches as p grows)
    const FreeBlock fb(3);
    const Block& b = fb.b;
    const ShapeOptimiser& opt = fb.opt;
    ASSERT_EQ(fb.projection.size(), 1u);
    const int mid = b.id(1, 1, 1);

    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    PointArray x(b.points);
    for (int p = 0; p < x.rows(); ++p)
    {
        for (int k = 0; k < 3; ++k)
        {
            x(p, k) += u(gen);
        }
    }
    x.row(mid) << 1.6, 1.55, 0.5;
    const double before = opt.minQuality(x);

    // The search: a grid, then a finer one about its best
    Vec3 best(x.row(mid).transpose());
    double bestQ = before;
    PointArray y(x);
    for (double span : {0.6, 0.1, 0.02})
    {
        const Vec3 centre(best);
        for (int i = -10; i <= 10; ++i)
        for (int j = -10; j <= 10; ++j)
        for (int k = -10; k <= 10; ++k)
        {
            y.row(mid) = (centre + 0.1*span*Vec3(i, j, k)).transpose();
            const double q = opt.minQuality(y);
            if (q > bestQ)
            {
                bestQ = q;
                best = y.row(mid).transpose();
            }
        }
    }

    // The default smooth maximum (p = 8) within 3 % of the best, a sharper
    // one (p = 32) within 1 %; a plain sum of barriers (p = 1: F = log of
    // the sum of 1/h) settles further from it, and each larger p nearer
    std::vector<double> reached;
    for (const double p : {1.0, 8.0, 32.0})
    {
        PointArray z(x);
        ShapeOptimiser::Settings s;
        s.power = p;
        const ShapeOptimiser::Result r = fb.optimise(z, s);
        EXPECT_NEAR(r.minQualityBefore, before, 1e-15);
        EXPECT_TRUE(r.applied);
        EXPECT_GT(r.minQualityAfter, before + 0.2);
        EXPECT_NEAR(r.minQualityAfter, opt.minQuality(z), 1e-15);
        EXPECT_LT(r.minQualityAfter, bestQ + 1e-3);
        reached.push_back(r.minQualityAfter);
    }
    EXPECT_GT(reached[1], 0.97*bestQ);
    EXPECT_GT(reached[2], 0.99*bestQ);
    EXPECT_GT(reached[1], reached[0]);
    EXPECT_GT(reached[2], reached[1]);
}


TEST(ShapeOptimiser, UntanglesInvertedCells)
{
    // An interior point pushed through the block's far side inverts
    // pyramids; the result has none
    const FreeBlock fb(4);
    const Block& b = fb.b;
    const ShapeOptimiser& opt = fb.opt;
    const std::vector<int>& variable = fb.variable;
    PointArray x(b.points);
    x.row(b.id(1, 1, 1)) << 2.4, 1.1, 0.9;
    x.row(b.id(2, 2, 1)) << 2.1, 0.7, 1.2;
    const PointArray start(x);
    const ShapeOptimiser::Result r = fb.optimise(x);
    EXPECT_LT(r.minQualityBefore, 0);
    EXPECT_TRUE(r.applied);
    EXPECT_GT(r.minQualityAfter, 0.2);
    EXPECT_GT(smallest(opt.qualities(x)), 0.2);
    // Fixed points stay where they were, bitwise
    for (int p = 0; p < x.rows(); ++p)
    {
        if (variable[p] < 0)
        {
            EXPECT_EQ(x.row(p), start.row(p));
        }
    }
}


TEST(ShapeOptimiser, StopsAtTheTargetQuality)
{
    const FreeBlock fb(4);
    const Block& b = fb.b;
    const ShapeOptimiser& opt = fb.opt;
    PointArray x(b.points);
    x.row(b.id(1, 1, 1)) << 1.85, 1.8, 1.1;
    PointArray y(x);

    ShapeOptimiser::Settings s;
    s.targetQuality = 0.3;
    const ShapeOptimiser::Result r = fb.optimise(x, s);
    const ShapeOptimiser::Result full = fb.optimise(y);
    EXPECT_LT(r.minQualityBefore, 0.3);
    EXPECT_GE(r.minQualityAfter, 0.3);
    EXPECT_GT(full.minQualityAfter, r.minQualityAfter);
    EXPECT_LT(r.iterations, full.iterations);
}


TEST(ShapeOptimiser, ProjectionsAndSharedVariables)
{
    // The middle column of a 3 x 3 x 2 block, its two points one variable
    // moving in the plane z = const (a 2D case), pushed off-centre: they
    // move together, in the plane
    Block b(3);
    std::vector<ShapeOptimiser::Cell> cells;
    for (std::size_t c = 0; c < b.cells.size(); ++c)
    {
        const int base = b.faces[b.cells[c][0].face][0];
        if (base / 9 == 0)
        {
            cells.push_back(b.cells[c]);
        }
    }
    ASSERT_EQ(cells.size(), 4u);
    const ShapeOptimiser opt(b.points, b.faces, cells);
    std::vector<int> variable(b.points.rows(), -1);
    variable[b.id(1, 1, 0)] = variable[b.id(1, 1, 1)] = 0;
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    P(2, 2) = 0;
    PointArray x(b.points);
    x.row(b.id(1, 1, 0)) << 1.7, 1.75, 0;
    x.row(b.id(1, 1, 1)) << 1.7, 1.75, 1;
    const ShapeOptimiser::Result r = opt.optimise(x, variable, {P}, {});
    EXPECT_TRUE(r.applied);
    EXPECT_GT(r.minQualityAfter, r.minQualityBefore + 0.3);
    EXPECT_EQ(x(b.id(1, 1, 0), 2), 0);
    EXPECT_EQ(x(b.id(1, 1, 1), 2), 1);
    EXPECT_EQ(x(b.id(1, 1, 0), 0), x(b.id(1, 1, 1), 0));
    EXPECT_EQ(x(b.id(1, 1, 0), 1), x(b.id(1, 1, 1), 1));
    // By symmetry the best place is the middle
    EXPECT_NEAR(x(b.id(1, 1, 0), 0), 1, 1e-2);
    EXPECT_NEAR(x(b.id(1, 1, 0), 1), 1, 1e-2);
}


TEST(ShapeOptimiser, BadInputThrowsAndFlatReferencePyramidsAreLeftOut)
{
    Block b(2);
    std::vector<ShapeOptimiser::Face> faces(b.faces);
    faces[0] = {0, 1};
    EXPECT_THROW(ShapeOptimiser(b.points, faces, b.cells), rbfq::Error);
    faces = b.faces;
    faces[0][0] = 99;
    EXPECT_THROW(ShapeOptimiser(b.points, faces, b.cells), rbfq::Error);
    std::vector<ShapeOptimiser::Cell> cells(b.cells);
    cells[0][0].face = 6;
    EXPECT_THROW(ShapeOptimiser(b.points, b.faces, cells), rbfq::Error);
    cells = b.cells;
    cells[0][0].sign = 0;
    EXPECT_THROW(ShapeOptimiser(b.points, b.faces, cells), rbfq::Error);

    const ShapeOptimiser opt(b.points, b.faces, b.cells);
    PointArray x(b.points);
    std::vector<int> variable(x.rows(), -1);
    variable[0] = 1;
    EXPECT_THROW(opt.optimise(x, variable, {}, {}), rbfq::Error);

    // A reference cell squashed to 1e-14 of its height: the pyramids of
    // its top and bottom, of positive volume but below 1e-12 of their
    // faces' |N|^(3/2), have no reference; its four sides (as squashed as
    // their pyramids) keep theirs
    PointArray flat(b.points);
    flat.col(2) *= 1e-14;
    const ShapeOptimiser squashed(flat, b.faces, b.cells);
    EXPECT_EQ(squashed.nPyramids(), 4);
    EXPECT_EQ(squashed.qualities(flat).size(), 4u);
}
