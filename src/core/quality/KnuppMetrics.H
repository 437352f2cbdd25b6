/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::KnuppMetrics

Description
    Knupp's algebraic quality metrics of single elements (P.M. Knupp,
    "Algebraic mesh quality metrics", SIAM J. Sci. Comput. 23, 2001), as
    doc/method.md states them: the formulas only, on points given by
    the caller.  MeshQuality applies them to the cells of a mesh.

    Notation: A is the Jacobian of an element at a corner (its columns are
    the edge vectors leaving the corner), lambda = A^T A, alpha = det A.

    - Relative size: tau = V/V_ref, f_size = min(tau, 1/tau); 0 when V or
      V_ref is not positive.
    - Triangle shape: f_shape = sqrt(3) alpha / (lambda11 + lambda22 -
      lambda12); 1 for an equilateral triangle, 0 for a degenerate or
      inverted one.  The triangle is measured in its own plane: |alpha| is
      twice its area, and the sign of alpha is that of (b-a)x(c-a) . n for
      the plane normal n given by the caller, so that a triangle turned
      over (an inverted in-plane face of a 2D mesh) gets 0.  The value does
      not depend on the corner chosen (lambda11 + lambda22 - lambda12 is
      half the sum of the squared edge lengths).
    - Tetrahedron shape: f_shape = 3 alpha^(2/3) / trace(T^T T), T = A W^-1
      with W the Jacobian of the unit equilateral tetrahedron and alpha =
      det T (= det A / det W, so that the metric is 1 for any equilateral
      tetrahedron, whatever its size); 0 when det A <= 0.
    - Corner metrics (Knupp's own construction for quadrilaterals and
      hexahedra, generalized): the same two formulas with W the Jacobian of
      the corner of an ideal element.  Only the Gram matrix G = W^T W
      matters (trace(T^T T) = trace(lambda G^-1), det W = sqrt(det G)), and
      for a corner whose faces are regular polygons of unit edge, G_ij is
      the cosine of the angle, in the face that holds edges i and j, of the
      regular polygon with that many points.  With 60 degrees (triangles)
      the corner metrics reduce exactly to the triangle and tetrahedron
      formulas above; with 90 degrees (squares) they are Knupp's
      quadrilateral and hexahedron corner shapes.

    Every metric returned lies in [0, 1] (values that round above 1 are
    clipped).

SourceFiles
    KnuppMetrics.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_KnuppMetrics_H
#define rbfq_KnuppMetrics_H

#include "rbfqTypes.H"

#include <Eigen/Core>

namespace rbfq
{

class KnuppMetrics
{
public:

    //- The ideal corner of a 3D corner metric: G^-1 and det W = sqrt(det G)
    struct CornerTarget
    {
        //- Inverse of the Gram matrix W^T W of the ideal corner
        Eigen::Matrix3d gramInverse;

        //- Determinant of W (the ideal corner's volume factor)
        double detW;
    };


    // Size

        //- f_size = min(tau, 1/tau), tau = v/vRef; 0 unless both positive
        static double relativeSize(const double v, const double vRef);


    // Triangles (in 3D space, oriented by a plane normal)

        //- Signed twice-area of triangle (a, b, c): |(b-a)x(c-a)|, with the
        //  sign of (b-a)x(c-a) . n (0 when that product is 0)
        static double triangleAlpha
        (
            const Vec3& a,
            const Vec3& b,
            const Vec3& c,
            const Vec3& n
        );

        //- Knupp's triangle shape of (a, b, c), oriented by the normal n
        static double triangleShape
        (
            const Vec3& a,
            const Vec3& b,
            const Vec3& c,
            const Vec3& n
        );


    // Tetrahedra

        //- det[b-a, c-a, d-a]: six times the signed volume
        static double tetAlpha
        (
            const Vec3& a,
            const Vec3& b,
            const Vec3& c,
            const Vec3& d
        );

        //- Knupp's tetrahedron shape of (a, b, c, d), positive orientation
        //  when tetAlpha > 0
        static double tetShape
        (
            const Vec3& a,
            const Vec3& b,
            const Vec3& c,
            const Vec3& d
        );

        //- The two terms of tetShape: det T (signed) and trace(T^T T),
        //  T = A W^-1, A = [b-a, c-a, d-a]
        static void tetTerms
        (
            const Vec3& a,
            const Vec3& b,
            const Vec3& c,
            const Vec3& d,
            double& detT,
            double& traceTT
        );

        //- 3 detT^(2/3) / traceTT, clipped to [0, 1]; 0 unless detT > 0.
        //  With the terms of one tetrahedron this is tetShape; with the
        //  means of the terms of several, the shape of their union taken
        //  as one piece (MeshQuality's face pyramids)
        static double shapeFromTerms(const double detT, const double traceTT);

        //- The Jacobian W of the unit equilateral tetrahedron (0, x unit,
        //  60 degrees in the x-y plane, apex above), upper triangular
        static const Eigen::Matrix3d& equilateralTetJacobian();


    // Corner metrics

        //- Interior angle of the regular polygon with n points [rad]
        static double regularPolygonAngle(const int n);

        //- Shape of a planar corner with edges e1 (to the next point) and
        //  e2 (to the previous point), e1 x e2 along +n when the corner is
        //  valid, against the ideal corner of angle beta [rad].
        //  beta = 60 deg gives triangleShape, 90 deg Knupp's quad corner.
        static double cornerShape2D
        (
            const Vec3& e1,
            const Vec3& e2,
            const Vec3& n,
            const double beta
        );

        //- The ideal 3D corner with unit edges and the given face angles
        //  [rad] between edges (1,2), (1,3) and (2,3).  False (and t
        //  untouched) when no such corner exists (G not positive definite).
        static bool cornerTarget
        (
            const double beta12,
            const double beta13,
            const double beta23,
            CornerTarget& t
        );

        //- Shape of the 3D corner with edges e1, e2, e3 (right-handed,
        //  det[e1 e2 e3] > 0, when valid) against the ideal corner t:
        //  3 det(T)^(2/3) / trace(T^T T), T = A W^-1
        static double cornerShape3D
        (
            const Vec3& e1,
            const Vec3& e2,
            const Vec3& e3,
            const CornerTarget& t
        );
};

} // End namespace rbfq

#endif

// ************************************************************************* //
