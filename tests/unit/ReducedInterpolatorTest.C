// Unit tests: data reduction (greedy centre selection) and the wall
// correction that keeps the walls matched exactly

#include "ReducedInterpolator.H"
#include "WallCorrection.H"

#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

namespace
{

const double pi = 3.14159265358979323846;

// Two "bodies" in 2D (z = 0): an ellipse inside a circle of radius 6;
// points in between
void annulus(int nInner, int nOuter, rbfq::PointArray& b, rbfq::PointArray& p)
{
    b.resize(nInner + nOuter, 3);
    for (int i = 0; i < nInner; ++i)
    {
        const double t = 2*pi*i/nInner;
        b.row(i) << std::cos(t), 0.3*std::sin(t), 0;
    }
    for (int i = 0; i < nOuter; ++i)
    {
        const double t = 2*pi*(i + 0.5)/nOuter;
        b.row(nInner + i) << 6*std::cos(t), 6*std::sin(t), 0;
    }
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0, 1);
    p.resize(800, 3);
    for (int i = 0; i < p.rows(); ++i)
    {
        const double r = 1.05 + 4.8*u(gen);
        const double t = 2*pi*u(gen);
        p.row(i) << r*std::cos(t), r*std::sin(t), 0;
    }
}

// The inner body turned by angle a about the origin, the outer fixed
rbfq::PointArray turned(const rbfq::PointArray& b, int nInner, double a)
{
    rbfq::PointArray d(b.rows(), 3);
    d.setZero();
    for (int i = 0; i < nInner; ++i)
    {
        const double x = b(i, 0), y = b(i, 1);
        d.row(i) <<
            std::cos(a)*x - std::sin(a)*y - x,
            std::sin(a)*x + std::cos(a)*y - y,
            0;
    }
    return d;
}

std::shared_ptr<const rbfq::Kernel> kernel(const char* name, double rs)
{
    return std::shared_ptr<const rbfq::Kernel>
    (
        rbfq::Kernel::New(name, rbfq::KernelParameters(1, rs))
    );
}

rbfq::RbfOptions twoD(bool poly)
{
    rbfq::RbfOptions o;
    o.polynomial = poly;
    o.polynomialDirections[2] = false;
    return o;
}

rbfq::ReductionOptions reducing()
{
    rbfq::ReductionOptions r;
    r.mode = rbfq::ReductionOptions::on;
    return r;
}

} // End anonymous namespace


TEST(ReducedInterpolator, OffIsThePlainInterpolation)
{
    rbfq::PointArray b, p;
    annulus(200, 100, b, p);
    const rbfq::PointArray d(turned(b, 200, 0.4));

    rbfq::ReducedInterpolator red
    (
        b, kernel("WendlandC2", 8), twoD(false), rbfq::ReductionOptions(), p
    );
    EXPECT_FALSE(red.reduced());
    EXPECT_EQ(red.nCentres(), 300);
    red.fit(d);
    rbfq::PointArray a;
    red.evaluateAtPoints(a);

    rbfq::RbfInterpolator plain(b, kernel("WendlandC2", 8), twoD(false));
    plain.fit(d);
    rbfq::PointArray e;
    plain.evaluate(p, e);
    EXPECT_LT((a - e).cwiseAbs().maxCoeff(), 1e-13);
}


TEST(ReducedInterpolator, FewCentresAndTheWallsMatchedExactly)
{
    rbfq::PointArray b, p;
    annulus(600, 300, b, p);
    const rbfq::PointArray d(turned(b, 600, 0.5));

    // The points to move include the boundary points themselves, and some
    // far from every wall
    rbfq::PointArray q(p.rows() + b.rows(), 3);
    q << p, b;
    rbfq::ReductionOptions r(reducing());
    r.correctionRadius = 0.5;
    rbfq::ReducedInterpolator red(b, kernel("WendlandC2", 8), twoD(true), r, q);
    ASSERT_TRUE(red.reduced());
    red.fit(d);

    // Few centres, the boundary error within the tolerance, logged
    EXPECT_GT(red.nCentres(), 0);
    EXPECT_LT(red.nCentres(), b.rows()/3);
    EXPECT_LE(red.boundaryError(), r.tolerance);
    EXPECT_NE(red.lastEvent().find("selected"), std::string::npos);

    rbfq::PointArray a;
    red.evaluateAtPoints(a);
    const double dMax = d.rowwise().norm().maxCoeff();
    // Every boundary point gets its own value: the error corrected
    EXPECT_LT
    (
        (a.bottomRows(b.rows()) - d).rowwise().norm().maxCoeff(),
        1e-12*dMax
    );

    // Away from the walls (beyond the correction radius) the correction
    // vanishes: the reduced interpolant itself
    rbfq::PointArray c(red.selection().size(), 3);
    rbfq::PointArray dc(red.selection().size(), 3);
    for (std::size_t k = 0; k < red.selection().size(); ++k)
    {
        c.row(k) = b.row(red.selection()[k]);
        dc.row(k) = d.row(red.selection()[k]);
    }
    rbfq::RbfInterpolator sub(c, kernel("WendlandC2", 8), twoD(true));
    sub.fit(dc);
    rbfq::PointArray s;
    sub.evaluate(q, s);
    int nFar = 0;
    for (int i = 0; i < p.rows(); ++i)
    {
        const double rr = p.row(i).norm();
        if (rr > 1.6 && rr < 5.4)
        {
            ++nFar;
            EXPECT_LT((a.row(i) - s.row(i)).norm(), 1e-13*dMax) << i;
        }
    }
    EXPECT_GT(nFar, 100);
    // ... and near them it is below the tolerance
    EXPECT_LT((a - s).rowwise().norm().maxCoeff(), 2*r.tolerance*dMax);
}


