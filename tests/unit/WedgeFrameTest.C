// Unit tests: the meridional frame of a wedge mesh and its slab map

#include "WedgeFrame.H"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace
{

// A 5 degree wedge about the axis through o along e, its centre plane
// spanned by e and e1: the frame, and the rotation taking x, y, z to e,
// e1, e2
struct Wedge
{
    Eigen::Matrix3d Q;
    rbfq::Vec3 o;
    double alpha;
    rbfq::WedgeFrame frame;

    Wedge(const Eigen::Matrix3d& rot, const rbfq::Vec3& origin)
    :
        Q(rot),
        o(origin),
        alpha(2.5*M_PI/180)
    {
        // Outward normals of the front (z > 0) and back planes, in the
        // reference frame, then turned and offset
        const rbfq::Vec3 nf(Q*rbfq::Vec3(0, -std::sin(alpha), std::cos(alpha)));
        const rbfq::Vec3 nb(Q*rbfq::Vec3(0, -std::sin(alpha), -std::cos(alpha)));
        frame = rbfq::WedgeFrame
        (
            nf, nf.dot(o), nb, nb.dot(o), point(1, 1, 0), 2.0, 1e-12
        );
    }

    //- The point at axial a, radius r, angle phi
    rbfq::Vec3 point(double a, double r, double phi) const
    {
        return o + Q*rbfq::Vec3(a, r*std::cos(phi), r*std::sin(phi));
    }

    //- The signed distance of x from the front plane
    double fromFront(const rbfq::Vec3& x) const
    {
        const rbfq::Vec3 nf(Q*rbfq::Vec3(0, -std::sin(alpha), std::cos(alpha)));
        return nf.dot(x - o);
    }
};

Eigen::Matrix3d turned()
{
    return
    (
        Eigen::AngleAxisd(0.7, rbfq::Vec3(1, 2, 3).normalized())
      * Eigen::AngleAxisd(-0.3, rbfq::Vec3(0, 1, 0))
    ).toRotationMatrix();
}

} // End anonymous namespace


TEST(WedgeFrame, FindsTheAxisFromTheTwoPlanes)
{
    const Wedge w(turned(), rbfq::Vec3(0.3, -1.2, 2.0));
    const rbfq::WedgeFrame& f = w.frame;
    // The axis: parallel to Q x, through o
    EXPECT_NEAR(std::abs(f.axis().dot(w.Q.col(0))), 1, 1e-14);
    EXPECT_LT(f.radius(w.o), 1e-14);
    EXPECT_LT(f.radius(w.o + 5*w.Q.col(0)), 1e-13);
    // The centre plane's radial direction points at the mesh
    EXPECT_NEAR(f.e1().dot(w.Q.col(1)), 1, 1e-14);
    EXPECT_NEAR(std::abs(f.e2().dot(w.Q.col(2))), 1, 1e-14);
}


TEST(WedgeFrame, MapsTheWedgePlanesToTheSlabFaces)
{
    const Wedge w(turned(), rbfq::Vec3(0.3, -1.2, 2.0));
    const rbfq::WedgeFrame& f = w.frame;
    const double sgn = f.e2().dot(w.Q.col(2));
    for (const double phi : {-w.alpha, 0.0, w.alpha})
    {
        const rbfq::Vec3 x(w.point(0.4, 0.8, phi));
        const rbfq::Vec3 s(f.toSlab(x));
        const double a = (x - f.origin()).dot(f.axis());
        EXPECT_NEAR(s[0], a, 1e-14);
        EXPECT_NEAR(s[1], 0.8, 1e-14);
        EXPECT_NEAR(s[2], 2.0*sgn*phi, 1e-14);
        EXPECT_LT((f.fromSlab(s) - x).norm(), 1e-14);
    }
    // On the axis: angle 0
    EXPECT_EQ(f.toSlab(w.o + 0.5*f.axis())[2], 0);
}


TEST(WedgeFrame, DisplacementKeepsPointsOnTheirPlanesAndTheAxis)
{
    const Wedge w(turned(), rbfq::Vec3(0.3, -1.2, 2.0));
    const rbfq::WedgeFrame& f = w.frame;
    const rbfq::Vec3 ds(0.3, -0.25, 7.0);    // z is ignored
    const rbfq::Vec3 x(w.point(0.4, 0.8, w.alpha));
    const rbfq::Vec3 x1(x + f.physicalDisplacement(x, ds));
    EXPECT_LT(std::abs(w.fromFront(x)), 1e-14);
    EXPECT_LT(std::abs(w.fromFront(x1)), 1e-14);
    const rbfq::Vec3 s0(f.toSlab(x)), s1(f.toSlab(x1));
    EXPECT_NEAR(s1[0] - s0[0], 0.3, 1e-14);
    EXPECT_NEAR(s1[1] - s0[1], -0.25, 1e-14);
    EXPECT_NEAR(s1[2], s0[2], 1e-13);
    // An axis point moves along the axis only
    const rbfq::Vec3 xa(w.o + 0.2*f.axis());
    EXPECT_LT(f.radius(xa + f.physicalDisplacement(xa, ds)), 1e-14);
    // No motion: exactly none
    EXPECT_EQ(f.physicalDisplacement(x, rbfq::Vec3(0, 0, 1)).norm(), 0);
}


