// Unit tests: twists (screw coordinates) and the rigidMotionRbf method,
// the RBF interpolation of the centres' rigid motions

#include "MeshMotion.H"
#include "RigidMotionRbfMethod.H"
#include "Twist.H"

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

// Two bodies (ellipses of 24 centres about b1 and b2) and an outer fixed
// circle of radius 8, all in the plane z = 0
void twoBodies
(
    const rbfq::Vec3& b1,
    const rbfq::Vec3& b2,
    rbfq::PointArray& centres,
    std::vector<int>& body
)
{
    const int nb = 24, no = 64;
    centres.resize(2*nb + no, 3);
    body.assign(centres.rows(), -1);
    for (int i = 0; i < nb; ++i)
    {
        const double t = 2*M_PI*i/nb;
        const rbfq::Vec3 e(0.6*std::cos(t), 0.25*std::sin(t), 0);
        centres.row(i) = (b1 + e).transpose();
        centres.row(nb + i) = (b2 + e).transpose();
        body[i] = 0;
        body[nb + i] = 1;
    }
    for (int i = 0; i < no; ++i)
    {
        const double t = 2*M_PI*i/no;
        centres.row(2*nb + i) << 8*std::cos(t), 8*std::sin(t), 0;
    }
}

rbfq::MeshMotion::Settings settings2D(const std::string& method)
{
    rbfq::MeshMotion::Settings s;
    s.method = method;
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 16;
    s.rbf.polynomial = true;
    s.rbf.polynomialDirections[2] = false;
    return s;
}

// Displacements and motions of the centres: body 0 and 1 move by m0 and
// m1, the rest (body -1) is fixed
void centreMotions
(
    const rbfq::PointArray& centres,
    const std::vector<int>& body,
    const rbfq::RigidMotion& m0,
    const rbfq::RigidMotion& m1,
    rbfq::PointArray& disp,
    std::vector<rbfq::RigidMotion>& motions
)
{
    disp.resize(centres.rows(), 3);
    motions.assign(centres.rows(), rbfq::RigidMotion::identity());
    for (int i = 0; i < centres.rows(); ++i)
    {
        if (body[i] >= 0)
        {
            motions[i] = body[i] == 0 ? m0 : m1;
        }
        disp.row(i) =
            motions[i].displacement(centres.row(i).transpose()).transpose();
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Twists * * * * * * * * * * * * * * * * //

TEST(Twist, ExponentialReproducesTheRigidMotion)
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 50; ++k)
    {
        const rbfq::Vec3 axis(rbfq::Vec3(u(gen), u(gen), u(gen)).normalized());
        const double angle = 3.1*u(gen);
        const Eigen::Quaterniond q(AngleAxis(angle, axis));
        const rbfq::Vec3 t(2*u(gen), 2*u(gen), 2*u(gen));
        const rbfq::Vec3 w(rbfq::twist::rotationVector(q, rbfq::Vec3::Zero()));
        EXPECT_NEAR((w - angle*axis).norm(), 0, 1e-12);
        const rbfq::Vec3 v(rbfq::twist::moment(w, t, rbfq::Vec3::Zero()));
        const rbfq::Vec3 x(5*u(gen), 5*u(gen), 5*u(gen));
        const rbfq::Vec3 exact(q*x + t - x);
        EXPECT_NEAR((rbfq::twist::displacement(w, v, x) - exact).norm(), 0, 1e-11);
    }
}


TEST(Twist, TurnAboutALineHasThatLinesMoment)
{
    // v = -omega x p for a turn about the line through p: half the twist is
    // half the turn about the same line
    const rbfq::Vec3 p(1.5, -0.5, 0.25), n(0, 0, 1);
    const rbfq::RigidMotion m(turnAbout(p, n, 100*deg));
    const rbfq::Vec3 w(rbfq::twist::rotationVector(m.rotation, rbfq::Vec3::Zero()));
    const rbfq::Vec3 v(rbfq::twist::moment(w, m.translation, rbfq::Vec3::Zero()));
    EXPECT_NEAR((v + w.cross(p)).norm(), 0, 1e-11);
    const rbfq::Vec3 x(3, 2, 0.25);
    const rbfq::RigidMotion half(turnAbout(p, n, 50*deg));
    EXPECT_NEAR
    (
        (rbfq::twist::displacement(0.5*w, 0.5*v, x) - half.displacement(x)).norm(),
        0,
        1e-11
    );
}