TEST(ReducedInterpolator, NearCoincidentPointsMakeNoSingularSystem)
{
    rbfq::PointArray b0, p;
    annulus(300, 100, b0, p);
    // A copy of one inner point 1e-11 away: the full system is singular
    rbfq::PointArray b(b0.rows() + 1, 3);
    b << b0, b0.row(7) + rbfq::Vec3(1e-11, 0, 0).transpose();
    rbfq::PointArray d(turned(b, 300, 0.3));
    d.row(b.rows() - 1) = d.row(7);

    EXPECT_THROW
    (
        rbfq::ReducedInterpolator
        (
            b, kernel("WendlandC2", 8), twoD(true),
            rbfq::ReductionOptions(), p
        ),
        rbfq::NumericalError
    );

    rbfq::PointArray q(b.rows(), 3);
    q = b;
    rbfq::ReducedInterpolator red(b, kernel("WendlandC2", 8), twoD(true),
        reducing(), q);
    red.fit(d);
    rbfq::PointArray a;
    red.evaluateAtPoints(a);
    EXPECT_LT((a - d).rowwise().norm().maxCoeff(), 1e-12);
}


TEST(ReducedInterpolator, RestoredSelectionGivesTheSamePoints)
{
    rbfq::PointArray b, p;
    annulus(500, 200, b, p);
    rbfq::ReducedInterpolator one(b, kernel("WendlandC2", 8), twoD(true),
        reducing(), p);
    one.fit(turned(b, 500, 0.2));
    one.fit(turned(b, 500, 0.25));
    rbfq::PointArray a;
    one.evaluateAtPoints(a);

    // A restart: the selection read back, then the same values
    rbfq::ReducedInterpolator two(b, kernel("WendlandC2", 8), twoD(true),
        reducing(), p);
    two.setSelection(one.selection());
    two.fit(turned(b, 500, 0.25));
    EXPECT_TRUE(two.lastEvent().empty());
    rbfq::PointArray c;
    two.evaluateAtPoints(c);
    EXPECT_EQ((a - c).cwiseAbs().maxCoeff(), 0);

    // A selection that does not fit
    std::vector<int> bad(one.selection());
    bad.push_back(bad.front());
    EXPECT_THROW(two.setSelection(bad), rbfq::InputError);
}


TEST(ReducedInterpolator, SelectionGoesOnWhenTheMotionChangesShape)
{
    rbfq::PointArray b, p;
    annulus(600, 200, b, p);
    rbfq::ReductionOptions r(reducing());
    rbfq::ReducedInterpolator red(b, kernel("WendlandC2", 8), twoD(true), r, p);

    // First a translation of the inner body (few centres needed), then a
    // wavy deformation of it
    rbfq::PointArray d(b.rows(), 3);
    d.setZero();
    d.topRows(600).col(0).setConstant(0.1);
    red.fit(d);
    const int n0 = red.nCentres();
    for (int i = 0; i < 600; ++i)
    {
        d(i, 1) = 0.05*std::sin(12*std::atan2(b(i, 1), b(i, 0)));
    }
    red.fit(d);
    EXPECT_NE(red.lastEvent().find("reselectTolerance"), std::string::npos)
        << red.lastEvent();
    EXPECT_GT(red.nCentres(), n0);
    EXPECT_LE(red.boundaryError(), r.tolerance);
}


// Two "processes" (threads) with their own points, each measuring the
// boundary error at its half of the boundary points only, the halves summed
// as an all-reduce would: the same selection, error and points, to the bit,
// as one process measuring all of them, through a reselection too
namespace
{

class TwoProcessSum
{
    std::mutex mutex_;
    std::condition_variable cv_;
    Eigen::MatrixXd total_, result_;
    int arrived_ = 0;
    int generation_ = 0;

public:

    int calls = 0;

