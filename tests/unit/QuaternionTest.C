// Unit tests: rbfq::RigidMotion (against a quaternion product written out
// by hand and known values) and the normal alignment rbfq::alignNormals and
// rbfq::alignTangentEdges

#include "RigidMotion.H"
#include "boundaryMotions.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{

const double pi = 3.14159265358979323846;

//- Distance between the rotations of two unit quaternions (q and -q agree)
double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::min
    (
        (a.coeffs() - b.coeffs()).norm(),
        (a.coeffs() + b.coeffs()).norm()
    );
}

//- Hamilton product written out by components: [w, x, y, z]
Eigen::Quaterniond handProduct
(
    const Eigen::Quaterniond& a,
    const Eigen::Quaterniond& b
)
{
    return Eigen::Quaterniond
    (
        a.w()*b.w() - a.x()*b.x() - a.y()*b.y() - a.z()*b.z(),
        a.w()*b.x() + a.x()*b.w() + a.y()*b.z() - a.z()*b.y(),
        a.w()*b.y() - a.x()*b.z() + a.y()*b.w() + a.z()*b.x(),
        a.w()*b.z() + a.x()*b.y() - a.y()*b.x() + a.z()*b.w()
    );
}

//- Rotation of p as the quaternion product q [0, p] q*, from handProduct
rbfq::Vec3 sandwich(const Eigen::Quaterniond& q, const rbfq::Vec3& p)
{
    const Eigen::Quaterniond pq(0, p.x(), p.y(), p.z());
    const Eigen::Quaterniond r = handProduct(handProduct(q, pq), q.conjugate());
    EXPECT_NEAR(r.w(), 0, 1e-14*(1 + p.norm()));
    return r.vec();
}

Eigen::Quaterniond randomUnit(std::mt19937& gen)
{
    std::normal_distribution<double> g(0, 1);
    Eigen::Quaterniond q(g(gen), g(gen), g(gen), g(gen));
    q.normalize();
    return q;
}

rbfq::Vec3 randomVec(std::mt19937& gen)
{
    std::uniform_real_distribution<double> u(-3, 3);
    return rbfq::Vec3(u(gen), u(gen), u(gen));
}

} // End anonymous namespace


TEST(RigidMotion, IdentityApplyAndDisplacement)
{
    const rbfq::RigidMotion id = rbfq::RigidMotion::identity();
    const rbfq::Vec3 x(1.5, -2, 0.25);
    EXPECT_EQ(id.apply(x), x);
    EXPECT_EQ(id.displacement(x), rbfq::Vec3::Zero());

    // Known values: a quarter turn about z, then T; the quaternion is
    // normalized first (given here with length 2)
    const rbfq::RigidMotion quarter
    (
        Eigen::Quaterniond(std::sqrt(2.0), 0, 0, std::sqrt(2.0)),
        rbfq::Vec3(1, 2, 3)
    );
    EXPECT_NEAR((quarter.apply(rbfq::Vec3(1, 0, 0)) - rbfq::Vec3(1, 3, 3)).norm(), 0, 1e-15);
    EXPECT_NEAR((quarter.apply(rbfq::Vec3(0, 1, 5)) - rbfq::Vec3(0, 2, 8)).norm(), 0, 1e-15);
    EXPECT_NEAR
    (
        (quarter.displacement(rbfq::Vec3(2, 0, 0)) - rbfq::Vec3(-1, 4, 3)).norm(),
        0,
        1e-15
    );

    std::mt19937 gen(14);
    for (int k = 0; k < 50; ++k)
    {
        const Eigen::Quaterniond q = randomUnit(gen);
        const rbfq::Vec3 t = randomVec(gen);
        const rbfq::Vec3 p = randomVec(gen);
        const rbfq::RigidMotion m(q, t);
        EXPECT_NEAR((m.apply(p) - (sandwich(q, p) + t)).norm(), 0, 1e-13);
        EXPECT_NEAR
        (
            (m.displacement(p) - (sandwich(q, p) + t - p)).norm(), 0, 1e-13
        );
    }
}


