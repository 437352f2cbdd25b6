/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

InNamespace
    rbfq

Description
    A quaternion and a translation at every point of a moving boundary
    patch (doc/method.md), from the patch's reference surface and its
    deformed positions:

    1. Q1 turns the reference unit normal n_u onto the deformed one n_d
       (area-weighted point normals, BoundarySurface::pointNormals): axis
       n_u x n_d, angle acos(n_u . n_d) (evaluated as
       atan2(|n_u x n_d|, n_u . n_d), the same angle without acos's loss of
       accuracy near 0 and pi).  Parallel normals give the identity,
       opposite ones a half turn about an axis perpendicular to n_u.
    2. In 3D, Q2 turns about n_d by the least-squares angle that carries the
       point's edge vectors (neighbour minus point) of the Q1-rotated
       reference patch onto those of the deformed patch, both projected on
       the tangent plane of n_d:
           theta = atan2(sum n_d . (a_i x b_i), sum a_i . b_i)
       (it minimizes sum |R(theta) a_i - b_i|^2).  If no edge has a
       tangential part theta is 0.  In 2D, Q2 is the identity.
    3. Q = Q2 Q1 (normalized), T = x_d - Q x_u Q*.

    For a patch moving as a rigid body every point gets that body's
    rotation exactly (up to round-off).

    2D (one-cell-thick) cases pass the unit normal k of the mesh plane: the
    normals are projected on the plane before they are aligned and the
    rotation is built about k itself, so round-off cannot tilt its axis.
    For k along a coordinate axis (the OpenFOAM case) the quaternion's
    other two vector components are exactly 0, the rotation keeps k . x
    bit for bit, and an in-plane motion gives a T with exactly no component
    along k (to round-off for any other k).

    Static patches are not passed here: their motion is the identity.

SourceFiles
    boundaryMotions.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_boundaryMotions_H
#define rbfq_boundaryMotions_H

#include "rbfqTypes.H"
#include "RigidMotion.H"
#include "BoundarySurface.H"

#include <Eigen/Geometry>

#include <vector>

namespace rbfq
{

//- Q1: the rotation turning the normal nu onto nd (both normalized here;
//  a zero vector throws NumericalError).  planeNormal: the unit normal of
//  the plane of a 2D case (the rotation is then exactly about it, nu and nd
//  projected on the plane first), nullptr in 3D.
Eigen::Quaterniond alignNormals
(
    const Vec3& nu,
    const Vec3& nd,
    const Vec3* planeNormal = nullptr
);

//- Q2: the rotation about the unit normal nd by the least-squares angle
//  that carries the edge vectors a[i] onto b[i] in the tangent plane of nd
//  (both projected on it here).  Identity if no edge is tangential.
Eigen::Quaterniond alignTangentEdges
(
    const Vec3& nd,
    const std::vector<Vec3>& a,
    const std::vector<Vec3>& b
);

//- The rigid motion of every point of the surface: deformedPositions has
//  one row per point of ref (same order and topology).  planeNormal: unit
//  normal of the plane of a one-cell-thick 2D case, nullptr in 3D.
std::vector<RigidMotion> boundaryMotions
(
    const BoundarySurface& ref,
    const PointArray& deformedPositions,
    const Vec3* planeNormal = nullptr
);

} // End namespace rbfq

#endif

// ************************************************************************* //
