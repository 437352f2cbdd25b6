// Unit tests: rbfq::HybridBlend, the thesis's blend of the closest boundary
// point's rigid motion with the RBF displacement

#include "HybridBlend.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace
{

using rbfqTest::randomCloud;

std::vector<rbfq::RigidMotion> randomMotions(int n, unsigned seed)
{
    std::mt19937 gen(seed);
    std::normal_distribution<double> g(0, 1);
    std::vector<rbfq::RigidMotion> m;
    for (int i = 0; i < n; ++i)
    {
        m.push_back
        (
            rbfq::RigidMotion
            (
                Eigen::Quaterniond(g(gen), g(gen), g(gen), g(gen)),
                rbfq::Vec3(g(gen), g(gen), g(gen))
            )
        );
    }
    return m;
}

} // End anonymous namespace


TEST(HybridBlend, ClosestPointsAndDistancesAgainstBruteForce)
{
    const rbfq::PointArray b = randomCloud(300, 1, -1, 1);
    const rbfq::PointArray x = randomCloud(400, 2, -2, 2);
    const rbfq::HybridBlend blend(b, x);
    ASSERT_EQ(blend.size(), 400);
    ASSERT_EQ(blend.nBoundary(), 300);

    double dMax = 0;
    for (int i = 0; i < x.rows(); ++i)
    {
        int best = -1;
        double bestD = 1e300;
        for (int j = 0; j < b.rows(); ++j)
        {
            const double d = (b.row(j) - x.row(i)).norm();
            if (d < bestD) { bestD = d; best = j; }
        }
        EXPECT_EQ(blend.closest(i), best);
        EXPECT_NEAR(blend.distance(i), bestD, 1e-14);
        dMax = std::max(dMax, bestD);
    }
    EXPECT_NEAR(blend.localMaxDistance(), dMax, 1e-14);
}


TEST(HybridBlend, BoundaryPointsFollowTheirRigidMotion)
{
    const rbfq::PointArray b = randomCloud(50, 3, -1, 1);
    // The points to move include all boundary points
    rbfq::PointArray x(60, 3);
    x.topRows(50) = b;
    x.bottomRows(10) = randomCloud(10, 4, -1, 1);
    const std::vector<rbfq::RigidMotion> m = randomMotions(50, 5);

    rbfq::HybridBlend blend(b, x);
    const rbfq::PointArray rbf = 1e3*randomCloud(60, 6, -1, 1);
    const char* const names[4] =
        {"Gaussian", "exponential", "WendlandC0", "WendlandC2"};
    for (int k = 0; k < 4; ++k)
    {
        const std::unique_ptr<rbfq::Weight> w = rbfq::Weight::New
        (
            names[k], rbfq::WeightParameters(3, blend.localMaxDistance())
        );
        blend.setWeight(*w);
        rbfq::PointArray disp;
        blend.apply(m, rbf, disp);
        ASSERT_EQ(disp.rows(), 60);
        for (int i = 0; i < 50; ++i)
        {
            EXPECT_EQ(blend.closest(i), i);
            EXPECT_EQ(blend.distance(i), 0.0);
            EXPECT_EQ(blend.weight(i), 1.0);
            const rbfq::Vec3 x0 = b.row(i).transpose();
            const rbfq::Vec3 expected =
                m[i].rotation.toRotationMatrix()*x0 + m[i].translation - x0;
            EXPECT_NEAR((disp.row(i).transpose() - expected).norm(), 0, 1e-12);
        }
    }
}


TEST(HybridBlend, FarAwayTheRbfRules)
{
    rbfq::PointArray b(2, 3);
    b << 0, 0, 0,  1, 0, 0;
    rbfq::PointArray x(2, 3);
    x << 0, 10, 0,  20, 0, 0;
    const std::vector<rbfq::RigidMotion> m = randomMotions(2, 7);
    rbfq::PointArray rbf(2, 3);
    rbf << 0.1, 0.2, 0.3,  -1, 2, -3;

    rbfq::HybridBlend blend(b, x);
    blend.setWeight(*rbfq::Weight::New("Gaussian", rbfq::WeightParameters(1)));
    EXPECT_LT(blend.weight(0), 1e-40);
    rbfq::PointArray disp;
    blend.apply(m, rbf, disp);
    EXPECT_NEAR((disp - rbf).norm(), 0, 1e-12);

    // Wendland: the farthest point (d = d_max) gets exactly the RBF value
    blend.setWeight
    (
        *rbfq::Weight::New
        (
            "WendlandC2", rbfq::WeightParameters(1, blend.localMaxDistance())
        )
    );
    EXPECT_EQ(blend.weight(1), 0.0);
    EXPECT_GT(blend.weight(0), 0.0);
    blend.apply(m, rbf, disp);
    EXPECT_EQ(disp.row(1), rbf.row(1));
}


