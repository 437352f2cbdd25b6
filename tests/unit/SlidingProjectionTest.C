// Unit tests: rbfq::SlidingProjection, the projection of a point's moves on
// the directions the planes it must stay in leave free

#include "SlidingProjection.H"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <random>

namespace
{

//- The slow way: P removes every normal, keeps what is orthogonal to all
//  of them, and is an orthogonal projection (symmetric, idempotent)
void expectProjection
(
    const Eigen::Matrix3d& P,
    const std::vector<rbfq::Vec3>& normals,
    const int freeDirections
)
{
    EXPECT_LT((P - P.transpose()).norm(), 1e-14);
    EXPECT_LT((P*P - P).norm(), 1e-14);
    EXPECT_NEAR(P.trace(), freeDirections, 1e-14);
    for (const rbfq::Vec3& n : normals)
    {
        EXPECT_LT((P*n).norm(), 1e-14);
    }
}

} // End anonymous namespace


TEST(SlidingProjection, OnePlaneTwoPlanesThreePlanes)
{
    const rbfq::Vec3 a(rbfq::Vec3(1, 2, 0.5).normalized());
    const rbfq::Vec3 b(rbfq::Vec3(-0.3, 0.1, 1).normalized());
    const rbfq::Vec3 c(rbfq::Vec3(0.2, -1, 0.4).normalized());

    EXPECT_EQ(rbfq::SlidingProjection::fromNormals({}), Eigen::Matrix3d::Identity());

    const Eigen::Matrix3d P1 = rbfq::SlidingProjection::fromNormals({a});
    EXPECT_LT((P1 - (Eigen::Matrix3d::Identity() - a*a.transpose())).norm(), 1e-15);
    expectProjection(P1, {a}, 2);

    // Two planes: along the line where they meet
    const Eigen::Matrix3d P2 = rbfq::SlidingProjection::fromNormals({a, b});
    expectProjection(P2, {a, b}, 1);
    const rbfq::Vec3 t(a.cross(b).normalized());
    EXPECT_LT((P2*t - t).norm(), 1e-14);

    // Three: fixed
    const Eigen::Matrix3d P3 = rbfq::SlidingProjection::fromNormals({a, b, c});
    EXPECT_LT(P3.norm(), 1e-14);
}


TEST(SlidingProjection, DependentNormalsAddNothing)
{
    // The same plane twice (two patches in one plane, normals a hair
    // apart): one plane; two planes and one between them: two
    const rbfq::Vec3 a(0, 0, 1);
    const rbfq::Vec3 a2(rbfq::Vec3(1e-5, 0, 1).normalized());
    const Eigen::Matrix3d P = rbfq::SlidingProjection::fromNormals({a, a2});
    EXPECT_EQ(P, rbfq::SlidingProjection::fromNormals({a}));

    const rbfq::Vec3 b(1, 0, 0);
    const rbfq::Vec3 ab(rbfq::Vec3(1, 0, 1).normalized());
    expectProjection(rbfq::SlidingProjection::fromNormals({a, b, ab}), {a, b}, 1);
}
