/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "WedgeFrame.H"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::WedgeFrame::WedgeFrame()
:
    active_(false),
    origin_(Vec3::Zero()),
    axis_(Vec3::Zero()),
    e1_(Vec3::Zero()),
    e2_(Vec3::Zero()),
    angleScale_(1),
    axisTol_(0)
{}


rbfq::WedgeFrame::WedgeFrame
(
    const Vec3& n1,
    const double c1,
    const Vec3& n2,
    const double c2,
    const Vec3& inside,
    const double angleScale,
    const double axisTol
)
:
    active_(true),
    angleScale_(angleScale),
    axisTol_(axisTol)
{
    const Vec3 e(n1.cross(n2));
    if (e.norm() < 1e-6*n1.norm()*n2.norm())
    {
        throw InputError
        (
            "wedge",
            "WedgeFrame: the two wedge planes are parallel: they have no"
            " common axis"
        );
    }
    if (!(angleScale > 0))
    {
        throw InputError("wedge", "WedgeFrame: the angle scale must be > 0");
    }
    axis_ = e.normalized();

    // The point of both planes closest to the coordinate origin
    Eigen::Matrix3d A;
    A.row(0) = n1.transpose();
    A.row(1) = n2.transpose();
    A.row(2) = axis_.transpose();
    origin_ = A.colPivHouseholderQr().solve(Vec3(c1, c2, 0));

    Vec3 q(inside - origin_);
    q -= q.dot(axis_)*axis_;
    if (q.norm() <= axisTol)
    {
        throw InputError
        (
            "wedge",
            "WedgeFrame: the point given inside the wedge is on its axis"
        );
    }
    // The centre plane bisects the two planes: its radial direction is
    // perpendicular to n1 - n2 or n1 + n2 (whichever is not along the
    // centre plane's normal), on the side of the mesh
    const Vec3 bis1((n1 - n2).cross(axis_));
    const Vec3 bis2((n1 + n2).cross(axis_));
    Vec3 r(bis1.norm() > bis2.norm() ? bis1 : bis2);
    // Of the two candidate bisectors, the one that holds the mesh
    if (std::abs(r.normalized().dot(q.normalized())) < 0.5)
    {
        r = (bis1.norm() > bis2.norm() ? bis2 : bis1);
    }
    e1_ = r.normalized();
    if (e1_.dot(q) < 0)
    {
        e1_ = -e1_;
    }
    e2_ = axis_.cross(e1_);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

rbfq::Vec3 rbfq::WedgeFrame::radial(const Vec3& x) const
{
    Vec3 q(x - origin_);
    q -= q.dot(axis_)*axis_;
    const double r = q.norm();
    return r > axisTol_ ? Vec3(q/r) : e1_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double rbfq::WedgeFrame::radius(const Vec3& x) const
{
    Vec3 q(x - origin_);
    q -= q.dot(axis_)*axis_;
    return q.norm();
}


rbfq::Vec3 rbfq::WedgeFrame::toSlab(const Vec3& x) const
{
    const Vec3 q(x - origin_);
    const double a = q.dot(axis_);
    const double u = q.dot(e1_);
    const double v = q.dot(e2_);
    const double r = std::sqrt(u*u + v*v);
    const double phi = r > axisTol_ ? std::atan2(v, u) : 0.0;
    return Vec3(a, r, angleScale_*phi);
}


rbfq::Vec3 rbfq::WedgeFrame::fromSlab(const Vec3& s) const
{
    const double phi = s[2]/angleScale_;
    return
        origin_ + s[0]*axis_
      + s[1]*(std::cos(phi)*e1_ + std::sin(phi)*e2_);
}


rbfq::Vec3 rbfq::WedgeFrame::slabDisplacement
(
    const Vec3& x,
    const Vec3& d
) const
{
    Vec3 ds(toSlab(x + d) - toSlab(x));
    ds[2] = 0;
    return ds;
}


rbfq::Vec3 rbfq::WedgeFrame::physicalDisplacement
(
    const Vec3& x,
    const Vec3& ds
) const
{
    if (ds[0] == 0 && ds[1] == 0)
    {
        return Vec3::Zero();
    }
    const Vec3 q(x - origin_);
    const double u = q.dot(e1_);
    const double v = q.dot(e2_);
    const double r = std::sqrt(u*u + v*v);
    if (r <= axisTol_)
    {
        // On the axis: along it only
        return ds[0]*axis_;
    }
    // The new (a, r) at x's own angle: x + da e + dr e_r(x) exactly
    const Vec3 er((u*e1_ + v*e2_)/r);
    return ds[0]*axis_ + ds[1]*er;
}


rbfq::Vec3 rbfq::WedgeFrame::meridional(const Vec3& x, const Vec3& v) const
{
    return Vec3(v.dot(axis_), v.dot(radial(x)), 0);
}


double rbfq::WedgeFrame::offWedge(const Vec3& x0, const Vec3& x1) const
{
    Vec3 q(x1 - origin_);
    q -= q.dot(axis_)*axis_;
    if (onAxis(x0))
    {
        return q.norm();
    }
    const Vec3 er(radial(x0));
    const double qr = q.dot(er);
    const double qp = q.dot(axis_.cross(er));
    return qr >= 0 ? std::abs(qp) : std::sqrt(qr*qr + qp*qp);
}


double rbfq::WedgeFrame::axisDeparture
(
    const Vec3& originImage,
    const Vec3& axisPointImage,
    const double length
) const
{
    return std::max
    (
        std::max(radius(originImage), radius(axisPointImage)),
        (axisPointImage - originImage - length*axis_).norm()
    );
}

// ************************************************************************* //
