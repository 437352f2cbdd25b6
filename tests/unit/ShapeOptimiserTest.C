// Unit tests: the shape repair's optimiser (rbfq::ShapeOptimiser) on a block
// of hexahedra decomposed as the motion solver decomposes cells (a
// tetrahedron per face edge, with the face and the cell centre as vertices).

#include "ShapeOptimiser.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

using rbfq::PointArray;
using rbfq::ShapeOptimiser;
using rbfq::Vec3;

namespace
{

//- n x n x n points of unit spacing, the hexahedra between them decomposed
struct Block
{
    int n;
    PointArray points;
    std::vector<std::vector<int>> vertices;
    std::vector<ShapeOptimiser::Tet> tets;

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
        for (int p = 0; p < n*n*n; ++p)
        {
            vertices.push_back({p});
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
            const int faces[6][4] =
            {
                {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}
            };
            std::vector<int> cellNodes(c, c + 8);
            const int cc = static_cast<int>(vertices.size());
            vertices.push_back(cellNodes);
            for (const auto& f : faces)
            {
                const int fc = static_cast<int>(vertices.size());
                vertices.push_back({c[f[0]], c[f[1]], c[f[2]], c[f[3]]});
                for (int e = 0; e < 4; ++e)
                {
                    tets.push_back({c[f[e]], c[f[(e + 1) % 4]], fc, cc});
                }
            }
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


PointArray rigidlyMoved(const PointArray& x, const Eigen::Matrix3d& R, const Vec3& t)
{
    PointArray y(x.rows(), 3);
    for (int p = 0; p < x.rows(); ++p)
    {
        y.row(p) = (R*x.row(p).transpose() + t).transpose();
    }
    return y;
}

} // End anonymous namespace


TEST(ShapeOptimiser, QualityIsOneForRotationsLowerForScaledStretchedInverted)
{
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    EXPECT_NEAR(ShapeOptimiser::quality(R), 1, 1e-14);
    // Scaled by 2.5: the shape's, times the size 1/2.5^3
    EXPECT_NEAR(ShapeOptimiser::quality(2.5*R), 1/15.625, 1e-14);
    EXPECT_NEAR(ShapeOptimiser::quality(0.5*R), 0.125, 1e-14);
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1;
    EXPECT_NEAR(ShapeOptimiser::quality(flip), -1, 1e-14);
    // Stretched by 2 along one axis: the shape 3 * 2^(2/3) / 6, the size 1/2
    Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity();
    stretch(0, 0) = 2;
    EXPECT_NEAR(ShapeOptimiser::quality(stretch), 0.25*std::cbrt(4.0), 1e-14);
}


TEST(ShapeOptimiser, GradientMatchesFiniteDifferences)
{
    // Every node of a 3x3x3 block moved randomly, some tetrahedra inverted:
    // central differences of the objective against the gradient
    const Block b(3);
    const ShapeOptimiser opt(b.points, b.vertices, b.tets);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    PointArray x(b.points);
    for (int p = 0; p < x.rows(); ++p)
    {
        x.row(p) += Vec3(u(gen), u(gen), u(gen)).transpose();
    }
    ASSERT_LT(opt.minQuality(x), 0);
    const double delta = 0.05;
    PointArray grad;
    opt.objective(x, delta, &grad);
    const double h = 1e-6;
    double worst = 0, scale = 0;
    for (int p = 0; p < x.rows(); ++p)
    {
        for (int d = 0; d < 3; ++d)
        {
            PointArray xp(x), xm(x);
            xp(p, d) += h;
            xm(p, d) -= h;
            const double fd =
                (opt.objective(xp, delta, nullptr)
               - opt.objective(xm, delta, nullptr))/(2*h);
            worst = std::max(worst, std::abs(fd - grad(p, d)));
            scale = std::max(scale, std::abs(grad(p, d)));
        }
    }
    EXPECT_GT(scale, 1);
    EXPECT_LT(worst, 1e-6*scale);
}


TEST(ShapeOptimiser, DisplacedNodeReturnsToTheReference)
{
    // A single interior node displaced from the centre of a 3x3x3 block
    // returns to it (the reference is the unique optimum)
    const Block b(3);
    std::vector<int> variable;
    std::vector<Eigen::Matrix3d> projection;
    b.freeInterior(variable, projection);
    ASSERT_EQ(projection.size(), 1u);

    const ShapeOptimiser opt(b.points, b.vertices, b.tets);
    EXPECT_EQ(opt.nTets(), 8*6*4);
    PointArray x(b.points);
    const int centre = b.id(1, 1, 1);
    x.row(centre) += Vec3(0.3, -0.2, 0.25).transpose();
    const ShapeOptimiser::Result r = opt.optimise(x, variable, projection, {});
    EXPECT_LT((x.row(centre) - b.points.row(centre)).norm(), 1e-5);
    EXPECT_NEAR(r.minQualityAfter, 1, 1e-6);   // delta biases the optimum
    EXPECT_GT(r.iterations, 0);
    // Only the free node moved
    for (int p = 0; p < x.rows(); ++p)
    {
        if (p != centre)
        {
            EXPECT_EQ((x.row(p) - b.points.row(p)).norm(), 0);
        }
    }
}


TEST(ShapeOptimiser, UntanglesInvertedCells)
{
    // 5x5x5 block, the 27 interior points shuffled randomly by up to 0.9
    // of the spacing: many tetrahedra inverted; the boundary is fixed
    const Block b(5);
    std::vector<int> variable;
    std::vector<Eigen::Matrix3d> projection;
    b.freeInterior(variable, projection);

    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    PointArray x(b.points);
    for (int p = 0; p < x.rows(); ++p)
    {
        if (b.interior(p))
        {
            x.row(p) += Vec3(u(gen), u(gen), u(gen)).transpose();
        }
    }
    const ShapeOptimiser opt(b.points, b.vertices, b.tets);
    const PointArray boundary(x);
    ShapeOptimiser::Settings s;
    s.maxIterations = 500;
    const ShapeOptimiser::Result r = opt.optimise(x, variable, projection, s);
    EXPECT_LT(r.minQualityBefore, 0);
    EXPECT_GT(r.minQualityAfter, 0.99);
    EXPECT_TRUE(r.applied);
    EXPECT_NEAR(opt.minQuality(x), r.minQualityAfter, 1e-15);
    for (int p = 0; p < x.rows(); ++p)
    {
        if (!b.interior(p))
        {
            EXPECT_EQ((x.row(p) - boundary.row(p)).norm(), 0);
        }
    }
}


TEST(ShapeOptimiser, RigidMotionOfTheReferenceIsLeftAlone)
{
    // The reference block turned and shifted: every tetrahedron has its
    // reference shape, the optimiser must not move a point
    const Block b(4);
    std::vector<int> variable;
    std::vector<Eigen::Matrix3d> projection;
    b.freeInterior(variable, projection);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(2.4, Vec3(-1, 0.5, 2).normalized()).toRotationMatrix();
    PointArray x = rigidlyMoved(b.points, R, Vec3(10, -3, 7));
    const PointArray moved(x);
    const ShapeOptimiser opt(b.points, b.vertices, b.tets);
    const ShapeOptimiser::Result r = opt.optimise(x, variable, projection, {});
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ((x - moved).norm(), 0);
    EXPECT_NEAR(r.minQualityBefore, 1, 1e-12);
}


TEST(ShapeOptimiser, ProjectionsAndSharedVariables)
{
    // 4x4x4 block: the interior point (1,1,1) may only slide in z = const,
    // the points (2,1,1) and (2,2,1) share one variable (they move by the
    // same vector).  All three start displaced; the result keeps the
    // constraints exactly and improves the shapes
    const Block b(4);
    std::vector<int> variable(b.points.rows(), -1);
    Eigen::Matrix3d plane = Eigen::Matrix3d::Identity();
    plane(2, 2) = 0;
    std::vector<Eigen::Matrix3d> projection{plane, Eigen::Matrix3d::Identity()};
    const int a = b.id(1, 1, 1), p = b.id(2, 1, 1), q = b.id(2, 2, 1);
    variable[a] = 0;
    variable[p] = 1;
    variable[q] = 1;

    PointArray x(b.points);
    x.row(a) += Vec3(0.4, 0.3, 0.2).transpose();
    x.row(p) += Vec3(-0.3, 0.2, 0.1).transpose();
    x.row(q) += Vec3(-0.3, 0.2, 0.1).transpose();
    const PointArray start(x);

    const ShapeOptimiser opt(b.points, b.vertices, b.tets);
    const ShapeOptimiser::Result r = opt.optimise(x, variable, projection, {});
    EXPECT_EQ(x(a, 2), start(a, 2));
    EXPECT_GT((x.row(a) - start.row(a)).norm(), 1e-3);
    const Vec3 dp = (x.row(p) - start.row(p)).transpose();
    const Vec3 dq = (x.row(q) - start.row(q)).transpose();
    EXPECT_GT(dp.norm(), 1e-3);
    EXPECT_LT((dp - dq).norm(), 1e-15);
    EXPECT_GT(r.minQualityAfter, r.minQualityBefore);

    // The result is the constrained optimum: the gradient projected on
    // each variable's directions (summed over the nodes that share it)
    // has vanished against the start's
    const auto projected = [&](const PointArray& y)
    {
        PointArray g;
        opt.objective(y, 1e-3, &g);
        const Vec3 ga = plane*g.row(a).transpose();
        const Vec3 gpq = (g.row(p) + g.row(q)).transpose();
        return std::max(ga.norm(), gpq.norm());
    };
    EXPECT_LT(projected(x), 1e-4*projected(start));
}


TEST(ShapeOptimiser, AResultWithAWorseWorstTetrahedronIsNotApplied)
{
    // One free node (0) in 100 copies of a tetrahedron that wants it at A
    // and in one flatter one (three times as sensitive) whose fixed corners
    // have moved so that it wants the node at B, where the node starts.
    // The sum pulls the node towards A, where the flatter tetrahedron is
    // worse than the many were at B: the result is not applied
    const PointArray ref = (PointArray(7, 3) <<
        0, 0, 1,
        0, 0, 0,  1, 0, 0,  0, 1, 0,
        -1, -1, 0.7,  1, -1, 0.7,  0, 1, 0.7).finished();
    const Vec3 shift(0.3, 0, 0);
    PointArray x(ref);
    for (int n : {0, 4, 5, 6})
    {
        x.row(n) += shift.transpose();
    }
    std::vector<std::vector<int>> verts;
    for (int n = 0; n < 7; ++n)
    {
        verts.push_back({n});
    }
    std::vector<ShapeOptimiser::Tet> tets(100, ShapeOptimiser::Tet{{0, 1, 2, 3}});
    tets.push_back({{0, 4, 5, 6}});
    const ShapeOptimiser opt(ref, verts, tets);
    std::vector<int> variable(7, -1);
    variable[0] = 0;
    const PointArray start(x);
    const ShapeOptimiser::Result r =
        opt.optimise(x, variable, {Eigen::Matrix3d::Identity()}, {});
    EXPECT_GT(r.iterations, 0);
    EXPECT_LT(r.minQualityAfter, r.minQualityBefore);
    EXPECT_FALSE(r.applied);
    EXPECT_EQ((x - start).norm(), 0);
}


TEST(ShapeOptimiser, FlatReferenceTetrahedraAreLeftOut)
{
    // A vertex list whose fourth corner is 1e-14 off the plane of the
    // other three (flat to the tolerance, not exactly)
    const PointArray ref = (PointArray(5, 3) <<
        0, 0, 0,  1, 0, 0,  0, 1, 0,  1, 1, 1e-14,  0, 0, 1).finished();
    const std::vector<std::vector<int>> verts{{0}, {1}, {2}, {3}, {4}};
    const ShapeOptimiser opt(ref, verts, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    EXPECT_EQ(opt.nTets(), 1);
    EXPECT_THROW(ShapeOptimiser(ref, {{0}, {7}}, {}), rbfq::Error);
    EXPECT_THROW(ShapeOptimiser(ref, verts, {{0, 1, 2, 9}}), rbfq::Error);
}
