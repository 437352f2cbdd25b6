// Unit tests: rbfq::MeshMotion, the per-step computation (RBF and hybrid)

#include "MeshMotion.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{

// Centres on two concentric circles (inner "body", outer fixed contour) in
// the plane z = 0, points to move in between
void ringCase(rbfq::PointArray& centres, rbfq::PointArray& points)
{
    const int nInner = 40, nOuter = 60;
    centres.resize(nInner + nOuter, 3);
    for (int i = 0; i < nInner; ++i)
    {
        const double t = 2*M_PI*i/nInner;
        centres.row(i) << std::cos(t), 0.5*std::sin(t), 0;
    }
    for (int i = 0; i < nOuter; ++i)
    {
        const double t = 2*M_PI*i/nOuter;
        centres.row(nInner + i) << 6*std::cos(t), 6*std::sin(t), 0;
    }
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> r(1.5, 5.5), a(0, 2*M_PI);
    points.resize(200, 3);
    for (int i = 0; i < points.rows(); ++i)
    {
        const double rr = r(gen), aa = a(gen);
        points.row(i) << rr*std::cos(aa), rr*std::sin(aa), 0;
    }
}

rbfq::MeshMotion::Settings settings2D(const std::string& method)
{
    rbfq::MeshMotion::Settings s;
    s.method = method;
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 14;
    s.rbf.polynomialDirections[2] = false;
    s.weight = "Gaussian";
    s.weightParameters.shapeParameter = 1;
    return s;
}

} // End anonymous namespace


TEST(MeshMotion, MethodNames)
{
    const std::vector<std::string> names(rbfq::MeshMotion::methodNames());
    for (const char* m : {"rbf", "hybrid", "rigidMotionRbf"})
    {
        EXPECT_NE(std::find(names.begin(), names.end(), m), names.end()) << m;
    }
    rbfq::PointArray centres, points;
    ringCase(centres, points);
    try
    {
        rbfq::MeshMotion bad(centres, points, settings2D("quaternion"));
        FAIL() << "unknown method accepted";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "method");
        EXPECT_NE(std::string(e.what()).find("hybrid"), std::string::npos);
        EXPECT_NE
        (
            std::string(e.what()).find("rigidMotionRbf"), std::string::npos
        );
    }
}


TEST(MeshMotion, RbfWithPolynomialTranslatesRigidly)
{
    rbfq::PointArray centres, points;
    ringCase(centres, points);
    rbfq::MeshMotion::Settings s = settings2D("rbf");
    s.rbf.polynomial = true;
    rbfq::MeshMotion motion(centres, points, s);
    motion.setMaxDistance(motion.localMaxDistance());

    const rbfq::Vec3 t(0.3, -0.2, 0);
    rbfq::PointArray d(centres.rows(), 3);
    for (int i = 0; i < d.rows(); ++i) d.row(i) = t.transpose();
    std::vector<rbfq::RigidMotion> rm
    (
        centres.rows(), rbfq::RigidMotion(Eigen::Quaterniond::Identity(), t)
    );

    rbfq::PointArray out;
    rbfq::MeshMotion::Timings timings;
    motion.solve(d, rm, out, timings);
    ASSERT_EQ(out.rows(), points.rows());
    for (int i = 0; i < out.rows(); ++i)
    {
        EXPECT_NEAR((out.row(i).transpose() - t).norm(), 0, 1e-10);
    }
}


TEST(MeshMotion, HybridIsRigidWhereAllCentresMoveRigidly)
{
    // Every centre carries the same rigid motion and its displacement: the
    // closest-point motion is then that rigid motion everywhere, and the
    // hybrid tends to it where w -> 1 (close to the centres)
    rbfq::PointArray centres, points;
    ringCase(centres, points);
    // Points very close to inner centres
    rbfq::PointArray near(centres.rows(), 3);
    for (int i = 0; i < near.rows(); ++i)
    {
        near.row(i) = centres.row(i)*(1 + 1e-9);
    }
    rbfq::MeshMotion::Settings s = settings2D("hybrid");
    rbfq::MeshMotion motion(centres, near, s);
    motion.setMaxDistance(motion.localMaxDistance());

    const rbfq::RigidMotion R
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, rbfq::Vec3::UnitZ())),
        rbfq::Vec3(0.1, 0.2, 0)
    );
    rbfq::PointArray d(centres.rows(), 3);
    for (int i = 0; i < d.rows(); ++i)
    {
        d.row(i) = R.displacement(centres.row(i).transpose()).transpose();
    }
    std::vector<rbfq::RigidMotion> rm(centres.rows(), R);

    rbfq::PointArray out;
    rbfq::MeshMotion::Timings timings;
    motion.solve(d, rm, out, timings);
    for (int i = 0; i < out.rows(); ++i)
    {
        const rbfq::Vec3 expect = R.displacement(near.row(i).transpose());
        EXPECT_NEAR((out.row(i).transpose() - expect).norm(), 0, 1e-7);
    }
}


TEST(MeshMotion, HybridBlendsTowardsRbfFarFromWalls)
{
    // With a very sharp weight the hybrid equals the plain RBF away from
    // the centres; with a very flat one it equals the closest-point motion
    rbfq::PointArray centres, points;
    ringCase(centres, points);

    const rbfq::RigidMotion R
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(0.5, rbfq::Vec3::UnitZ())),
        rbfq::Vec3::Zero()
    );
    const int nInner = 40;
    rbfq::PointArray d(centres.rows(), 3);
    std::vector<rbfq::RigidMotion> rm(centres.rows());
    for (int i = 0; i < d.rows(); ++i)
    {
        if (i < nInner)
        {
            d.row(i) = R.displacement(centres.row(i).transpose()).transpose();
            rm[i] = R;
        }
        else
        {
            d.row(i).setZero();
            rm[i] = rbfq::RigidMotion::identity();
        }
    }

    rbfq::MeshMotion plain(centres, points, settings2D("rbf"));
    rbfq::PointArray rbfOut;
    rbfq::MeshMotion::Timings timings;
    plain.solve(d, rm, rbfOut, timings);

    rbfq::MeshMotion::Settings sharp = settings2D("hybrid");
    sharp.weightParameters.shapeParameter = 1e3;
    rbfq::MeshMotion hs(centres, points, sharp);
    hs.setMaxDistance(hs.localMaxDistance());
    rbfq::PointArray sharpOut;
    hs.solve(d, rm, sharpOut, timings);

    rbfq::MeshMotion::Settings flat = settings2D("hybrid");
    flat.weightParameters.shapeParameter = 1e-9;
    rbfq::MeshMotion hf(centres, points, flat);
    hf.setMaxDistance(hf.localMaxDistance());
    rbfq::PointArray flatOut;
    hf.solve(d, rm, flatOut, timings);

    rbfq::PointSearch search(centres);
    for (int i = 0; i < points.rows(); ++i)
    {
        const rbfq::Vec3 x = points.row(i).transpose();
        EXPECT_NEAR((sharpOut.row(i) - rbfOut.row(i)).norm(), 0, 1e-12);
        const int c = search.nearest(x).first;
        EXPECT_NEAR
        (
            (flatOut.row(i).transpose() - rm[c].displacement(x)).norm(),
            0,
            1e-8
        );
    }
}