TEST(HybridBlend, TheWeightMultipliesTheQuaternionMotion)
{
    // One boundary point at the origin moving by (1, 0, 0), RBF (0, 1, 0):
    // the blend must be (w, 1 - w, 0), not (1 - w, w, 0)
    rbfq::PointArray b(1, 3);
    b << 0, 0, 0;
    rbfq::PointArray x(1, 3);
    x << 0, 0, 1;
    std::vector<rbfq::RigidMotion> m
    (
        1, rbfq::RigidMotion(Eigen::Quaterniond::Identity(), rbfq::Vec3(1, 0, 0))
    );
    rbfq::PointArray rbf(1, 3);
    rbf << 0, 1, 0;

    rbfq::HybridBlend blend(b, x);
    blend.setWeight(*rbfq::Weight::New("exponential", rbfq::WeightParameters(0.5)));
    const double w = std::exp(-0.5);
    EXPECT_NEAR(blend.weight(0), w, 1e-15);

    rbfq::PointArray disp;
    blend.apply(m, rbf, disp);
    EXPECT_NEAR(disp(0, 0), w, 1e-15);
    EXPECT_NEAR(disp(0, 1), 1 - w, 1e-15);
    EXPECT_NEAR(disp(0, 2), 0, 1e-15);

    // A rotation: delta_q = Q x0 Q* + T - x0 of the CLOSEST point's motion,
    // applied to the point's own position (not the boundary point's)
    m[0] = rbfq::RigidMotion
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(0.5*3.14159265358979323846, rbfq::Vec3(1, 0, 0))),
        rbfq::Vec3(0, 0, 0.5)
    );
    blend.apply(m, rbf, disp);
    // x0 = (0,0,1) turned a quarter about x: (0,-1,0); + T: (0,-1,0.5)
    const rbfq::Vec3 dq(0, -1, -0.5);
    EXPECT_NEAR((disp.row(0).transpose() - (w*dq + (1 - w)*rbfq::Vec3(0, 1, 0))).norm(), 0, 1e-15);
}


TEST(HybridBlend, GeneralBlendAgainstDirectFormula)
{
    const rbfq::PointArray b = randomCloud(40, 8, -1, 1);
    const rbfq::PointArray x = randomCloud(100, 9, -3, 3);
    const std::vector<rbfq::RigidMotion> m = randomMotions(40, 10);
    const rbfq::PointArray rbf = randomCloud(100, 11, -1, 1);

    rbfq::HybridBlend blend(b, x);
    const rbfq::WeightParameters p(0.7, blend.localMaxDistance());
    const std::unique_ptr<rbfq::Weight> w = rbfq::Weight::New("WendlandC0", p);
    blend.setWeight(*w);
    rbfq::PointArray disp;
    blend.apply(m, rbf, disp);

    for (int i = 0; i < x.rows(); ++i)
    {
        const int c = blend.closest(i);
        const rbfq::Vec3 x0 = x.row(i).transpose();
        const double d = (b.row(c).transpose() - x0).norm();
        const double xi = d/p.maxDistance;
        const double wi = (1 - xi)*(1 - xi);
        EXPECT_NEAR(blend.weight(i), wi, 1e-14);
        const rbfq::Vec3 dq =
            m[c].rotation.toRotationMatrix()*x0 + m[c].translation - x0;
        const rbfq::Vec3 expected = wi*dq + (1 - wi)*rbf.row(i).transpose();
        EXPECT_NEAR((disp.row(i).transpose() - expected).norm(), 0, 1e-12);
    }
}


TEST(HybridBlend, GapFactorKnownValues)
{
    // g(t) = (1 - t)^2 (1 + 2 t), t = s/(1/3) clipped to [0, 1]
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(0), 1.0);
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(1.0/3.0), 0.0);
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(0.5), 0.0);
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(1), 0.0);
    EXPECT_NEAR(rbfq::HybridBlend::gapFactorOf(1.0/6.0), 0.5, 1e-15);
    EXPECT_NEAR(rbfq::HybridBlend::gapFactorOf(1.0/12.0), 0.84375, 1e-15);
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(-1), 1.0);
    EXPECT_EQ(rbfq::HybridBlend::gapFactorOf(2), 0.0);
}


