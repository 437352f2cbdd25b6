// Unit tests: rbfq::MeshMotion, the per-step computation (RBF and hybrid)

#include "MeshMotion.H"
#include "PointSearch.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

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


TEST(MeshMotion, HybridWeighsTheClosestRigidMotionByW)
{
    // The centres' rigid motions (B) differ from the motion their
    // displacements give the RBF (A), so the two parts of the blend differ
    // and w delta_q + (1 - w) delta_RBF is told from its mirror image: at
    // every point the hybrid is that formula, w = exp(-(eps d)^2) of the
    // brute-force distance d to the closest centre, delta_q the closest
    // centre's motion B at the point, delta_RBF the rbf method's result.
    rbfq::PointArray centres, points;
    ringCase(centres, points);
    // and points next to every centre, where w = 1
    rbfq::PointArray all(points.rows() + centres.rows(), 3);
    all.topRows(points.rows()) = points;
    all.bottomRows(centres.rows()) = centres*(1 + 1e-9);

    const rbfq::RigidMotion A
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, rbfq::Vec3::UnitZ())),
        rbfq::Vec3(0.1, 0.2, 0)
    );
    const rbfq::RigidMotion B
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, rbfq::Vec3::UnitZ())),
        rbfq::Vec3(-0.3, 0, 0)
    );
    rbfq::PointArray d(centres.rows(), 3);
    for (int i = 0; i < d.rows(); ++i)
    {
        d.row(i) = A.displacement(centres.row(i).transpose()).transpose();
    }
    const std::vector<rbfq::RigidMotion> rm(centres.rows(), B);

    rbfq::MeshMotion::Settings s = settings2D("hybrid");
    s.weightParameters.shapeParameter = 0.7;
    rbfq::MeshMotion hybrid(centres, all, s);
    hybrid.setMaxDistance(hybrid.localMaxDistance());
    rbfq::MeshMotion plain(centres, all, settings2D("rbf"));

    rbfq::PointArray out, rbf;
    rbfq::MeshMotion::Timings timings;
    hybrid.solve(d, rm, out, timings);
    plain.solve(d, rm, rbf, timings);

    int nearOne = 0, between = 0, nearZero = 0;
    for (int i = 0; i < all.rows(); ++i)
    {
        const rbfq::Vec3 x = all.row(i).transpose();
        double dist = 1e300;
        for (int j = 0; j < centres.rows(); ++j)
        {
            dist = std::min(dist, (centres.row(j).transpose() - x).norm());
        }
        const double w = std::exp(-0.49*dist*dist);
        nearOne += w > 0.9;
        between += w > 0.1 && w < 0.9;
        nearZero += w < 0.1;
        const rbfq::Vec3 expected =
            w*B.displacement(x) + (1 - w)*rbf.row(i).transpose();
        EXPECT_NEAR((out.row(i).transpose() - expected).norm(), 0, 1e-12)
            << "w " << w;
        // and the two parts do differ there
        EXPECT_GT((B.displacement(x) - rbf.row(i).transpose()).norm(), 0.05);
    }
    EXPECT_GE(nearOne, centres.rows());
    EXPECT_GT(between, 100);
    EXPECT_GT(nearZero, 10);

    // With the polynomial, centres that all move rigidly by A (motions and
    // displacements alike) move every point rigidly by A: the RBF reproduces
    // the affine displacement field exactly, and the blend of two equal
    // fields is that field
    s.rbf.polynomial = true;
    rbfq::MeshMotion rigid(centres, all, s);
    rigid.setMaxDistance(rigid.localMaxDistance());
    rigid.solve(d, std::vector<rbfq::RigidMotion>(centres.rows(), A), out, timings);
    for (int i = 0; i < all.rows(); ++i)
    {
        const rbfq::Vec3 x = all.row(i).transpose();
        EXPECT_NEAR((out.row(i).transpose() - A.displacement(x)).norm(), 0, 1e-10);
    }
}


TEST(MeshMotion, HybridWendlandWeightsUseTheGlobalMaxDistance)
{
    // As in parallel: the points split over two "processors", each with its
    // own MeshMotion and a smaller local d_max, given the global one.  Each
    // must move its points exactly as the serial MeshMotion of all points,
    // whose weights are WendlandC2(d / d_max) of the global d_max.
    rbfq::PointArray centres, points;
    ringCase(centres, points);
    const rbfq::PointSearch search(centres);
    std::vector<std::pair<double, int>> byDistance;
    for (int i = 0; i < points.rows(); ++i)
    {
        byDistance.push_back
        (
            std::make_pair(search.nearest(points.row(i).transpose()).second, i)
        );
    }
    std::sort(byDistance.begin(), byDistance.end());
    // "processor" 0 has the points closer to the centres
    const int n0 = static_cast<int>(points.rows())/2;
    rbfq::PointArray part[2];
    part[0].resize(n0, 3);
    part[1].resize(points.rows() - n0, 3);
    for (int k = 0; k < points.rows(); ++k)
    {
        const int p = k < n0 ? 0 : 1;
        part[p].row(p ? k - n0 : k) = points.row(byDistance[k].second);
    }

    rbfq::MeshMotion::Settings s = settings2D("hybrid");
    s.hybridBlend = "thesis";
    s.weight = "WendlandC2";

    const rbfq::RigidMotion R
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(0.5, rbfq::Vec3::UnitZ())),
        rbfq::Vec3(0.2, 0, 0)
    );
    rbfq::PointArray d(centres.rows(), 3);
    std::vector<rbfq::RigidMotion> rm(centres.rows());
    for (int i = 0; i < d.rows(); ++i)
    {
        // the inner body turns, the outer contour stays
        rm[i] = i < 40 ? R : rbfq::RigidMotion::identity();
        d.row(i) = rm[i].displacement(centres.row(i).transpose()).transpose();
    }
    rbfq::MeshMotion::Timings timings;

    rbfq::MeshMotion serial(centres, points, s);
    const double dMax = serial.localMaxDistance();
    serial.setMaxDistance(dMax);
    rbfq::PointArray serialOut;
    serial.solve(d, rm, serialOut, timings);

    rbfq::MeshMotion p0(centres, part[0], s), p1(centres, part[1], s);
    ASSERT_LT(p0.localMaxDistance(), 0.9*dMax);
    const double global = std::max(p0.localMaxDistance(), p1.localMaxDistance());
    ASSERT_EQ(global, dMax);
    p0.setMaxDistance(global);
    p1.setMaxDistance(global);
    rbfq::PointArray out[2];
    p0.solve(d, rm, out[0], timings);
    p1.solve(d, rm, out[1], timings);

    rbfq::MeshMotion plain(centres, points, settings2D("rbf"));
    rbfq::PointArray rbf;
    plain.solve(d, rm, rbf, timings);

    for (int k = 0; k < points.rows(); ++k)
    {
        const int i = byDistance[k].second;
        const int p = k < n0 ? 0 : 1;
        const rbfq::Vec3 got = out[p].row(p ? k - n0 : k).transpose();
        EXPECT_NEAR((got - serialOut.row(i).transpose()).norm(), 0, 1e-13);

        // and the serial one is the formula with the global d_max
        const rbfq::Vec3 x = points.row(i).transpose();
        const rbfq::PointSearch::Hit c = search.nearest(x);
        const double xi = c.second/dMax;
        const double w = std::pow(1 - xi, 4)*(4*xi + 1);
        const rbfq::Vec3 expected =
            w*rm[c.first].displacement(x) + (1 - w)*rbf.row(i).transpose();
        EXPECT_NEAR((serialOut.row(i).transpose() - expected).norm(), 0, 1e-12);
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
