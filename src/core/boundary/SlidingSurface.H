/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::SlidingSurface

Description
    The reference surface of a sliding (slip) patch, for keeping its moved
    points on it: the patch's faces split into triangles (a fan about each
    face's vertex average, as BoundarySurface sums its area vectors) and
    closestPoint(), the closest point of those triangles to a position.
    The search is exact: the triangle centroid nearest to x (a k-d tree,
    through rbfq::PointSearch) bounds the distance, and every triangle whose
    centroid lies within that bound plus the largest centroid-to-vertex
    distance is measured.  closestPointBruteForce() measures every triangle
    (for the tests).

    A surface whose points all lie within planarTolerance (relative to its
    extent) of the plane of its summed area vector is planar(): its
    closest point is then the projection on that plane.

    slide() is the sliding constraint of one point, written for any frame
    (it takes only positions, normals and surfaces): the displacement's
    components along the point's normals are taken out (the projection P of
    rbfq::SlidingProjection::fromNormals:
    I - n n for one normal, t t along the line where two planes meet, 0
    where three meet), then the moved point is put back on every curved
    surface it belongs to, by projections on each in turn until it moves
    less than the tolerance (one projection for one surface; alternating
    projections for a point where two surfaces meet, which converge to
    their intersection).

Usage
    \verbatim
    rbfq::SlidingSurface wall(boundarySurface);
    rbfq::Vec3 x = wall.closestPoint(movedPoint);
    Eigen::Matrix3d P = rbfq::SlidingProjection::fromNormals(normals);
    rbfq::Vec3 d = rbfq::SlidingSurface::slide(x0, d0, P, {&wall}, 1e-12);
    \endverbatim

SourceFiles
    SlidingSurface.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_SlidingSurface_H
#define rbfq_SlidingSurface_H

#include "rbfqTypes.H"
#include "BoundarySurface.H"
#include "PointSearch.H"

#include <Eigen/Dense>

#include <array>
#include <memory>
#include <vector>

namespace rbfq
{

class SlidingSurface
{
    // Private data

        //- The triangles' corners: the surface's points, then the faces'
        //  vertex averages
        PointArray vertices_;

        //- The triangles (indices into vertices_)
        std::vector<std::array<int, 3>> triangles_;

        //- The triangles' centroids, searched
        std::unique_ptr<PointSearch> centroids_;

        //- The largest distance of a triangle's corner from its centroid
        double maxRadius_ = 0;

        //- Are all points on one plane?
        bool planar_ = false;

        //- The plane's unit normal and a point of it (planar only)
        Vec3 normal_ = Vec3::Zero();
        Vec3 origin_ = Vec3::Zero();

        //- The extent of the surface (its bounding box's diagonal)
        double extent_ = 0;


    // Private Member Functions

        //- If triangle t's closest point to x is nearer than bestD
        //  (squared; < 0: none yet), make it the best
        void nearerOnTriangle
        (
            const Vec3& x,
            int t,
            Vec3& best,
            double& bestD
        ) const;


public:

    // Constructors

        //- From a reference surface (at least one face; InputError
        //  "faces" otherwise).  Planar if every point is within
        //  planarTolerance times the extent of the plane.
        explicit SlidingSurface
        (
            const BoundarySurface& surface,
            double planarTolerance = 1e-10
        );

        ~SlidingSurface();

        SlidingSurface(SlidingSurface&&) noexcept;
        SlidingSurface& operator=(SlidingSurface&&) noexcept;


    // Member Functions

        //- Are all the surface's points on one plane?
        bool planar() const { return planar_; }

        //- The plane's unit normal (planar surfaces)
        const Vec3& normal() const { return normal_; }

        //- A point of the plane (planar surfaces)
        const Vec3& origin() const { return origin_; }

        //- The extent of the surface (bounding-box diagonal)
        double extent() const { return extent_; }

        //- Number of triangles
        int nTriangles() const { return static_cast<int>(triangles_.size()); }

        //- The closest point to x: on the plane (planar), on the triangles
        //  otherwise
        Vec3 closestPoint(const Vec3& x) const;

        //- The closest point to x of the triangles, found by the search
        Vec3 closestOnTriangles(const Vec3& x) const;

        //- The closest point to x of the triangles, every one measured
        Vec3 closestPointBruteForce(const Vec3& x) const;

        //- The distance of x from the triangles
        double distance(const Vec3& x) const
        {
            return (closestOnTriangles(x) - x).norm();
        }

        //- The closest point to x of the triangle a b c
        static Vec3 closestOnTriangle
        (
            const Vec3& x,
            const Vec3& a,
            const Vec3& b,
            const Vec3& c
        );

        //- The sliding displacement of the point x0 whose interpolated
        //  displacement is d: P d, then the moved point put back on every
        //  surface of 'surfaces' in turn until a pass moves it less than
        //  tolerance (at most maxPasses passes)
        static Vec3 slide
        (
            const Vec3& x0,
            const Vec3& d,
            const Eigen::Matrix3d& P,
            const std::vector<const SlidingSurface*>& surfaces,
            double tolerance,
            int maxPasses = 200
        );
};

} // End namespace rbfq

#endif

// ************************************************************************* //
