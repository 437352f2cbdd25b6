/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Directed Hausdorff distances: the largest distance from a point of one
    cloud to the closest point of another, the positions first mapped by a
    projection (e.g. into the plane of a 2D case, or into the meridional
    plane (axial coordinate, radius) of an axisymmetric wedge case).

    What the default support radius of a compact kernel is made of
    (rbfQuaternionMotionSolver): the largest distance from a static
    boundary point to the closest moving-patch point, so that every moving
    point's support reaches the farthest fixed wall.

    One k-d tree over the target cloud (PointSearch), O(n log m).

Usage
    \verbatim
    // the static centres' reach to the moving ones, in the plane of 2D
    const double rs = rbfq::staticToMovingDistance(positions, bodies);

    // in the meridional plane of a wedge about the x axis
    const rbfq::PointProjection meridional = [](const rbfq::Vec3& x)
    {
        return rbfq::Vec3(x(0), std::hypot(x(1), x(2)), 0);
    };
    const double rw = rbfq::staticToMovingDistance(positions, bodies, meridional);
    \endverbatim

SourceFiles
    HausdorffDistance.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_HausdorffDistance_H
#define rbfq_HausdorffDistance_H

#include "rbfqTypes.H"

#include <functional>
#include <vector>

namespace rbfq
{

//- A map of positions applied before the distances are measured (empty:
//  the identity)
typedef std::function<Vec3(const Vec3&)> PointProjection;

//- The largest distance from a row of from to the closest row of to, both
//  mapped by projection: 0 if from is empty; InputError if to is empty and
//  from is not
double largestNearestDistance
(
    const PointArray& from,
    const PointArray& to,
    const PointProjection& projection = PointProjection()
);

//- Of a set of centres labelled by body (a moving body's index, or < 0 for
//  the static patches): the largest distance from a static centre to the
//  closest moving one, positions mapped by projection; 0 if there is no
//  static centre; InputError if there is none moving
double staticToMovingDistance
(
    const PointArray& centres,
    const std::vector<int>& bodies,
    const PointProjection& projection = PointProjection()
);

} // End namespace rbfq

#endif

// ************************************************************************* //
