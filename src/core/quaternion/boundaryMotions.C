/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "boundaryMotions.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{

//- pi
const double pi = 3.14159265358979323846;


//- A unit copy of v; zero or non-finite throws NumericalError
rbfq::Vec3 unit(const rbfq::Vec3& v, const char* what)
{
    const double n = v.norm();
    if (!(n > 0) || !std::isfinite(n))
    {
        throw rbfq::NumericalError
        (
            std::string("alignNormals: zero or non-finite ") + what
        );
    }
    return v/n;
}


//- The unit plane normal of a 2D case, checked
rbfq::Vec3 unitPlaneNormal(const rbfq::Vec3& k)
{
    const double n = k.norm();
    if (!(n > 0) || !std::isfinite(n))
    {
        throw rbfq::InputError
        (
            "planeNormal",
            "boundaryMotions: the normal of the 2D plane is zero"
        );
    }
    return k/n;
}

} // End anonymous namespace


Eigen::Quaterniond rbfq::alignNormals
(
    const Vec3& nu,
    const Vec3& nd,
    const Vec3* planeNormal
)
{
    if (planeNormal)
    {
        // 2D: rotate about k exactly, by the signed angle from nu to nd
        // measured in the plane
        const Vec3 k = unitPlaneNormal(*planeNormal);
        const Vec3 u = unit(nu - nu.dot(k)*k, "in-plane reference normal");
        const Vec3 d = unit(nd - nd.dot(k)*k, "in-plane deformed normal");
        const double angle = std::atan2(k.dot(u.cross(d)), u.dot(d));
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, k));
    }

    const Vec3 u = unit(nu, "reference normal");
    const Vec3 d = unit(nd, "deformed normal");
    const Vec3 axis = u.cross(d);
    const double s = axis.norm();
    const double c = std::max(-1.0, std::min(1.0, u.dot(d)));

    // (Anti)parallel to round-off: no axis from the cross product
    if (s < 1e-14)
    {
        if (c > 0)
        {
            return Eigen::Quaterniond::Identity();
        }
        // Half turn about a (deterministic) axis perpendicular to nu; in 3D
        // Q2 then sets the turn about the normal
        return Eigen::Quaterniond(Eigen::AngleAxisd(pi, u.unitOrthogonal()));
    }

    return Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(s, c), axis/s));
}


Eigen::Quaterniond rbfq::alignTangentEdges
(
    const Vec3& nd,
    const std::vector<Vec3>& a,
    const std::vector<Vec3>& b
)
{
    if (a.size() != b.size())
    {
        throw InputError
        (
            "edges",
            "alignTangentEdges: as many deformed as reference edges needed"
        );
    }
    const Vec3 n = unit(nd, "normal of the tangent plane");

    double sinSum = 0;
    double cosSum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const Vec3 ai = a[i] - a[i].dot(n)*n;
        const Vec3 bi = b[i] - b[i].dot(n)*n;
        sinSum += n.dot(ai.cross(bi));
        cosSum += ai.dot(bi);
    }
    if (sinSum == 0 && cosSum == 0)
    {
        return Eigen::Quaterniond::Identity();
    }
    return Eigen::Quaterniond
    (
        Eigen::AngleAxisd(std::atan2(sinSum, cosSum), n)
    );
}


std::vector<rbfq::RigidMotion> rbfq::boundaryMotions
(
    const BoundarySurface& ref,
    const PointArray& deformedPositions,
    const Vec3* planeNormal
)
{
    const int n = ref.size();
    if (deformedPositions.rows() != n)
    {
        std::ostringstream msg;
        msg << "boundaryMotions: " << deformedPositions.rows()
            << " deformed positions given for " << n << " boundary points";
        throw InputError("positions", msg.str());
    }

    if (planeNormal)
    {
        unitPlaneNormal(*planeNormal);      // checked before any work
    }

    const PointArray& xu = ref.points();
    const PointArray& xd = deformedPositions;
    const PointArray nu = ref.pointNormals(xu);
    const PointArray nd = ref.pointNormals(xd);

    std::vector<RigidMotion> motions(n);
    std::vector<Vec3> a;
    std::vector<Vec3> b;

    for (int i = 0; i < n; ++i)
    {
        const Vec3 xui = xu.row(i).transpose();
        const Vec3 xdi = xd.row(i).transpose();
        const Vec3 ndi = nd.row(i).transpose();

        Eigen::Quaterniond q =
            alignNormals(nu.row(i).transpose(), ndi, planeNormal);

        if (!planeNormal)
        {
            const std::vector<int>& nbs = ref.pointNeighbours()[i];
            a.resize(nbs.size());
            b.resize(nbs.size());
            for (std::size_t j = 0; j < nbs.size(); ++j)
            {
                a[j] = q*(xu.row(nbs[j]).transpose() - xui);
                b[j] = xd.row(nbs[j]).transpose() - xdi;
            }
            q = alignTangentEdges(ndi, a, b)*q;
        }
        q.normalize();

        motions[i] = RigidMotion(q, xdi - q*xui);
    }
    return motions;
}

// ************************************************************************* //
