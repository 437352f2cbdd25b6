// Unit tests: method hybrid on a body that bends (rotationReach)

#include "MeshMotion.H"
#include "PointSearch.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace
{

const double deg = M_PI/180;

// A slender plate, 2 long and 0.1 thick along x (body 0), inside a fixed
// rectangle (-2, 4) x (-2, 2) (label -1), and points scattered between
rbfq::PointArray plateCentres(std::vector<int>& body)
{
    std::vector<rbfq::Vec3> c;
    for (int i = 0; i <= 40; ++i)
    {
        const double x = 0.05*i;
        c.emplace_back(x, 0.05, 0);
        c.emplace_back(x, -0.05, 0);
    }
    const std::size_t nPlate = c.size();
    for (int i = 0; i < 60; ++i)
    {
        const double t = i/60.0;
        c.emplace_back(-2 + 6*t, -2, 0);
        c.emplace_back(-2 + 6*t, 2, 0);
    }
    for (int i = 1; i < 40; ++i)
    {
        const double t = i/40.0;
        c.emplace_back(-2, -2 + 4*t, 0);
        c.emplace_back(4, -2 + 4*t, 0);
    }
    rbfq::PointArray centres(c.size(), 3);
    body.assign(c.size(), -1);
    for (std::size_t j = 0; j < c.size(); ++j)
    {
        centres.row(j) = c[j].transpose();
        if (j < nPlate)
        {
            body[j] = 0;
        }
    }
    return centres;
}

rbfq::PointArray scattered(int n)
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> x(-1.5, 3.5), y(-1.5, 1.5);
    rbfq::PointArray p(n, 3);
    for (int i = 0; i < n; ++i)
    {
        p.row(i) << x(gen), y(gen), 0;
    }
    return p;
}

// Each plate centre turned by a*x^2 about the plate's root (0, 0): a
// rotation that grows along the plate, as in a bending plate; the fixed
// centres still
void bend
(
    const rbfq::PointArray& centres,
    const std::vector<int>& body,
    double a,
    rbfq::PointArray& disp,
    std::vector<rbfq::RigidMotion>& motions
)
{
    disp.setZero(centres.rows(), 3);
    motions.assign(centres.rows(), rbfq::RigidMotion());
    for (int j = 0; j < centres.rows(); ++j)
    {
        if (body[j] < 0)
        {
            continue;
        }
        const rbfq::Vec3 c(centres.row(j).transpose());
        const Eigen::Quaterniond q
        (
            Eigen::AngleAxisd(a*c.x()*c.x(), rbfq::Vec3::UnitZ())
        );
        // about the root: x -> q x, so T = 0
        motions[j] = rbfq::RigidMotion(q, rbfq::Vec3::Zero());
        disp.row(j) = motions[j].displacement(c).transpose();
    }
}

rbfq::MeshMotion::Settings settings(const std::string& method, double reach)
{
    rbfq::MeshMotion::Settings s;
    s.method = method;
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 3;
    s.rbf.polynomialDirections[2] = false;
    s.weight = "Gaussian";
    s.weightParameters.shapeParameter = 1;
    s.rotationReach = reach;
    return s;
}

rbfq::PointArray solve
(
    const rbfq::PointArray& centres,
    const rbfq::PointArray& points,
    const std::vector<int>& body,
    const rbfq::MeshMotion::Settings& s,
    const rbfq::PointArray& disp,
    const std::vector<rbfq::RigidMotion>& motions
)
{
    rbfq::MeshMotion motion(centres, points, s, body);
    motion.setMaxDistance(motion.localMaxDistance());
    rbfq::PointArray out;
    rbfq::MeshMotion::Timings timings;
    motion.solve(disp, motions, out, timings);
    return out;
}

// The hybrid with rotationReach R (a), without it (b) and the rbf method
// (c), for one motion
void threeWays
(
    const rbfq::PointArray& centres,
    const rbfq::PointArray& points,
    const std::vector<int>& body,
    double R,
    const rbfq::PointArray& disp,
    const std::vector<rbfq::RigidMotion>& motions,
    rbfq::PointArray& a,
    rbfq::PointArray& b,
    rbfq::PointArray& c
)
{
    a = solve(centres, points, body, settings("hybrid", R), disp, motions);
    b = solve(centres, points, body, settings("hybrid", 0), disp, motions);
    c = solve(centres, points, body, settings("rbf", 0), disp, motions);
}

} // End anonymous namespace