TEST(Twist, BranchFollowsThePreviousRotation)
{
    const rbfq::Vec3 z(0, 0, 1);
    // 200 degrees after 199: not -160
    const Eigen::Quaterniond q200(AngleAxis(200*deg, z));
    const rbfq::Vec3 w
    (
        rbfq::twist::rotationVector(q200, 199*deg*z)
    );
    EXPECT_NEAR((w - 200*deg*z).norm(), 0, 1e-12);
    // Without history: the principal branch
    EXPECT_NEAR
    (
        (rbfq::twist::rotationVector(q200, rbfq::Vec3::Zero()) + 160*deg*z).norm(),
        0,
        1e-12
    );
    // A whole turn and more, both senses
    for (double a : {360.0, 361.0, 540.0, 719.5, -300.0, -360.0})
    {
        const Eigen::Quaterniond q(AngleAxis(a*deg, z));
        const rbfq::Vec3 wa(rbfq::twist::rotationVector(q, (a - 1)*deg*z));
        EXPECT_NEAR((wa - a*deg*z).norm(), 0, 1e-9) << a;
    }
}


TEST(Twist, WholeTurnKeepsThePreviousMoment)
{
    // At exactly 360 degrees V is singular across the axis: the moment is
    // the previous step's, not noise
    const rbfq::Vec3 p(0.3, 0.2, 0), z(0, 0, 1);
    const rbfq::RigidMotion m359(turnAbout(p, z, 359*deg));
    const rbfq::Vec3 w359(359*deg*z);
    const rbfq::Vec3 v359(rbfq::twist::moment(w359, m359.translation, rbfq::Vec3::Zero()));
    EXPECT_NEAR((v359 + w359.cross(p)).norm(), 0, 1e-9);

    const rbfq::RigidMotion m360(turnAbout(p, z, 360*deg));
    const rbfq::Vec3 w360(rbfq::twist::rotationVector(m360.rotation, w359));
    EXPECT_NEAR((w360 - 2*M_PI*z).norm(), 0, 1e-9);
    const rbfq::Vec3 v360(rbfq::twist::moment(w360, m360.translation, v359));
    EXPECT_NEAR((v360 - v359).norm(), 0, 1e-6);
}


// * * * * * * * * * * * * * * * rigidMotionRbf  * * * * * * * * * * * * * //

TEST(RigidMotionRbf, ExactAtTheCentres)
{
    rbfq::PointArray centres;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(-2, 0, 0), rbfq::Vec3(2, 0.5, 0), centres, body);
    rbfq::MeshMotion motion(centres, centres, settings2D("rigidMotionRbf"));

    const rbfq::Vec3 z(0, 0, 1);
    rbfq::PointArray disp, out;
    std::vector<rbfq::RigidMotion> motions;
    centreMotions
    (
        centres, body,
        turnAbout(rbfq::Vec3(-2.3, 0, 0), z, 70*deg),
        rbfq::RigidMotion(Eigen::Quaterniond(AngleAxis(-25*deg, z)), rbfq::Vec3(0.2, -0.3, 0)),
        disp, motions
    );
    rbfq::MeshMotion::Timings timings;
    motion.solve(disp, motions, out, timings);
    EXPECT_LT((out - disp).cwiseAbs().maxCoeff(), 1e-10);
}


TEST(RigidMotionRbf, ShiftedCaseGivesTheSameMotion)
{
    const rbfq::Vec3 shift(130, -70, 0);
    const rbfq::Vec3 z(0, 0, 1);
    rbfq::PointArray centres, points;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(-2, 0, 0), rbfq::Vec3(2, 0.5, 0), centres, body);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-6, 6);
    points.resize(300, 3);
    for (int i = 0; i < points.rows(); ++i)
    {
        points.row(i) << u(gen), 0.8*u(gen), 0;
    }

    rbfq::PointArray out[2];
    double scale = 0;
    for (int k = 0; k < 2; ++k)
    {
        const rbfq::Vec3 s(k*shift);
        rbfq::PointArray c(centres), p(points);
        c.rowwise() += s.transpose();
        p.rowwise() += s.transpose();
        rbfq::MeshMotion motion(c, p, settings2D("rigidMotionRbf"));
        rbfq::PointArray disp;
        std::vector<rbfq::RigidMotion> motions;
        centreMotions
        (
            c, body,
            turnAbout(rbfq::Vec3(-2.3, 0, 0) + s, z, 120*deg),
            turnAbout(rbfq::Vec3(2.4, 0.5, 0) + s, z, -60*deg),
            disp, motions
        );
        rbfq::MeshMotion::Timings timings;
        motion.solve(disp, motions, out[k], timings);
        scale = std::max(scale, disp.cwiseAbs().maxCoeff());
    }
    EXPECT_GT(scale, 0.5);
    EXPECT_LT((out[0] - out[1]).cwiseAbs().maxCoeff()/scale, 1e-10);
}


