// Unit tests: rbfq::largestNearestDistance and staticToMovingDistance (the
// default support radius) against brute force and known geometry

#include "HausdorffDistance.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

using rbfqTest::randomCloud;

// By brute force: max over from of min over to of |P(a) - P(b)|
double bruteLargestNearest
(
    const rbfq::PointArray& from,
    const rbfq::PointArray& to,
    const rbfq::PointProjection& projection
)
{
    double largest = 0;
    for (int i = 0; i < from.rows(); ++i)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int j = 0; j < to.rows(); ++j)
        {
            const rbfq::Vec3 a(from.row(i).transpose());
            const rbfq::Vec3 b(to.row(j).transpose());
            best = std::min
            (
                best,
                projection ? (projection(a) - projection(b)).norm() : (a - b).norm()
            );
        }
        largest = std::max(largest, best);
    }
    return largest;
}

// The meridional plane of a wedge about the x axis: (x, radius, 0)
rbfq::Vec3 meridional(const rbfq::Vec3& x)
{
    return rbfq::Vec3(x(0), std::hypot(x(1), x(2)), 0);
}

} // End anonymous namespace


TEST(HausdorffDistance, MatchesBruteForce)
{
    const rbfq::PointArray from(randomCloud(300, 11, -2, 2));
    const rbfq::PointArray to(randomCloud(200, 12, -0.5, 0.5));
    const double d = rbfq::largestNearestDistance(from, to);
    EXPECT_DOUBLE_EQ(d, bruteLargestNearest(from, to, rbfq::PointProjection()));
    EXPECT_GT(d, 1.0);      // a far corner of the large box

    // With a projection: the meridional plane, and a 2D case's plane
    const rbfq::PointProjection planeZ = [](const rbfq::Vec3& x)
    {
        return rbfq::Vec3(x(0), x(1), 0);
    };
    for (const rbfq::PointProjection& p : {rbfq::PointProjection(meridional), planeZ})
    {
        const double dp = rbfq::largestNearestDistance(from, to, p);
        EXPECT_DOUBLE_EQ(dp, bruteLargestNearest(from, to, p));
        EXPECT_LE(dp, d + 1e-12);    // both maps shorten every distance
    }
}


TEST(HausdorffDistance, KnownGeometryAndOrderIndependence)
{
    // Static points on a circle of radius 12 about the origin, moving
    // points on a segment of the x axis from -1 to 1: the farthest static
    // points are (0, +-12), at sqrt(12^2 + 0) from (0, 0)
    const int nc = 400;
    const int nm = 201;
    rbfq::PointArray centres(nc + nm, 3);
    std::vector<int> bodies(nc + nm);
    for (int i = 0; i < nc; ++i)
    {
        const double t = 2*M_PI*i/nc;
        centres.row(i) << 12*std::cos(t), 12*std::sin(t), 0.05;
        bodies[i] = -1;
    }
    for (int j = 0; j < nm; ++j)
    {
        centres.row(nc + j) << -1 + 2.0*j/(nm - 1), 0, -0.05;
        bodies[nc + j] = j % 2;     // two bodies: both count as moving
    }
    const rbfq::PointProjection planeZ = [](const rbfq::Vec3& x)
    {
        return rbfq::Vec3(x(0), x(1), 0);
    };
    EXPECT_NEAR(rbfq::staticToMovingDistance(centres, bodies, planeZ), 12, 1e-12);
    // Off the plane the thickness counts
    EXPECT_NEAR
    (
        rbfq::staticToMovingDistance(centres, bodies),
        std::sqrt(144 + 0.01),
        1e-12
    );

    // Any order of the centres gives the same distance, to the bit
    std::vector<int> order(nc + nm);
    for (int i = 0; i < nc + nm; ++i)
    {
        order[i] = i;
    }
    std::shuffle(order.begin(), order.end(), std::mt19937(5));
    rbfq::PointArray shuffled(nc + nm, 3);
    std::vector<int> shuffledBodies(nc + nm);
    for (int i = 0; i < nc + nm; ++i)
    {
        shuffled.row(i) = centres.row(order[i]);
        shuffledBodies[i] = bodies[order[i]];
    }
    EXPECT_EQ
    (
        rbfq::staticToMovingDistance(shuffled, shuffledBodies, planeZ),
        rbfq::staticToMovingDistance(centres, bodies, planeZ)
    );
}


TEST(HausdorffDistance, EmptyAndBadInput)
{
    const rbfq::PointArray some(randomCloud(5, 3));
    const rbfq::PointArray none(0, 3);
    EXPECT_EQ(rbfq::largestNearestDistance(none, some), 0);
    EXPECT_THROW(rbfq::largestNearestDistance(some, none), rbfq::InputError);

    // No static centre: 0 (the caller falls back); none moving: an error
    EXPECT_EQ(rbfq::staticToMovingDistance(some, std::vector<int>(5, 0)), 0);
    EXPECT_THROW
    (
        rbfq::staticToMovingDistance(some, std::vector<int>(5, -1)),
        rbfq::InputError
    );
    EXPECT_THROW
    (
        rbfq::staticToMovingDistance(some, std::vector<int>(4, 0)),
        rbfq::InputError
    );
}