TEST(HybridBend, RigidBodyIsUntouched)
{
    // The whole plate turned alike by 40 degrees: rotationReach changes
    // nothing, to the bit
    std::vector<int> body;
    const rbfq::PointArray centres = plateCentres(body);
    const rbfq::PointArray points = scattered(300);
    rbfq::PointArray disp(centres.rows(), 3);
    disp.setZero();
    std::vector<rbfq::RigidMotion> motions(centres.rows());
    const rbfq::RigidMotion turn
    (
        Eigen::Quaterniond(Eigen::AngleAxisd(40*deg, rbfq::Vec3::UnitZ())),
        rbfq::Vec3(0.1, 0.2, 0)
    );
    for (int j = 0; j < centres.rows(); ++j)
    {
        if (body[j] >= 0)
        {
            motions[j] = turn;
            disp.row(j) = turn.displacement(centres.row(j).transpose()).transpose();
        }
    }
    const rbfq::PointArray a =
        solve(centres, points, body, settings("hybrid", 0.1), disp, motions);
    const rbfq::PointArray b =
        solve(centres, points, body, settings("hybrid", 0), disp, motions);
    EXPECT_GT(a.cwiseAbs().maxCoeff(), 0.1);
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}


TEST(HybridBend, BendingBodyBlendsOnlyWithinTheReach)
{
    // The tip turned by 20 degrees, the root by none (a = 5 deg per unit
    // x^2): within R of the plate the hybrid as without the reach, beyond
    // 3 R the rbf method, the boundary matched exactly
    std::vector<int> body;
    const rbfq::PointArray centres = plateCentres(body);
    const rbfq::PointArray points = scattered(400);
    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    bend(centres, body, 5*deg, disp, motions);

    const double R = 0.1;
    rbfq::PointArray a, b, c;
    threeWays(centres, points, body, R, disp, motions, a, b, c);

    const rbfq::PointSearch tree(centres);
    int nNear = 0, nFar = 0;
    for (int i = 0; i < points.rows(); ++i)
    {
        const double d = tree.nearest(points.row(i).transpose()).second;
        if (d <= R)
        {
            ++nNear;
            EXPECT_LT((a.row(i) - b.row(i)).norm(), 1e-14) << i;
        }
        else if (d >= 3*R)
        {
            ++nFar;
            EXPECT_LT((a.row(i) - c.row(i)).norm(), 1e-14) << i;
        }
    }
    EXPECT_GT(nNear, 3);
    EXPECT_GT(nFar, 100);
    // The hybrid and rbf differ there, so the checks above can fail
    EXPECT_GT((b - c).cwiseAbs().maxCoeff(), 1e-3);

    // The boundary itself: every centre moves by its own displacement
    const rbfq::PointArray atCentres =
        solve(centres, centres, body, settings("hybrid", R), disp, motions);
    EXPECT_LT((atCentres - disp).cwiseAbs().maxCoeff(), 1e-12);

    // Shifting the whole case with its motion changes nothing
    const rbfq::Vec3 shift(50, -20, 0);
    rbfq::PointArray cs(centres), ps(points), ds(disp);
    cs.rowwise() += shift.transpose();
    ps.rowwise() += shift.transpose();
    std::vector<rbfq::RigidMotion> ms(motions);
    for (int j = 0; j < cs.rows(); ++j)
    {
        // the same turn, about the shifted root: T = shift - q shift
        ms[j] = rbfq::RigidMotion
        (
            motions[j].rotation, shift - motions[j].rotation*shift
        );
    }
    const rbfq::PointArray as =
        solve(cs, ps, body, settings("hybrid", R), ds, ms);
    EXPECT_LT((as - a).cwiseAbs().maxCoeff(), 1e-9);
}


TEST(HybridBend, PartialBendScalesTheNarrowing)
{
    // A bend of half a degree along the plate: beyond 3 R the weight is
    // half the full hybrid's, so the displacement is half-way between the
    // hybrid and rbf
    std::vector<int> body;
    const rbfq::PointArray centres = plateCentres(body);
    const rbfq::PointArray points = scattered(400);
    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    bend(centres, body, 0.125*deg, disp, motions);     // tip: 0.5 degrees

    const double R = 0.1;
    rbfq::PointArray a, b, c;
    threeWays(centres, points, body, R, disp, motions, a, b, c);
    const rbfq::PointSearch tree(centres);
    int n = 0;
    for (int i = 0; i < points.rows(); ++i)
    {
        if (tree.nearest(points.row(i).transpose()).second >= 3*R)
        {
            ++n;
            EXPECT_LT((a.row(i) - 0.5*(b.row(i) + c.row(i))).norm(), 1e-14) << i;
        }
    }
    EXPECT_GT(n, 100);
    EXPECT_GT((b - c).cwiseAbs().maxCoeff(), 1e-6);
}