TEST(RigidMotionRbf, RotationReachKeepsTheBoundaryAndBecomesRbfFarAway)
{
    // Two bodies turning differently inside a fixed circle of radius 8;
    // rotationReach 0.5: within 0.5 of a body the twist, beyond 1.5 the
    // rbf method's displacement (same kernel and polynomial)
    const rbfq::Vec3 z(0, 0, 1);
    rbfq::PointArray centres, points;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(-2, 0, 0), rbfq::Vec3(2, 0.5, 0), centres, body);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-5.5, 5.5);
    points.resize(400, 3);
    for (int i = 0; i < points.rows(); ++i)
    {
        points.row(i) << u(gen), u(gen), 0;
    }
    rbfq::PointArray all(centres.rows() + points.rows(), 3);
    all << centres, points;

    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    centreMotions
    (
        centres, body,
        turnAbout(rbfq::Vec3(-2.3, 0, 0), z, 50*deg),
        turnAbout(rbfq::Vec3(2.4, 0.5, 0), z, -30*deg),
        disp, motions
    );

    rbfq::MeshMotion::Settings reach = settings2D("rigidMotionRbf");
    reach.rotationReach = 0.5;
    rbfq::MeshMotion withReach(centres, all, reach, body);
    rbfq::MeshMotion plain(centres, all, settings2D("rigidMotionRbf"), body);
    rbfq::MeshMotion rbf(centres, all, settings2D("rbf"), body);
    rbfq::PointArray a, b, c;
    rbfq::MeshMotion::Timings timings;
    withReach.solve(disp, motions, a, timings);
    plain.solve(disp, motions, b, timings);
    rbf.solve(disp, motions, c, timings);

    // Every centre exactly where its body (or the wall) takes it
    EXPECT_LT((a.topRows(centres.rows()) - disp).cwiseAbs().maxCoeff(), 1e-10);

    // Points near a body take the twist, far ones the rbf displacement
    int nNear = 0, nFar = 0;
    for (Eigen::Index i = centres.rows(); i < all.rows(); ++i)
    {
        double d = 1e300;
        for (Eigen::Index j = 0; j < centres.rows(); ++j)
        {
            if (body[j] >= 0)
            {
                d = std::min(d, (all.row(i) - centres.row(j)).norm());
            }
        }
        if (d < 0.5)
        {
            ++nNear;
            EXPECT_LT((a.row(i) - b.row(i)).norm(), 1e-12) << i;
        }
        else if (d > 1.5)
        {
            ++nFar;
            EXPECT_LT((a.row(i) - c.row(i)).norm(), 1e-12) << i;
        }
    }
    EXPECT_GT(nNear, 5);
    EXPECT_GT(nFar, 100);
    // and the two fields do differ there, so the checks above mean something
    EXPECT_GT((b - c).cwiseAbs().maxCoeff(), 0.05);

    // Shifting the whole case with its motion changes nothing: the shares
    // depend on reference distances and differences of rotations only
    const rbfq::Vec3 shift(130, -70, 0);
    rbfq::PointArray cs(centres), alls(all);
    cs.rowwise() += shift.transpose();
    alls.rowwise() += shift.transpose();
    rbfq::PointArray dispS;
    std::vector<rbfq::RigidMotion> motionsS;
    centreMotions
    (
        cs, body,
        turnAbout(rbfq::Vec3(-2.3, 0, 0) + shift, z, 50*deg),
        turnAbout(rbfq::Vec3(2.4, 0.5, 0) + shift, z, -30*deg),
        dispS, motionsS
    );
    rbfq::MeshMotion shifted(cs, alls, reach, body);
    rbfq::PointArray as;
    shifted.solve(dispS, motionsS, as, timings);
    EXPECT_LT((as - a).cwiseAbs().maxCoeff(), 1e-9);

    // The share: 1 to R, smoothstep down to 0 at 3 R
    EXPECT_EQ(rbfq::RigidMotionRbfMethod::reachShare(0.5, 0.5), 1.0);
    EXPECT_DOUBLE_EQ(rbfq::RigidMotionRbfMethod::reachShare(0.7, 0.5), 1 - 0.04*(3 - 0.4));
    EXPECT_EQ(rbfq::RigidMotionRbfMethod::reachShare(1.5, 0.5), 0.0);
}


