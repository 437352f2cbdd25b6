// Unit tests: rbfq::BoundaryCentres (centres collected from the boundary,
// merged and mirrored, with their motions), rbfq::MirrorPlane and
// rbfq::MotionPlane

#include "BoundaryCentres.H"
#include "turnAbout.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace
{

typedef rbfq::BoundarySurface::FaceList FaceList;

//- A strip of n unit quads along x at height y0, in z in [0, dz] (the
//  patch of a 2D case when dz is its thickness)
rbfq::BoundarySurface strip(int n, double y0, double dz, double h = 1)
{
    rbfq::PointArray p(2*(n + 1), 3);
    for (int i = 0; i <= n; ++i)
    {
        p.row(2*i) << h*i, y0, 0;
        p.row(2*i + 1) << h*i, y0, dz;
    }
    FaceList f;
    for (int i = 0; i < n; ++i)
    {
        f.push_back({2*i, 2*i + 2, 2*i + 3, 2*i + 1});
    }
    return rbfq::BoundarySurface(p, f);
}


//- The positions as a set of rows (order-free comparison)
std::set<std::array<double, 3>> rows(const rbfq::PointArray& p)
{
    std::set<std::array<double, 3>> s;
    for (int i = 0; i < p.rows(); ++i)
    {
        s.insert({{p(i, 0), p(i, 1), p(i, 2)}});
    }
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * MotionPlane * * * * * * * * * * * * * * //

TEST(MotionPlane, ProjectsOnTheCoordinatePlane)
{
    const rbfq::MotionPlane none;
    const rbfq::Vec3 x(1, 2, 3);
    EXPECT_FALSE(none.planar());
    EXPECT_EQ(none.point(x), x);
    EXPECT_EQ(none.normal(), rbfq::Vec3::Zero());

    const rbfq::MotionPlane plane(1);
    EXPECT_TRUE(plane.planar());
    EXPECT_EQ(plane.point(x), rbfq::Vec3(1, 0, 3));
    EXPECT_EQ(plane.normal(), rbfq::Vec3(0, 1, 0));

    rbfq::PointArray a(2, 3);
    a << 1, 2, 3, 4, 5, 6;
    plane.project(a);
    EXPECT_EQ(a(0, 1), 0);
    EXPECT_EQ(a(1, 1), 0);
    EXPECT_EQ(a(1, 2), 6);

    EXPECT_THROW(rbfq::MotionPlane(3), rbfq::InputError);
}


TEST(MotionPlane, MotionMovesTheProjectedPointInPlane)
{
    // A turn about z through (1, 1, 0) of a point off the plane z = 0: the
    // projected point must move as the point does in x and y (slow: apply
    // the motion to the point and drop z)
    const rbfq::MotionPlane plane(2);
    const rbfq::RigidMotion m =
        rbfqTest::turnAbout(rbfq::Vec3(1, 1, 0), rbfq::Vec3(0, 0, 1), 0.7);
    const rbfq::Vec3 x0(3, -2, 0.25);
    const rbfq::RigidMotion mp = plane.motion(m, x0);

    const rbfq::Vec3 expected(plane.point(m.apply(x0)));
    EXPECT_LT((mp.apply(plane.point(x0)) - expected).norm(), 1e-14);
    EXPECT_EQ(mp.translation[2], 0);
    EXPECT_EQ(mp.rotation.coeffs(), m.rotation.coeffs());

    // 3D: unchanged
    const rbfq::RigidMotion m3 = rbfq::MotionPlane().motion(m, x0);
    EXPECT_EQ(m3.translation, m.translation);
}


// * * * * * * * * * * * * * * * * MirrorPlane * * * * * * * * * * * * * * //

TEST(MirrorPlane, ImageOfAMotionIsSMS)
{
    // Fast: the reflected quaternion; slow: reflect, move, reflect back
    const rbfq::Vec3 n(rbfq::Vec3(1, 2, -0.5).normalized());
    const rbfq::MirrorPlane mirror(n, rbfq::Vec3(0.3, -1, 2));
    EXPECT_TRUE(mirror.active());
    EXPECT_FALSE(rbfq::MirrorPlane().active());

    const rbfq::RigidMotion m = rbfqTest::turnAbout
    (
        rbfq::Vec3(2, 0, 1), rbfq::Vec3(0.2, 1, 0.4), 1.9
    ).compose(rbfq::RigidMotion(Eigen::Quaterniond::Identity(), rbfq::Vec3(0.1, 0.2, 0.3)));
    const rbfq::RigidMotion image = mirror.motion(m);

    const rbfq::Vec3 points[] =
    {
        rbfq::Vec3(0, 0, 0), rbfq::Vec3(1, -3, 2), rbfq::Vec3(-4, 0.5, 7)
    };
    for (const rbfq::Vec3& x : points)
    {
        const rbfq::Vec3 slow(mirror.point(m.apply(mirror.point(x))));
        EXPECT_LT((image.apply(x) - slow).norm(), 1e-13);

        // A displacement reflects as the difference of reflected points
        const rbfq::Vec3 d(m.displacement(x));
        const rbfq::Vec3 dSlow(mirror.point(x + d) - mirror.point(x));
        EXPECT_LT((mirror.displacement(d) - dSlow).norm(), 1e-13);
    }
    EXPECT_NEAR(mirror.distance(mirror.point(points[1])), -mirror.distance(points[1]), 1e-14);
}


// * * * * * * * * * * * * * * * BoundaryCentres * * * * * * * * * * * * * //

TEST(BoundaryCentres, ShortestEdgesInThePlane)
{
    // A 2D strip of thickness 0.01: the thickness is no edge in the plane
    const rbfq::BoundarySurface s(strip(3, 0, 0.01, 0.5));
    const std::vector<double> h2 = rbfq::BoundaryCentres::shortestEdges
    (
        s.points(), s.faces(), rbfq::MotionPlane(2)
    );
    for (const double h : h2)
    {
        EXPECT_EQ(h, 0.5);
    }
    const std::vector<double> h3 = rbfq::BoundaryCentres::shortestEdges
    (
        s.points(), s.faces(), rbfq::MotionPlane()
    );
    for (const double h : h3)
    {
        EXPECT_EQ(h, 0.01);
    }
}


TEST(BoundaryCentres, DuplicatesRemovedMovingFirstSameOrderAnyInput)
{
    // A moving strip at y = 0 and static points, one on the strip's end
    // (x = 0, y = 0): that position is the moving patch's centre
    const std::vector<rbfq::BoundarySurface> moving(1, strip(2, 0, 1));
    rbfq::PointArray st(3, 3);
    st << 0, 0, 0,
          0, 5, 0,
          1, 5, 0;
    const std::vector<double> hs(3, 1.0);
    const rbfq::BoundaryCentres c
    (
        moving, st, hs, rbfq::MotionPlane(2), rbfq::MirrorPlane(), 1e-9
    );
    // 2D: 3 in-plane positions of the strip, 2 static ones left
    ASSERT_EQ(c.size(), 5);
    int nStatic = 0;
    for (int k = 0; k < c.size(); ++k)
    {
        const auto& src = c.sources()[k];
        EXPECT_EQ(c.positions()(k, 2), 0);
        if (src.moving < 0)
        {
            ++nStatic;
            EXPECT_EQ(c.positions()(k, 1), 5);
        }
        else
        {
            EXPECT_EQ(c.positions()(k, 0), moving[0].points()(src.point, 0));
        }
        EXPECT_FALSE(src.mirror);
    }
    EXPECT_EQ(nStatic, 2);
    EXPECT_EQ(c.bodies().size(), 5u);

    // The static points in another order (another decomposition): the
    // same centres in the same order
    rbfq::PointArray st2(3, 3);
    st2 << st.row(2), st.row(0), st.row(1);
    const rbfq::BoundaryCentres c2
    (
        moving, st2, hs, rbfq::MotionPlane(2), rbfq::MirrorPlane(), 1e-9
    );
    EXPECT_EQ(c2.positions(), c.positions());
}


TEST(BoundaryCentres, MirroredAndMergedNearThePlane)
{
    // A strip at y = 1 (z from 0 to 1, x from 0 to 2) mirrored across
    // x = 0: its points at x = 0 are on the plane and have no image; one
    // static point 1e-6 off the plane (spacing 1: merged with its image)
    const std::vector<rbfq::BoundarySurface> moving(1, strip(2, 1, 1));
    rbfq::PointArray st(1, 3);
    st << 1e-6, 4, 0;
    const rbfq::MirrorPlane mirror(rbfq::Vec3(1, 0, 0), rbfq::Vec3::Zero());
    const rbfq::BoundaryCentres c
    (
        moving, st, std::vector<double>(1, 1.0), rbfq::MotionPlane(),
        mirror, 1e-9
    );
    // 6 moving points, 4 images, 1 static (its image merged)
    EXPECT_EQ(c.size(), 11);
    EXPECT_EQ(c.nMerged(), 1);

    // Every image's position is the mirror image of its source's
    std::set<std::array<double, 3>> own, images;
    int nMirror = 0;
    for (int k = 0; k < c.size(); ++k)
    {
        const auto& src = c.sources()[k];
        if (src.mirror)
        {
            ++nMirror;
            const rbfq::Vec3 x(moving[0].points().row(src.point).transpose());
            EXPECT_EQ(c.positions().row(k), mirror.point(x).transpose());
        }
    }
    EXPECT_EQ(nMirror, 4);
}


TEST(BoundaryCentres, MotionsOfSourcesImagesAndStatic)
{
    const std::vector<rbfq::BoundarySurface> moving(1, strip(1, 1, 1));
    rbfq::PointArray st(1, 3);
    st << 0.5, 7, 0.5;
    const rbfq::MirrorPlane mirror(rbfq::Vec3(0, 1, 0), rbfq::Vec3::Zero());
    const rbfq::BoundaryCentres c
    (
        moving, st, std::vector<double>(1, 1.0), rbfq::MotionPlane(),
        mirror, 1e-9
    );
    ASSERT_EQ(c.size(), 10);   // 4 points, 4 images, static and its image

    const rbfq::RigidMotion m = rbfqTest::turnAbout
    (
        rbfq::Vec3(0, 1, 0), rbfq::Vec3(0, 0, 1), 0.3
    );
    std::vector<std::vector<rbfq::RigidMotion>> sm(1);
    std::vector<rbfq::PointArray> sd(1, rbfq::PointArray(4, 3));
    for (int i = 0; i < 4; ++i)
    {
        sm[0].push_back(m);
        sd[0].row(i) = m.displacement(moving[0].points().row(i).transpose()).transpose();
    }
    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    c.motions(sd, sm, disp, motions);
    ASSERT_EQ(disp.rows(), 10);
    for (int k = 0; k < c.size(); ++k)
    {
        const auto& src = c.sources()[k];
        const rbfq::Vec3 x(c.positions().row(k).transpose());
        const rbfq::Vec3 d(disp.row(k).transpose());
        if (src.moving < 0)
        {
            EXPECT_EQ(d, rbfq::Vec3::Zero());
            EXPECT_EQ(motions[k].translation, rbfq::Vec3::Zero());
            continue;
        }
        // Each centre's rigid motion moves it by its displacement
        EXPECT_LT((motions[k].displacement(x) - d).norm(), 1e-13);
        if (src.mirror)
        {
            EXPECT_NEAR(d[1], -sd[0](src.point, 1), 1e-14);
        }
    }

    // Motions that do not fit the surfaces
    sm[0].pop_back();
    EXPECT_THROW(c.motions(sd, sm, disp, motions), rbfq::Error);
}


TEST(BoundaryCentres, TwoDMotionsApplyToProjectedCentres)
{
    // A strip of thickness 0.1 off z = 0 (z from 0.4 to 0.5) turned about
    // z: each in-plane centre's motion moves it as its point moves in x, y
    rbfq::BoundarySurface s0(strip(2, 1, 0.1));
    rbfq::PointArray p(s0.points());
    p.col(2).array() += 0.4;
    const std::vector<rbfq::BoundarySurface> moving
    (
        1, rbfq::BoundarySurface(p, s0.faces())
    );
    const rbfq::MotionPlane plane(2);
    const rbfq::BoundaryCentres c
    (
        moving, rbfq::PointArray(0, 3), std::vector<double>(), plane,
        rbfq::MirrorPlane(), 1e-9
    );
    ASSERT_EQ(c.size(), 3);

    const rbfq::RigidMotion m = rbfqTest::turnAbout
    (
        rbfq::Vec3(-1, 0, 0.2), rbfq::Vec3(0, 0, 1), 0.4
    );
    std::vector<std::vector<rbfq::RigidMotion>> sm(1, std::vector<rbfq::RigidMotion>(6, m));
    std::vector<rbfq::PointArray> sd(1, rbfq::PointArray(6, 3));
    for (int i = 0; i < 6; ++i)
    {
        sd[0].row(i) = plane.point(m.displacement(p.row(i).transpose())).transpose();
    }
    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    c.motions(sd, sm, disp, motions);
    for (int k = 0; k < c.size(); ++k)
    {
        const rbfq::Vec3 x(c.positions().row(k).transpose());
        EXPECT_LT((motions[k].displacement(x) - disp.row(k).transpose()).norm(), 1e-13);
        EXPECT_EQ(motions[k].translation[2], 0);
    }
}
