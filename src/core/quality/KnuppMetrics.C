/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "KnuppMetrics.H"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace
{

//- pi (M_PI is not standard C++)
const double pi = 3.14159265358979323846;

//- Clip a metric to [0, 1]
inline double clip01(const double f)
{
    return f < 0 ? 0 : (f > 1 ? 1 : f);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Size  * * * * * * * * * * * * * * * * //

double rbfq::KnuppMetrics::relativeSize(const double v, const double vRef)
{
    if (!(v > 0) || !(vRef > 0))
    {
        return 0;
    }
    const double tau = v/vRef;
    return std::min(tau, 1/tau);
}


// * * * * * * * * * * * * * * * * Triangles * * * * * * * * * * * * * * * //

double rbfq::KnuppMetrics::triangleAlpha
(
    const Vec3& a,
    const Vec3& b,
    const Vec3& c,
    const Vec3& n
)
{
    const Vec3 s = (b - a).cross(c - a);
    const double side = s.dot(n);
    if (side > 0)
    {
        return s.norm();
    }
    if (side < 0)
    {
        return -s.norm();
    }
    return 0;
}


double rbfq::KnuppMetrics::triangleShape
(
    const Vec3& a,
    const Vec3& b,
    const Vec3& c,
    const Vec3& n
)
{
    const double alpha = triangleAlpha(a, b, c, n);
    if (!(alpha > 0))
    {
        return 0;
    }
    const Vec3 u = b - a;
    const Vec3 v = c - a;
    const double den = u.squaredNorm() + v.squaredNorm() - u.dot(v);
    return clip01(std::sqrt(3.0)*alpha/den);
}


// * * * * * * * * * * * * * * * * Tetrahedra  * * * * * * * * * * * * * * //

double rbfq::KnuppMetrics::tetAlpha
(
    const Vec3& a,
    const Vec3& b,
    const Vec3& c,
    const Vec3& d
)
{
    return (b - a).cross(c - a).dot(d - a);
}


const Eigen::Matrix3d& rbfq::KnuppMetrics::equilateralTetJacobian()
{
    static const Eigen::Matrix3d W =
        (Eigen::Matrix3d() <<
            1, 0.5,               0.5,
            0, std::sqrt(3.0)/2,  std::sqrt(3.0)/6,
            0, 0,                 std::sqrt(2.0/3.0)
        ).finished();
    return W;
}


void rbfq::KnuppMetrics::tetTerms
(
    const Vec3& a,
    const Vec3& b,
    const Vec3& c,
    const Vec3& d,
    double& detT,
    double& traceTT
)
{
    static const Eigen::Matrix3d Winv = equilateralTetJacobian().inverse();
    static const double detWinv = Winv.determinant();

    Eigen::Matrix3d A;
    A.col(0) = b - a;
    A.col(1) = c - a;
    A.col(2) = d - a;

    detT = A.determinant()*detWinv;
    traceTT = (A*Winv).squaredNorm();
}


double rbfq::KnuppMetrics::shapeFromTerms
(
    const double detT,
    const double traceTT
)
{
    if (!(detT > 0) || !(traceTT > 0))
    {
        return 0;
    }
    return clip01(3*std::cbrt(detT*detT)/traceTT);
}


double rbfq::KnuppMetrics::tetShape
(
    const Vec3& a,
    const Vec3& b,
    const Vec3& c,
    const Vec3& d
)
{
    double detT;
    double traceTT;
    tetTerms(a, b, c, d, detT, traceTT);
    return shapeFromTerms(detT, traceTT);
}


// * * * * * * * * * * * * * * * Corner metrics  * * * * * * * * * * * * * //

double rbfq::KnuppMetrics::regularPolygonAngle(const int n)
{
    return pi*(n - 2)/n;
}


double rbfq::KnuppMetrics::cornerShape2D
(
    const Vec3& e1,
    const Vec3& e2,
    const Vec3& n,
    const double beta
)
{
    // In the plane of the corner: A = [e1 e2], lambda = A^T A,
    // G = [[1, cos b], [cos b, 1]], det W = sin b, so that
    // 2 det T / trace(T^T T)
    //     = 2 sin(b) alpha / (l11 + l22 - 2 cos(b) l12)
    const Vec3 s = e1.cross(e2);
    const double side = s.dot(n);
    if (!(side > 0))
    {
        return 0;
    }
    const double alpha = s.norm();
    const double den =
        e1.squaredNorm() + e2.squaredNorm() - 2*std::cos(beta)*e1.dot(e2);
    return clip01(2*std::sin(beta)*alpha/den);
}


bool rbfq::KnuppMetrics::cornerTarget
(
    const double beta12,
    const double beta13,
    const double beta23,
    CornerTarget& t
)
{
    Eigen::Matrix3d G;
    G <<
        1,                 std::cos(beta12),  std::cos(beta13),
        std::cos(beta12),  1,                 std::cos(beta23),
        std::cos(beta13),  std::cos(beta23),  1;

    const Eigen::LLT<Eigen::Matrix3d> llt(G);
    if (llt.info() != Eigen::Success)
    {
        return false;
    }
    const double detG = G.determinant();
    if (!(detG > 1e-12))
    {
        return false;
    }

    t.gramInverse = llt.solve(Eigen::Matrix3d::Identity());
    t.detW = std::sqrt(detG);
    return true;
}


double rbfq::KnuppMetrics::cornerShape3D
(
    const Vec3& e1,
    const Vec3& e2,
    const Vec3& e3,
    const CornerTarget& t
)
{
    const double detA = e1.cross(e2).dot(e3);
    if (!(detA > 0))
    {
        return 0;
    }

    Eigen::Matrix3d A;
    A.col(0) = e1;
    A.col(1) = e2;
    A.col(2) = e3;

    // trace(T^T T) = trace(W^-T A^T A W^-1) = trace(A^T A G^-1)
    const double den = (A.transpose()*A).cwiseProduct(t.gramInverse).sum();
    const double alpha = detA/t.detW;
    return clip01(3*std::cbrt(alpha*alpha)/den);
}


// ************************************************************************* //