    void operator()(Eigen::MatrixXd& e)
    {
        std::unique_lock<std::mutex> lock(mutex_);
        const int generation = generation_;
        if (arrived_ == 0)
        {
            total_ = e;
        }
        else
        {
            total_ += e;
        }
        ++calls;
        if (++arrived_ == 2)
        {
            result_ = total_;
            arrived_ = 0;
            ++generation_;
            cv_.notify_all();
        }
        else
        {
            cv_.wait(lock, [&]{ return generation_ != generation; });
        }
        e = result_;
    }
};

// The steps of the comparison: two turns, then a wavy deformation that
// makes the selection go on
void steps(rbfq::ReducedInterpolator& r, const rbfq::PointArray& b, int nInner,
    std::vector<rbfq::PointArray>& out, std::vector<double>& errors,
    std::vector<std::string>& events)
{
    rbfq::PointArray d(turned(b, nInner, 0.2));
    for (int k = 0; k < 3; ++k)
    {
        if (k == 1)
        {
            d = turned(b, nInner, 0.25);
        }
        if (k == 2)
        {
            for (int i = 0; i < nInner; ++i)
            {
                d(i, 1) += 0.05*std::sin(12*std::atan2(b(i, 1), b(i, 0)));
            }
        }
        r.fit(d);
        rbfq::PointArray a;
        r.evaluateAtPoints(a);
        out.push_back(a);
        errors.push_back(r.boundaryError());
        events.push_back(r.lastEvent());
    }
}

} // End anonymous namespace


TEST(ReducedInterpolator, SharedBoundaryErrorGivesTheSerialPoints)
{
    rbfq::PointArray b, p;
    annulus(600, 200, b, p);
    const int n = static_cast<int>(b.rows());
    const int half = static_cast<int>(p.rows())/2;
    const rbfq::PointArray p0(p.topRows(half)), p1(p.bottomRows(p.rows() - half));

    rbfq::ReducedInterpolator serial(b, kernel("WendlandC2", 8), twoD(true),
        reducing(), p);
    std::vector<rbfq::PointArray> s;
    std::vector<double> sErr;
    std::vector<std::string> sEv;
    steps(serial, b, 600, s, sErr, sEv);
    ASSERT_NE(sEv[2].find("reselectTolerance"), std::string::npos) << sEv[2];

    TwoProcessSum sum;
    rbfq::ReductionOptions r0(reducing()), r1(reducing());
    r0.shareBegin = 0;
    r0.shareCount = 301;
    r1.shareBegin = 301;
    r1.shareCount = n - 301;
    r0.sumOverProcesses = r1.sumOverProcesses =
        [&sum](Eigen::MatrixXd& e) { sum(e); };
    rbfq::ReducedInterpolator a(b, kernel("WendlandC2", 8), twoD(true), r0, p0);
    rbfq::ReducedInterpolator c(b, kernel("WendlandC2", 8), twoD(true), r1, p1);
    std::vector<rbfq::PointArray> sa, sc;
    std::vector<double> ea, ec;
    std::vector<std::string> va, vc;
    std::thread other([&]{ steps(c, b, 600, sc, ec, vc); });
    steps(a, b, 600, sa, ea, va);
    other.join();

    EXPECT_GT(sum.calls, 0);
    EXPECT_EQ(a.selection(), serial.selection());
    EXPECT_EQ(c.selection(), serial.selection());
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_EQ(ea[k], sErr[k]) << "step " << k;
        EXPECT_EQ(ec[k], sErr[k]) << "step " << k;
        EXPECT_EQ(va[k], sEv[k]) << "step " << k;
        EXPECT_EQ((sa[k] - s[k].topRows(half)).cwiseAbs().maxCoeff(), 0)
            << "step " << k;
        EXPECT_EQ
        (
            (sc[k] - s[k].bottomRows(p.rows() - half)).cwiseAbs().maxCoeff(), 0
        )   << "step " << k;
    }

    // A share beyond the boundary points, or without the sum
    rbfq::ReductionOptions bad(r1);
    bad.shareCount = n;
    EXPECT_THROW(rbfq::ReducedInterpolator(b, kernel("WendlandC2", 8),
        twoD(true), bad, p1), rbfq::Error);
    bad = r1;
    bad.sumOverProcesses = nullptr;
    EXPECT_THROW(rbfq::ReducedInterpolator(b, kernel("WendlandC2", 8),
        twoD(true), bad, p1), rbfq::Error);
}