TEST(HybridBlend, GapAwareBlendAgainstBruteForce)
{
    // Boundary points of two moving bodies (0, 1) and a fixed wall (-1);
    // for every point, by brute force: d1 to the closest boundary point,
    // d2 to the closest one of any other label, w = w(d1) g(3 d1/d2), and
    // w = 0 where the closest point is on the fixed wall (the RBF alone)
    const rbfq::PointArray b = randomCloud(90, 21, -1, 1);
    std::vector<int> bodies(90);
    for (int j = 0; j < 90; ++j)
    {
        // Three slabs along x: a fixed wall and two bodies, so that points
        // inside a body's slab are well within its share of the gap
        bodies[j] = b(j, 0) < -1.0/3 ? -1 : (b(j, 0) < 1.0/3 ? 0 : 1);
    }
    const rbfq::PointArray x = randomCloud(300, 22, -1.5, 1.5);
    const std::vector<rbfq::RigidMotion> m = randomMotions(90, 23);
    const rbfq::PointArray rbf = randomCloud(300, 24, -1, 1);

    rbfq::HybridBlend blend(b, x, bodies);
    const std::unique_ptr<rbfq::Weight> w =
        rbfq::Weight::New("Gaussian", rbfq::WeightParameters(2));
    blend.setWeight(*w);
    rbfq::PointArray disp;
    blend.apply(m, rbf, disp);

    int onWall = 0, between = 0;
    for (int i = 0; i < x.rows(); ++i)
    {
        const rbfq::Vec3 x0 = x.row(i).transpose();
        int c = -1;
        double d1 = 1e300;
        for (int j = 0; j < b.rows(); ++j)
        {
            const double d = (b.row(j).transpose() - x0).norm();
            if (d < d1) { d1 = d; c = j; }
        }
        double d2 = 1e300;
        for (int j = 0; j < b.rows(); ++j)
        {
            if (bodies[j] != bodies[c])
            {
                d2 = std::min(d2, (b.row(j).transpose() - x0).norm());
            }
        }
        double wi = 0;
        if (bodies[c] >= 0)
        {
            const double s = std::min(3*d1/d2, 1.0);
            wi = std::exp(-4*d1*d1)*(1 - s)*(1 - s)*(1 + 2*s);
            between += wi > 0;
        }
        else
        {
            ++onWall;
        }
        ASSERT_EQ(blend.closest(i), c);
        EXPECT_NEAR(blend.weight(i), wi, 1e-13) << i;
        const rbfq::Vec3 expected =
            wi*m[c].displacement(x0) + (1 - wi)*rbf.row(i).transpose();
        EXPECT_NEAR((disp.row(i).transpose() - expected).norm(), 0, 1e-12);
        if (bodies[c] < 0)
        {
            EXPECT_EQ(disp.row(i), rbf.row(i));
        }
    }
    EXPECT_GT(onWall, 50);
    EXPECT_GT(between, 25);
}


TEST(HybridBlend, Errors)
{
    const rbfq::PointArray b = randomCloud(5, 12, -1, 1);
    const rbfq::PointArray x = randomCloud(7, 13, -1, 1);
    rbfq::HybridBlend blend(b, x);
    rbfq::PointArray disp;
    const std::vector<rbfq::RigidMotion> m = randomMotions(5, 14);
    const rbfq::PointArray rbf = rbfq::PointArray::Zero(7, 3);

    EXPECT_THROW(blend.apply(m, rbf, disp), rbfq::InputError);   // no weight
    blend.setWeight(*rbfq::Weight::New("Gaussian", rbfq::WeightParameters()));
    EXPECT_NO_THROW(blend.apply(m, rbf, disp));
    EXPECT_THROW(blend.apply(randomMotions(4, 1), rbf, disp), rbfq::InputError);
    EXPECT_THROW(blend.apply(m, rbfq::PointArray::Zero(6, 3), disp), rbfq::InputError);

    EXPECT_THROW(rbfq::HybridBlend(rbfq::PointArray(0, 3), x), rbfq::InputError);

    // No points here (a processor without any): fine
    rbfq::HybridBlend none(b, rbfq::PointArray(0, 3));
    EXPECT_EQ(none.localMaxDistance(), 0.0);
    none.setWeight(*rbfq::Weight::New("Gaussian", rbfq::WeightParameters()));
    none.apply(m, rbfq::PointArray(0, 3), disp);
    EXPECT_EQ(disp.rows(), 0);
}
