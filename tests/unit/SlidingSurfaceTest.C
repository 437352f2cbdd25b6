// Unit tests: rbfq::SlidingSurface, its closest-point search against brute
// force, and the sliding constraint on planes, a cylinder and where two
// surfaces meet

#include "SlidingSurface.H"
#include "SlidingProjection.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{

using rbfqTest::randomCloud;

//- A quad surface over a grid of nu x nv points given by a mapping
template<class Map>
rbfq::BoundarySurface gridSurface(const int nu, const int nv, const Map& map)
{
    rbfq::PointArray pts(nu*nv, 3);
    for (int i = 0; i < nu; ++i)
    {
        for (int j = 0; j < nv; ++j)
        {
            pts.row(i*nv + j) =
                map(double(i)/(nu - 1), double(j)/(nv - 1)).transpose();
        }
    }
    rbfq::BoundarySurface::FaceList faces;
    for (int i = 0; i + 1 < nu; ++i)
    {
        for (int j = 0; j + 1 < nv; ++j)
        {
            faces.push_back
            (
                {i*nv + j, (i + 1)*nv + j, (i + 1)*nv + j + 1, i*nv + j + 1}
            );
        }
    }
    return rbfq::BoundarySurface(pts, faces);
}

//- A quarter of a cylinder of radius 2 about z, 0 <= z <= 3
rbfq::BoundarySurface cylinder(const int nTheta, const int nz)
{
    return gridSurface
    (
        nTheta, nz,
        [](double u, double v)
        {
            const double t = 0.5*M_PI*u;
            return rbfq::Vec3(2*std::cos(t), 2*std::sin(t), 3*v);
        }
    );
}

//- A warped (non-planar quads) patch: z = 0.3 sin(x) cos(y)
rbfq::BoundarySurface warped()
{
    return gridSurface
    (
        15, 11,
        [](double u, double v)
        {
            const double x = 4*u - 2;
            const double y = 3*v - 1;
            return rbfq::Vec3(x, y, 0.3*std::sin(x)*std::cos(y));
        }
    );
}

//- The plane z = 0.5 as a tilted grid of quads
rbfq::BoundarySurface plane()
{
    return gridSurface
    (
        6, 5,
        [](double u, double v)
        {
            return rbfq::Vec3(3*u + 0.2*v, 2*v, 0.5);
        }
    );
}

} // End anonymous namespace


TEST(SlidingSurface, ClosestOnTriangleIsTheMinimumOverTheTriangle)
{
    // The closest point is in the triangle and no sampled point of the
    // triangle is closer
    const rbfq::Vec3 a(0, 0, 0), b(2, 0.3, 0.1), c(0.4, 1.5, -0.2);
    const rbfq::PointArray queries = randomCloud(300, 7, -2, 3);
    for (int q = 0; q < queries.rows(); ++q)
    {
        const rbfq::Vec3 x = queries.row(q).transpose();
        const rbfq::Vec3 p = rbfq::SlidingSurface::closestOnTriangle(x, a, b, c);
        // Barycentric coordinates of p: all in [0, 1]
        Eigen::Matrix<double, 3, 2> E;
        E.col(0) = b - a;
        E.col(1) = c - a;
        const Eigen::Vector2d vw =
            E.colPivHouseholderQr().solve(p - a);
        EXPECT_GE(vw(0), -1e-12);
        EXPECT_GE(vw(1), -1e-12);
        EXPECT_LE(vw(0) + vw(1), 1 + 1e-12);
        EXPECT_LT((a + E*vw - p).norm(), 1e-12);
        const double dp = (p - x).norm();
        const int n = 60;
        for (int i = 0; i <= n; ++i)
        {
            for (int j = 0; i + j <= n; ++j)
            {
                const rbfq::Vec3 s =
                    a + (double(i)/n)*(b - a) + (double(j)/n)*(c - a);
                EXPECT_GE((s - x).norm(), dp - 1e-12);
            }
        }
    }
}


TEST(SlidingSurface, SearchAgreesWithBruteForce)
{
    const rbfq::BoundarySurface surfaces[] = {cylinder(13, 7), warped()};
    for (const rbfq::BoundarySurface& bs : surfaces)
    {
        const rbfq::SlidingSurface s(bs);
        EXPECT_FALSE(s.planar());
        const rbfq::PointArray queries = randomCloud(1000, 3, -3, 4);
        for (int q = 0; q < queries.rows(); ++q)
        {
            const rbfq::Vec3 x = queries.row(q).transpose();
            const rbfq::Vec3 fast = s.closestOnTriangles(x);
            const rbfq::Vec3 slow = s.closestPointBruteForce(x);
            // The same distance (the point too, unless two triangles tie)
            EXPECT_NEAR((fast - x).norm(), (slow - x).norm(), 1e-12);
            EXPECT_EQ(s.closestPoint(x), fast);
        }
        // The surface's own points are on it
        for (int i = 0; i < bs.size(); ++i)
        {
            EXPECT_LT(s.distance(bs.points().row(i).transpose()), 1e-14);
        }
    }
}


TEST(SlidingSurface, PlaneIsDetectedAndProjectedOn)
{
    const rbfq::SlidingSurface s(plane());
    ASSERT_TRUE(s.planar());
    EXPECT_NEAR(std::abs(s.normal().z()), 1, 1e-14);
    const rbfq::Vec3 x(10, -4, 3);
    const rbfq::Vec3 p = s.closestPoint(x);
    EXPECT_NEAR(p.z(), 0.5, 1e-14);
    EXPECT_NEAR(p.x(), 10, 1e-14);
    EXPECT_NEAR(p.y(), -4, 1e-14);

    // A cylinder is not planar, nor is a plane with one point lifted
    EXPECT_FALSE(rbfq::SlidingSurface(cylinder(5, 3)).planar());
    rbfq::BoundarySurface lifted = plane();
    rbfq::PointArray pts = lifted.points();
    pts(7, 2) += 1e-6;
    EXPECT_FALSE
    (
        rbfq::SlidingSurface(rbfq::BoundarySurface(pts, lifted.faces())).planar()
    );
    EXPECT_THROW
    (
        rbfq::SlidingSurface(rbfq::BoundarySurface()),
        rbfq::InputError
    );
}