TEST(RigidMotion, KeepsQuaternionsNormalized)
{
    const rbfq::RigidMotion m(Eigen::Quaterniond(3, -1, 2, 0.5), rbfq::Vec3(1, 0, 0));
    EXPECT_NEAR(m.rotation.norm(), 1, 1e-15);

    std::mt19937 gen(15);
    rbfq::RigidMotion acc = rbfq::RigidMotion::identity();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    rbfq::Vec3 t = rbfq::Vec3::Zero();
    for (int k = 0; k < 2000; ++k)
    {
        const rbfq::RigidMotion step(randomUnit(gen), 0.01*randomVec(gen));
        acc = step.compose(acc);
        R = step.rotation.toRotationMatrix()*R;
        t = step.rotation.toRotationMatrix()*t + step.translation;
        EXPECT_NEAR(acc.rotation.norm(), 1, 1e-14);
    }
    EXPECT_NEAR((acc.rotation.toRotationMatrix() - R).norm(), 0, 1e-10);
    EXPECT_NEAR((acc.translation - t).norm(), 0, 1e-10);

    const rbfq::Vec3 p(0.3, 0.7, -1.1);
    EXPECT_NEAR((acc.inverse().apply(acc.apply(p)) - p).norm(), 0, 1e-12);

    EXPECT_THROW
    (
        rbfq::RigidMotion(Eigen::Quaterniond(0, 0, 0, 0), rbfq::Vec3::Zero()),
        rbfq::NumericalError
    );
}


TEST(AlignNormals, ParallelGivesIdentity)
{
    const rbfq::Vec3 n = rbfq::Vec3(1, 2, -3).normalized();
    const Eigen::Quaterniond q = rbfq::alignNormals(n, 2.5*n);
    EXPECT_EQ(q.coeffs(), Eigen::Quaterniond::Identity().coeffs());

    const rbfq::Vec3 k(0, 0, 1);
    const rbfq::Vec3 m(0.6, 0.8, 0);
    const Eigen::Quaterniond q2 = rbfq::alignNormals(m, m, &k);
    EXPECT_NEAR(rotationDistance(q2, Eigen::Quaterniond::Identity()), 0, 1e-15);
}


