// Unit tests: the rotation taper of rigidMotionRbf (RotationTaper), alone
// and inside the method

#include "MeshMotion.H"
#include "RigidMotionRbfMethod.H"
#include "RotationTaper.H"

#include "turnAbout.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace
{

using rbfqTest::deg;
using rbfqTest::AngleAxis;
using rbfqTest::turnAbout;

// A slat and a main element: a small ellipse (body 0, 32 centres) whose
// trailing end is `gap` from the nose of a long fixed one (body -1, 96
// centres), and a fixed outer circle of radius 10 (body -1), in z = 0
void slatAndMain
(
    double gap,
    rbfq::PointArray& centres,
    std::vector<int>& body
)
{
    const int ns = 32, nm = 96, no = 64;
    centres.resize(ns + nm + no, 3);
    body.assign(centres.rows(), -1);
    for (int i = 0; i < ns; ++i)
    {
        const double t = 2*M_PI*i/ns;
        centres.row(i) << -0.15 + 0.15*std::cos(t), 0.03*std::sin(t), 0;
        body[i] = 0;
    }
    for (int i = 0; i < nm; ++i)
    {
        const double t = 2*M_PI*i/nm;
        centres.row(ns + i) << gap + 0.5 - 0.5*std::cos(t), 0.06*std::sin(t), 0;
    }
    for (int i = 0; i < no; ++i)
    {
        const double t = 2*M_PI*i/no;
        centres.row(ns + nm + i) << 10*std::cos(t), 10*std::sin(t), 0;
    }
}

rbfq::MeshMotion::Settings settings2D(double taper)
{
    rbfq::MeshMotion::Settings s;
    s.method = "rigidMotionRbf";
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 2;
    s.rbf.polynomial = true;
    s.rbf.polynomialDirections[2] = false;
    s.rotationTaper = taper;
    return s;
}

// Displacements and motions: body 0 by m, the rest fixed
void moveBody0
(
    const rbfq::PointArray& centres,
    const std::vector<int>& body,
    const rbfq::RigidMotion& m,
    rbfq::PointArray& disp,
    std::vector<rbfq::RigidMotion>& motions
)
{
    disp.resize(centres.rows(), 3);
    motions.assign(centres.rows(), rbfq::RigidMotion::identity());
    for (int i = 0; i < centres.rows(); ++i)
    {
        if (body[i] == 0)
        {
            motions[i] = m;
        }
        disp.row(i) =
            motions[i].displacement(centres.row(i).transpose()).transpose();
    }
}

// Points on a grid around the two bodies (not on them)
rbfq::PointArray gridAround()
{
    std::vector<rbfq::Vec3> p;
    for (int i = 0; i <= 60; ++i)
    {
        for (int j = 0; j <= 40; ++j)
        {
            const rbfq::Vec3 x(-3 + 7.0*i/60, -2 + 4.0*j/40, 0);
            const bool inSlat =
                std::pow((x[0] + 0.15)/0.16, 2) + std::pow(x[1]/0.04, 2) < 1;
            const bool inMain = x[0] > -0.01 && x[0] < 1.1 && std::abs(x[1]) < 0.07;
            if (!inSlat && !inMain)
            {
                p.push_back(x);
            }
        }
    }
    rbfq::PointArray a(p.size(), 3);
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        a.row(k) = p[k].transpose();
    }
    return a;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * RotationTaper  * * * * * * * * * * * * * * //

TEST(RotationTaper, KnownShareAtHalfTheLength)
{
    // Two centres of two bodies 0.25 apart, taper length 0.5:
    // s(1/2) = 1/4 (3 - 1) = 1/2, so a full mismatch keeps half the turn
    rbfq::PointArray c(2, 3);
    c << 0, 0, 0,
         0.25, 0, 0;
    const rbfq::RotationTaper taper(c, std::vector<int>({0, 1}), 0.5);
    std::vector<double> alpha;
    taper.shares
    (
        std::vector<rbfq::Vec3>({rbfq::Vec3(0, 0, 0.5), rbfq::Vec3::Zero()}),
        alpha
    );
    EXPECT_NEAR(alpha[0], 0.5, 1e-15);
    EXPECT_NEAR(alpha[1], 0.5, 1e-15);

    // Half a degree of difference counts half: 1 - 0.5*0.5
    taper.shares
    (
        std::vector<rbfq::Vec3>
        ({rbfq::Vec3(0, 0, 0.5*deg), rbfq::Vec3::Zero()}),
        alpha
    );
    EXPECT_NEAR(alpha[0], 0.75, 1e-14);
}


TEST(RotationTaper, BodiesTurningAlikeOrFarApartKeepTheirRotation)
{
    rbfq::PointArray c;
    std::vector<int> body;
    slatAndMain(0.01, c, body);
    const rbfq::RotationTaper taper(c, body, 0.2);
    std::vector<rbfq::Vec3> omega(c.rows(), rbfq::Vec3(0, 0, 0.4));
    std::vector<double> alpha;
    taper.shares(omega, alpha);
    for (double a : alpha)
    {
        EXPECT_EQ(a, 1.0);
    }

    // The slat turning alone: its tail (near the main element) is tapered
    // to nearly 0, its nose (0.3 from the main element) not at all
    for (int i = 0; i < c.rows(); ++i)
    {
        omega[i] = body[i] == 0 ? rbfq::Vec3(0, 0, 0.4) : rbfq::Vec3::Zero();
    }
    taper.shares(omega, alpha);
    EXPECT_LT(alpha[0], 0.01);
    EXPECT_EQ(alpha[16], 1.0);
    for (double a : alpha)
    {
        EXPECT_GE(a, 0.0);
        EXPECT_LE(a, 1.0);
    }
}


TEST(RotationTaper, LengthZeroIsNoTaper)
{
    rbfq::PointArray c;
    std::vector<int> body;
    slatAndMain(0.01, c, body);
    const rbfq::RotationTaper taper(c, body, 0);
    std::vector<rbfq::Vec3> omega(c.rows(), rbfq::Vec3::Zero());
    omega[0] = rbfq::Vec3(0, 0, 1);
    std::vector<double> alpha;
    taper.shares(omega, alpha);
    EXPECT_EQ(alpha[0], 1.0);
    EXPECT_THROW(rbfq::RotationTaper(c, std::vector<int>(3, 0), 1), std::exception);
}


// * * * * * * * * * * * * * rigidMotionRbf with it * * * * * * * * * * * * //

TEST(RotationTaper, MethodStillExactAtTheCentres)
{
    rbfq::PointArray c;
    std::vector<int> body;
    slatAndMain(0.01, c, body);
    rbfq::MeshMotion motion(c, c, settings2D(0.2), body);
    rbfq::PointArray disp, out;
    std::vector<rbfq::RigidMotion> motions;
    moveBody0
    (
        c, body, turnAbout(rbfq::Vec3(-0.1, -0.02, 0), rbfq::Vec3(0, 0, 1), 25*deg),
        disp, motions
    );
    rbfq::MeshMotion::Timings timings;
    motion.solve(disp, motions, out, timings);
    EXPECT_LT((out - disp).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_GT(disp.cwiseAbs().maxCoeff(), 0.05);
}


TEST(RotationTaper, NoFarFieldBlowUpAcrossATinyGap)
{
    // The slat turning 10 degrees about its own hinge, 0.005 from the
    // fixed main element.  Untapered, the rotation data jump across the
    // gap and the interpolated turn, times the lever arm, moves points
    // away from both bodies by several times what the rbf method's
    // interpolated displacements do (measured: 8.4 against 1.9 times the
    // largest boundary displacement); tapered, about as far as those
    // (2.4).
    rbfq::PointArray c;
    std::vector<int> body;
    slatAndMain(0.005, c, body);
    const rbfq::PointArray p(gridAround());
    const rbfq::RigidMotion m
    (
        turnAbout(rbfq::Vec3(-0.12, -0.01, 0), rbfq::Vec3(0, 0, 1), 10*deg)
    );
    double ratio[3];
    for (int k = 0; k < 3; ++k)
    {
        rbfq::MeshMotion::Settings s(settings2D(k == 2 ? 0.2 : 0));
        if (k == 0)
        {
            s.method = "rbf";
        }
        rbfq::MeshMotion motion(c, p, s, body);
        rbfq::PointArray disp, out;
        std::vector<rbfq::RigidMotion> motions;
        moveBody0(c, body, m, disp, motions);
        rbfq::MeshMotion::Timings timings;
        motion.solve(disp, motions, out, timings);
        double dMax = 0, pMax = 0;
        for (int i = 0; i < disp.rows(); ++i)
        {
            dMax = std::max(dMax, disp.row(i).norm());
        }
        for (int i = 0; i < out.rows(); ++i)
        {
            pMax = std::max(pMax, out.row(i).norm());
        }
        ratio[k] = pMax/dMax;
    }
    std::cout << "largest point displacement / largest boundary one: rbf "
        << ratio[0] << ", rigidMotionRbf untapered " << ratio[1]
        << ", tapered " << ratio[2] << "\n";
    EXPECT_GT(ratio[1], 3*ratio[0]);
    EXPECT_LT(ratio[2], 1.5*ratio[0]);
}


TEST(RotationTaper, ShiftedAndTurnedCaseGivesTheSameShares)
{
    rbfq::PointArray c;
    std::vector<int> body;
    slatAndMain(0.01, c, body);
    const Eigen::Matrix3d r(AngleAxis(0.7, rbfq::Vec3(0.2, 0.3, 1).normalized()));
    rbfq::PointArray c2(c.rows(), 3);
    for (int i = 0; i < c.rows(); ++i)
    {
        c2.row(i) = (r*c.row(i).transpose() + rbfq::Vec3(50, -20, 7)).transpose();
    }
    const rbfq::RotationTaper t1(c, body, 0.2), t2(c2, body, 0.2);
    std::vector<rbfq::Vec3> w1(c.rows(), rbfq::Vec3::Zero()), w2(w1);
    for (int i = 0; i < c.rows(); ++i)
    {
        if (body[i] == 0)
        {
            w1[i] = rbfq::Vec3(0, 0, 0.3);
            w2[i] = r*w1[i];
        }
    }
    std::vector<double> a1, a2;
    t1.shares(w1, a1);
    t2.shares(w2, a2);
    for (int i = 0; i < c.rows(); ++i)
    {
        EXPECT_NEAR(a1[i], a2[i], 1e-12);
    }
}