TEST(SlidingSurface, SlidingProjection)
{
    const rbfq::Vec3 n1 = rbfq::Vec3(1, 2, 2)/3;
    const rbfq::Vec3 n2 = rbfq::Vec3(0, 1, -1)/std::sqrt(2.0);
    const Eigen::Matrix3d P1 = rbfq::SlidingProjection::fromNormals({n1});
    EXPECT_LT((P1*n1).norm(), 1e-15);
    EXPECT_LT((P1*P1 - P1).norm(), 1e-15);
    EXPECT_NEAR(P1.trace(), 2, 1e-15);

    // Two planes: only along their line; a repeated normal adds nothing
    const Eigen::Matrix3d P2 =
        rbfq::SlidingProjection::fromNormals({n1, n2, -n1});
    const rbfq::Vec3 t = n1.cross(n2).normalized();
    EXPECT_LT((P2 - t*t.transpose()).norm(), 1e-15);

    // Three: fixed
    const Eigen::Matrix3d P3 = rbfq::SlidingProjection::fromNormals
    (
        {n1, n2, rbfq::Vec3(0, 0, 1)}
    );
    EXPECT_LT(P3.norm(), 1e-14);
}


TEST(SlidingSurface, SlideKeepsPointsOnPlaneAndCylinder)
{
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-0.3, 0.3);

    // On the plane: exact to round-off, the tangential part kept
    const rbfq::BoundarySurface pb = plane();
    const rbfq::SlidingSurface ps(pb);
    for (int i = 0; i < pb.size(); ++i)
    {
        const rbfq::Vec3 x0 = pb.points().row(i).transpose();
        const rbfq::Vec3 d(u(gen), u(gen), u(gen));
        const Eigen::Matrix3d P =
            rbfq::SlidingProjection::fromNormals({ps.normal()});
        const rbfq::Vec3 s =
            rbfq::SlidingSurface::slide(x0, d, P, {&ps}, 1e-13);
        EXPECT_NEAR((x0 + s).z(), 0.5, 1e-15);
        EXPECT_NEAR(s.x(), d.x(), 1e-15);
        EXPECT_NEAR(s.y(), d.y(), 1e-15);
    }

    // On the cylinder: back on the triangles, close to the true cylinder
    // (the chord's sag), the motion along the axis kept
    const rbfq::BoundarySurface cb = cylinder(31, 9);
    const rbfq::SlidingSurface cs(cb);
    const rbfq::PointArray normals = cb.pointNormals(cb.points());
    const double sag = 2*(1 - std::cos(0.25*M_PI/30));
    for (int i = 0; i < cb.size(); ++i)
    {
        const rbfq::Vec3 x0 = cb.points().row(i).transpose();
        const rbfq::Vec3 d(0.1*u(gen), 0.1*u(gen), u(gen));
        const Eigen::Matrix3d P = rbfq::SlidingProjection::fromNormals
        (
            {normals.row(i).transpose()}
        );
        const rbfq::Vec3 x = x0 + rbfq::SlidingSurface::slide
        (
            x0, d, P, {&cs}, 1e-13
        );
        EXPECT_LT((cs.closestPointBruteForce(x) - x).norm(), 1e-14);
        const double r = std::hypot(x.x(), x.y());
        EXPECT_LE(r, 2 + 1e-14);
        EXPECT_GE(r, 2 - sag - 1e-14);
        if (x0.z() > 0 && x0.z() < 3)
        {
            EXPECT_NEAR(x.z() - x0.z(), d.z(), 1e-14);
        }
    }
}


TEST(SlidingSurface, PointWhereTwoSurfacesMeetSlidesAlongBoth)
{
    // The cylinder and the plane z = 1.5 (a disc's half-space face): a
    // point of their circle stays on both
    const rbfq::BoundarySurface cb = cylinder(31, 9);
    const rbfq::SlidingSurface cs(cb);
    const rbfq::SlidingSurface mid
    (
        gridSurface
        (
            4, 4,
            [](double a, double b)
            {
                return rbfq::Vec3(3*a, 3*b, 1.5);
            }
        )
    );
    ASSERT_TRUE(mid.planar());
    const rbfq::PointArray normals = cb.pointNormals(cb.points());
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    int n = 0;
    for (int i = 0; i < cb.size(); ++i)
    {
        const rbfq::Vec3 x0 = cb.points().row(i).transpose();
        if (std::abs(x0.z() - 1.5) > 1e-12)
        {
            continue;
        }
        ++n;
        const rbfq::Vec3 d(u(gen), u(gen), u(gen));
        const Eigen::Matrix3d P = rbfq::SlidingProjection::fromNormals
        (
            {normals.row(i).transpose(), mid.normal()}
        );
        const rbfq::Vec3 x = x0 + rbfq::SlidingSurface::slide
        (
            x0, d, P, {&cs, &mid}, 1e-14
        );
        EXPECT_NEAR(x.z(), 1.5, 1e-14);
        EXPECT_LT(cs.distance(x), 1e-13);
    }
    EXPECT_EQ(n, 31);
}

// ************************************************************************* //
