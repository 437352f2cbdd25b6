// Unit-test helper: rigid turns about a line, shared by the rigidMotionRbf
// and rotation-taper tests

#ifndef rbfqTest_turnAbout_H
#define rbfqTest_turnAbout_H

#include "RigidMotion.H"

#include <Eigen/Geometry>

#include <cmath>

namespace rbfqTest
{

const double deg = M_PI/180;

typedef Eigen::AngleAxisd AngleAxis;

// A turn by angle about the line through p with the given axis
inline rbfq::RigidMotion turnAbout
(
    const rbfq::Vec3& p,
    const rbfq::Vec3& axis,
    double angle
)
{
    const Eigen::Quaterniond q(AngleAxis(angle, axis.normalized()));
    return rbfq::RigidMotion(q, p - q*p);
}

} // End namespace rbfqTest

#endif