TEST(RigidMotionRbf, CommonMotionIsRigidEverywhere3D)
{
    // Centres on a sphere and a cube's surface, every one with the same
    // screw motion: every point between moves with it, to round-off
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    rbfq::PointArray centres(300, 3), points(200, 3);
    for (int i = 0; i < centres.rows(); ++i)
    {
        rbfq::Vec3 x(u(gen), u(gen), u(gen));
        centres.row(i) = (i < 100 ? 0.5*x.normalized() : 4*x).transpose();
    }
    for (int i = 0; i < points.rows(); ++i)
    {
        points.row(i) = (2.5*rbfq::Vec3(u(gen), u(gen), u(gen))).transpose();
    }
    rbfq::MeshMotion::Settings s;
    s.method = "rigidMotionRbf";
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 10;
    s.rbf.polynomial = true;
    rbfq::MeshMotion motion(centres, points, s);

    const rbfq::RigidMotion m
    (
        Eigen::Quaterniond(AngleAxis(150*deg, rbfq::Vec3(1, 2, -0.5).normalized())),
        rbfq::Vec3(0.7, -1.1, 0.4)
    );
    rbfq::PointArray disp(centres.rows(), 3), out;
    for (int i = 0; i < centres.rows(); ++i)
    {
        disp.row(i) = m.displacement(centres.row(i).transpose()).transpose();
    }
    std::vector<rbfq::RigidMotion> motions(centres.rows(), m);
    rbfq::MeshMotion::Timings timings;
    motion.solve(disp, motions, out, timings);
    double err = 0;
    for (int i = 0; i < points.rows(); ++i)
    {
        const rbfq::Vec3 x(points.row(i).transpose());
        err = std::max(err, (out.row(i).transpose() - m.displacement(x)).norm());
    }
    EXPECT_LT(err, 1e-10);
}


TEST(RigidMotionRbf, PureTranslationIsTheRbfMethod)
{
    rbfq::PointArray centres, points;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(-2, 0, 0), rbfq::Vec3(2, 0.5, 0), centres, body);
    points = 0.5*centres;
    const rbfq::RigidMotion t0(Eigen::Quaterniond::Identity(), rbfq::Vec3(0.3, 0.1, 0));
    const rbfq::RigidMotion t1(Eigen::Quaterniond::Identity(), rbfq::Vec3(-0.2, 0.4, 0));
    rbfq::PointArray disp, a, b;
    std::vector<rbfq::RigidMotion> motions;
    centreMotions(centres, body, t0, t1, disp, motions);
    rbfq::MeshMotion::Timings timings;
    rbfq::MeshMotion rigid(centres, points, settings2D("rigidMotionRbf"));
    rbfq::MeshMotion plain(centres, points, settings2D("rbf"));
    rigid.solve(disp, motions, a, timings);
    plain.solve(disp, motions, b, timings);
    EXPECT_GT(a.cwiseAbs().maxCoeff(), 0.05);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}