TEST(WedgeFrame, SlabSeesAxialTranslationAndNotTheSpin)
{
    const Wedge w(turned(), rbfq::Vec3(0.3, -1.2, 2.0));
    const rbfq::WedgeFrame& f = w.frame;
    const rbfq::Vec3 x(w.point(0.4, 0.8, -w.alpha));
    const rbfq::Vec3 t(f.slabDisplacement(x, 0.1*f.axis()));
    EXPECT_NEAR(t[0], 0.1, 1e-14);
    EXPECT_NEAR(t[1], 0, 1e-14);
    EXPECT_EQ(t[2], 0);
    // A spin about the axis changes no (a, r)
    const Eigen::AngleAxisd spin(0.01, f.axis());
    const rbfq::Vec3 xs(f.origin() + spin*(x - f.origin()));
    EXPECT_LT(f.slabDisplacement(x, xs - x).norm(), 1e-14);
    // ... but it leaves x's plane (what a condition may not do)
    EXPECT_NEAR(f.offWedge(x, xs), 0.8*std::sin(0.01), 1e-14);
    EXPECT_LT(f.offWedge(x, x + 0.1*f.axis() + 0.05*(x - f.origin())), 1e-14);
}


TEST(WedgeFrame, AxisDepartureTellsAxisymmetricRigidMotions)
{
    const Wedge w(turned(), rbfq::Vec3(0.3, -1.2, 2.0));
    const rbfq::WedgeFrame& f = w.frame;
    const rbfq::Vec3 o(f.origin()), p(f.origin() + f.axis());
    auto departure = [&](const Eigen::Matrix3d& R, const rbfq::Vec3& c,
                         const rbfq::Vec3& t)
    {
        return f.axisDeparture(c + R*(o - c) + t, c + R*(p - c) + t, 1.0);
    };
    const Eigen::Matrix3d I(Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d spin(Eigen::AngleAxisd(0.3, f.axis()).toRotationMatrix());
    const Eigen::Matrix3d tilt(Eigen::AngleAxisd(0.01, f.e2()).toRotationMatrix());
    // Along and about the axis: none
    EXPECT_LT(departure(I, o, 0.2*f.axis()), 1e-14);
    EXPECT_LT(departure(spin, o + 3*f.axis(), -0.1*f.axis()), 1e-14);
    // Off the axis, about an offset parallel axis, about another axis
    EXPECT_GT(departure(I, o, 1e-3*f.e1()), 0.9e-3);
    EXPECT_GT(departure(spin, o + 0.01*f.e1(), rbfq::Vec3::Zero()), 1e-3);
    EXPECT_GT(departure(tilt, o, rbfq::Vec3::Zero()), 0.9e-2);
    // A reversed axis
    const Eigen::Matrix3d flip(Eigen::AngleAxisd(M_PI, f.e1()).toRotationMatrix());
    EXPECT_GT(departure(flip, o, rbfq::Vec3::Zero()), 1.9);
}


TEST(WedgeFrame, MeridionalNormalOfAConeSurface)
{
    const Wedge w(Eigen::Matrix3d::Identity(), rbfq::Vec3::Zero());
    const rbfq::WedgeFrame& f = w.frame;
    // The cone r = a tan(30 deg): its normal at angle phi is
    // (-sin 30, cos 30 e_r(phi))
    const double phi = w.alpha;
    const rbfq::Vec3 er(0, std::cos(phi), std::sin(phi));
    const rbfq::Vec3 n(rbfq::Vec3(-0.5, 0, 0) + std::sqrt(0.75)*er);
    const rbfq::Vec3 x(w.point(1, std::tan(M_PI/6), phi));
    const rbfq::Vec3 m(f.meridional(x, n));
    EXPECT_NEAR(m[0], -0.5, 1e-15);
    EXPECT_NEAR(m[1], std::sqrt(0.75), 1e-15);
    EXPECT_EQ(m[2], 0);
}


TEST(WedgeFrame, ParallelPlanesAreAnInputError)
{
    EXPECT_THROW
    (
        rbfq::WedgeFrame
        (
            rbfq::Vec3(0, 0, 1), 0, rbfq::Vec3(0, 0, -1), -1,
            rbfq::Vec3(1, 1, 0), 1, 1e-12
        ),
        rbfq::InputError
    );
}