TEST(ReducedInterpolator, CommonLinearMotionIsExact)
{
    // With the polynomial a motion linear in x is reproduced by the seed
    // already, and everywhere
    rbfq::PointArray b, p;
    annulus(400, 200, b, p);
    rbfq::PointArray d(b.rows(), 3);
    for (int i = 0; i < b.rows(); ++i)
    {
        d.row(i) << 0.2 - 0.1*b(i, 1), 0.3 + 0.1*b(i, 0), 0;
    }
    rbfq::ReducedInterpolator red(b, kernel("WendlandC2", 8), twoD(true),
        reducing(), p);
    red.fit(d);
    EXPECT_EQ(red.nCentres(), reducing().minCentres);
    rbfq::PointArray a;
    red.evaluateAtPoints(a);
    for (int i = 0; i < p.rows(); ++i)
    {
        EXPECT_NEAR(a(i, 0), 0.2 - 0.1*p(i, 1), 1e-12);
        EXPECT_NEAR(a(i, 1), 0.3 + 0.1*p(i, 0), 1e-12);
    }
}


TEST(ReducedInterpolator, BadOptionsNameTheKeyword)
{
    rbfq::PointArray b, p;
    annulus(100, 50, b, p);
    auto keyOf = [&](const rbfq::ReductionOptions& r) -> std::string
    {
        try
        {
            rbfq::ReducedInterpolator red(b, kernel("WendlandC2", 8),
                twoD(true), r, p);
        }
        catch (const rbfq::InputError& e)
        {
            return e.keyword();
        }
        return "";
    };
    rbfq::ReductionOptions r(reducing());
    r.tolerance = 0;
    EXPECT_EQ(keyOf(r), "reductionTolerance");
    r = reducing();
    r.reselectTolerance = 1e-4;
    EXPECT_EQ(keyOf(r), "reselectTolerance");
    r = reducing();
    r.maxCentres = 10;
    EXPECT_EQ(keyOf(r), "maxCentres");
    r = reducing();
    r.correctionRadius = -1;
    EXPECT_EQ(keyOf(r), "correctionRadius");
    EXPECT_THROW(rbfq::ReductionOptions::modeFromName("sometimes"),
        rbfq::InputError);
    EXPECT_EQ(rbfq::ReductionOptions::modeFromName("auto"),
        rbfq::ReductionOptions::automatic);
}


TEST(ReducedInterpolator, AutomaticSkipsSmallSupportsAndFewPoints)
{
    rbfq::PointArray b, p;
    annulus(1800, 400, b, p);
    rbfq::ReductionOptions r;
    r.mode = rbfq::ReductionOptions::automatic;
    // 2200 points, a wide support: reduced
    EXPECT_TRUE(rbfq::ReducedInterpolator(b, kernel("WendlandC2", 8),
        twoD(true), r, p).reduced());
    // A small support (sparse already): not reduced
    EXPECT_FALSE(rbfq::ReducedInterpolator(b, kernel("WendlandC2", 0.5),
        twoD(false), r, p).reduced());
    // Below autoMinPoints: not reduced (all 2200 points: a condition
    // number far beyond the default limit)
    r.autoMinPoints = 3000;
    rbfq::RbfOptions lax(twoD(true));
    lax.maxConditionNumber = 1e300;
    EXPECT_FALSE(rbfq::ReducedInterpolator(b, kernel("WendlandC2", 8),
        lax, r, p).reduced());
}


TEST(WallCorrection, ExactOnTheWallsZeroBeyondContinuousBetween)
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    rbfq::PointArray b(200, 3);
    for (int i = 0; i < b.rows(); ++i)
    {
        b.row(i) << u(gen), u(gen), 0.2*u(gen);
    }
    Eigen::MatrixXd e(b.rows(), 2);
    for (int i = 0; i < b.rows(); ++i)
    {
        e.row(i) << u(gen), u(gen);
    }

    // On the boundary points: their errors
    const rbfq::WallCorrection onWall(b, b, 8, 0.3);
    rbfq::RowMatrix out(b.rows(), 2);
    out.setZero();
    onWall.add(e, out);
    EXPECT_LT((out - e).cwiseAbs().maxCoeff(), 1e-14);

    // Along a line through the cloud, in small steps: no jump (k nearest
    // sets change many times on the way)
    const int n = 20001;
    rbfq::PointArray line(n, 3);
    for (int i = 0; i < n; ++i)
    {
        const double t = -1.5 + 3.0*i/(n - 1);
        line.row(i) << t, 0.3*t + 0.01, 0.05;
    }
    const rbfq::WallCorrection along(b, line, 8, 0.3);
    rbfq::RowMatrix c(n, 2);
    c.setZero();
    along.add(e, c);
    double jump = 0;
    for (int i = 1; i < n; ++i)
    {
        jump = std::max(jump, (c.row(i) - c.row(i - 1)).cwiseAbs().maxCoeff());
    }
    // Values of order 1, steps of 1.5e-4: a jump would be of order 0.1
    EXPECT_LT(jump, 0.02);

    // Far from every boundary point: nothing
    rbfq::PointArray far(1, 3);
    far << 5, 5, 5;
    const rbfq::WallCorrection away(b, far, 8, 0.3);
    EXPECT_EQ(away.nCorrected(), 0);
}