TEST(RigidMotionRbf, RotationPast180IsContinuousAndRestartable)
{
    // One body turning about its centre to 300 degrees in 10-degree steps,
    // inside a fixed circle (with a second, fixed body): a point beside the body turns with it the whole
    // way (no flip at 180), and a method given the state of 180 degrees goes
    // on exactly as the one that ran from 0
    rbfq::PointArray centres;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(0, 0, 0), rbfq::Vec3(4.5, -4.5, 0), centres, body);
    rbfq::PointArray points(1, 3);
    points.row(0) << 0.75, 0, 0;      // just beside the body's tip
    const rbfq::Vec3 z(0, 0, 1), x0(points.row(0).transpose());

    rbfq::MeshMotion run(centres, points, settings2D("rigidMotionRbf"));
    rbfq::MeshMotion restarted(centres, points, settings2D("rigidMotionRbf"));
    rbfq::MeshMotion::Timings timings;
    rbfq::Vec3 last(x0);
    for (int a = 10; a <= 300; a += 10)
    {
        const rbfq::RigidMotion m(turnAbout(rbfq::Vec3::Zero(), z, a*deg));
        rbfq::PointArray disp, out, outR;
        std::vector<rbfq::RigidMotion> motions;
        centreMotions
        (
            centres, body, m, rbfq::RigidMotion::identity(), disp, motions
        );
        run.solve(disp, motions, out, timings);
        const rbfq::Vec3 x(x0 + out.row(0).transpose());
        // beside the body: close to the body's own turn
        EXPECT_LT((x - m.apply(x0)).norm(), 0.05) << a << " degrees";
        // continuous: a 10-degree step moves it about 0.13, never a flip
        EXPECT_LT((x - last).norm(), 0.2) << a << " degrees";
        last = x;
        if (a == 190)
        {
            restarted.setState(run.state());
        }
        if (a > 190)
        {
            restarted.solve(disp, motions, outR, timings);
            EXPECT_EQ((outR - out).cwiseAbs().maxCoeff(), 0) << a;
        }
    }
}


TEST(RigidMotionRbf, TwoBodiesTurningOppositeWaysGiveAContinuousField)
{
    // Across the line x = 0, equidistant from both bodies, the displacement
    // varies smoothly: the difference across a gap of 2e-4 is of that order.
    // The thesis's hybrid jumps there by its weight times the difference of
    // the two bodies' motions.
    rbfq::PointArray centres;
    std::vector<int> body;
    const rbfq::Vec3 b1(-1.5, 0, 0), b2(1.5, 0, 0), z(0, 0, 1);
    twoBodies(b1, b2, centres, body);

    const double h = 1e-4;
    const int ny = 21;
    rbfq::PointArray points(2*ny, 3);
    for (int j = 0; j < ny; ++j)
    {
        const double y = -1 + 2.0*j/(ny - 1);
        points.row(2*j) << -h, y, 0;
        points.row(2*j + 1) << h, y, 0;
    }
    rbfq::PointArray disp;
    std::vector<rbfq::RigidMotion> motions;
    centreMotions
    (
        centres, body, turnAbout(b1, z, 40*deg), turnAbout(b2, z, -40*deg),
        disp, motions
    );

    // Largest difference across the line of one method's displacements
    auto jump = [&](const rbfq::MeshMotion::Settings& s)
    {
        rbfq::MeshMotion m(centres, points, s, body);
        m.setMaxDistance(m.localMaxDistance());
        rbfq::PointArray out;
        rbfq::MeshMotion::Timings timings;
        m.solve(disp, motions, out, timings);
        double j = 0;
        for (int k = 0; k < ny; ++k)
        {
            j = std::max(j, (out.row(2*k) - out.row(2*k + 1)).norm());
        }
        return j;
    };
    rbfq::MeshMotion::Settings thesis(settings2D("hybrid"));
    thesis.hybridBlend = "thesis";
    rbfq::MeshMotion::Settings gapAware(settings2D("hybrid"));
    gapAware.hybridBlend = "gapAware";
    const double jumpRigid = jump(settings2D("rigidMotionRbf"));
    const double jumpThesis = jump(thesis);
    const double jumpGap = jump(gapAware);

    EXPECT_LT(jumpRigid, 50*h);
    EXPECT_LT(jumpGap, 50*h);
    EXPECT_GT(jumpThesis, 0.1);
}


TEST(RigidMotionRbf, StateOfOtherCentresIsRefused)
{
    rbfq::PointArray centres;
    std::vector<int> body;
    twoBodies(rbfq::Vec3(-2, 0, 0), rbfq::Vec3(2, 0, 0), centres, body);
    rbfq::MeshMotion m(centres, centres, settings2D("rigidMotionRbf"));
    EXPECT_EQ(m.state().size(), 6u*centres.rows());
    std::vector<double> wrong(6*(centres.rows() - 1), 0.0);
    EXPECT_THROW(m.setState(wrong), rbfq::InputError);
}

// ************************************************************************* //