TEST(AlignNormals, GenericTurnsNuOntoNdAboutTheirCross)
{
    std::mt19937 gen(16);
    for (int k = 0; k < 100; ++k)
    {
        const rbfq::Vec3 nu = randomVec(gen).normalized();
        const rbfq::Vec3 nd = randomVec(gen).normalized();
        const Eigen::Quaterniond q = rbfq::alignNormals(nu, 3*nu, nullptr);
        EXPECT_NEAR(rotationDistance(q, Eigen::Quaterniond::Identity()), 0, 1e-15);

        const Eigen::Quaterniond r = rbfq::alignNormals(nu, nd);
        EXPECT_NEAR(r.norm(), 1, 1e-15);
        EXPECT_NEAR((r*nu - nd).norm(), 0, 1e-13);

        // The minimal rotation: angle acos(nu.nd) about nu x nd
        const Eigen::AngleAxisd aa(r);
        const Eigen::Quaterniond expected
        (
            Eigen::AngleAxisd(std::acos(nu.dot(nd)), nu.cross(nd).normalized())
        );
        EXPECT_NEAR(rotationDistance(r, expected), 0, 1e-10);
        EXPECT_NEAR(std::abs(aa.axis().dot(nu.cross(nd).normalized())), 1, 1e-10);
    }

    // A hand case: x onto y is a quarter turn about z
    const Eigen::Quaterniond q =
        rbfq::alignNormals(rbfq::Vec3(1, 0, 0), rbfq::Vec3(0, 1, 0));
    const Eigen::Quaterniond qz(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
    EXPECT_NEAR(rotationDistance(q, qz), 0, 1e-15);
}


TEST(AlignNormals, OppositeGivesHalfTurnAboutAPerpendicular)
{
    const rbfq::Vec3 nu = rbfq::Vec3(0.2, -0.5, 0.8).normalized();
    const Eigen::Quaterniond q = rbfq::alignNormals(nu, -nu);
    EXPECT_NEAR(q.norm(), 1, 1e-15);
    EXPECT_NEAR(std::abs(q.w()), 0, 1e-15);                // half turn
    EXPECT_NEAR(q.vec().dot(nu), 0, 1e-15);                // axis _|_ nu
    EXPECT_NEAR((q*nu + nu).norm(), 0, 1e-14);
}


TEST(AlignNormals, TwoDimensionalTurnsExactlyAboutThePlaneNormal)
{
    const rbfq::Vec3 k(0, 0, 1);

    // Opposite normals: a half turn about k, not about another perpendicular
    const rbfq::Vec3 nu(1, 0, 0);
    const Eigen::Quaterniond q = rbfq::alignNormals(nu, -nu, &k);
    EXPECT_NEAR(std::abs(q.w()), 0, 1e-15);
    EXPECT_EQ(q.x(), 0.0);
    EXPECT_EQ(q.y(), 0.0);
    EXPECT_NEAR(std::abs(q.z()), 1, 1e-15);

    // Normals with round-off out of the plane: the axis is still exactly k,
    // the angle is the in-plane one
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(-pi, pi);
    for (int i = 0; i < 100; ++i)
    {
        const double a = u(gen), b = u(gen);
        const rbfq::Vec3 n1(std::cos(a), std::sin(a), 1e-9);
        const rbfq::Vec3 n2(std::cos(b), std::sin(b), -3e-10);
        const Eigen::Quaterniond r = rbfq::alignNormals(n1, n2, &k);
        EXPECT_EQ(r.x(), 0.0);
        EXPECT_EQ(r.y(), 0.0);
        const Eigen::Quaterniond expected(Eigen::AngleAxisd(b - a, k));
        EXPECT_NEAR(rotationDistance(r, expected), 0, 1e-14);
    }

    // A plane normal not along an axis
    const rbfq::Vec3 kk = rbfq::Vec3(1, 1, 0).normalized();
    const rbfq::Vec3 m(0, 0, 1);
    const Eigen::Quaterniond s = rbfq::alignNormals(m, -m, &kk);
    EXPECT_NEAR(std::abs(s.vec().normalized().dot(kk)), 1, 1e-15);
    EXPECT_NEAR((s*m + m).norm(), 0, 1e-15);
}


TEST(AlignTangentEdges, LeastSquaresAngleAgainstBruteForce)
{
    std::mt19937 gen(18);
    std::normal_distribution<double> noise(0, 0.2);
    for (int trial = 0; trial < 20; ++trial)
    {
        const rbfq::Vec3 n = randomVec(gen).normalized();
        const double angle = 2*pi*(trial + 0.5)/20 - pi;
        const Eigen::AngleAxisd R(angle, n);

        std::vector<rbfq::Vec3> a, b;
        for (int i = 0; i < 5; ++i)
        {
            const rbfq::Vec3 e = randomVec(gen);
            a.push_back(e);
            // Rotated, with noise (also along n: ignored by the projection)
            b.push_back
            (
                R*e + rbfq::Vec3(noise(gen), noise(gen), noise(gen))
            );
        }
        const Eigen::Quaterniond q = rbfq::alignTangentEdges(n, a, b);
        const Eigen::AngleAxisd qa(q);
        EXPECT_NEAR(std::abs(qa.axis().dot(n)), 1, 1e-12);

        // Brute force: minimize sum |R(t) Pa - Pb|^2 over t
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n*n.transpose();
        const auto cost = [&](double t) -> double
        {
            const Eigen::Matrix3d Rt = Eigen::AngleAxisd(t, n).toRotationMatrix();
            double c = 0;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                c += (Rt*P*a[i] - P*b[i]).squaredNorm();
            }
            return c;
        };
        double best = 0, bestCost = 1e300;
        for (int s = 0; s < 20000; ++s)
        {
            const double t = -pi + 2*pi*s/20000.0;
            if (cost(t) < bestCost) { bestCost = cost(t); best = t; }
        }
        const Eigen::Quaterniond expected(Eigen::AngleAxisd(best, n));
        EXPECT_NEAR(rotationDistance(q, expected), 0, 1e-3);
        EXPECT_LE(cost(2*std::atan2(q.vec().dot(n), q.w())), bestCost + 1e-12);
    }

    // No noise: the exact angle
    const rbfq::Vec3 n(0, 0, 1);
    std::vector<rbfq::Vec3> a(1, rbfq::Vec3(1, 0, 0.3));
    std::vector<rbfq::Vec3> b(1, rbfq::Vec3(0, 2, -0.1));
    const Eigen::Quaterniond q = rbfq::alignTangentEdges(n, a, b);
    EXPECT_NEAR
    (
        rotationDistance(q, Eigen::Quaterniond(Eigen::AngleAxisd(pi/2, n))),
        0,
        1e-15
    );
}
