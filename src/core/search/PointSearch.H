/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::PointSearch

Description
    Nearest-point and fixed-radius searches in a 3D point cloud: the one
    place of the project that talks to nanoflann (its API changed between
    1.4 and 1.5: SearchParams/SearchParameters, the result type of radius
    searches), so the rest of the code does not see which version is used.

    The cloud is copied; the k-d tree is built once, in the constructor.
    Distances returned are true (not squared) Euclidean distances.

SourceFiles
    PointSearch.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_PointSearch_H
#define rbfq_PointSearch_H

#include "rbfqTypes.H"

#include <memory>
#include <utility>
#include <vector>

namespace rbfq
{

class PointSearch
{
public:

    //- A hit: point index and distance
    typedef std::pair<int, double> Hit;

private:

    struct Tree;

    //- The points (owned: the tree refers to them)
    PointArray points_;

    //- The nanoflann tree, behind a pointer to keep nanoflann out of here
    std::unique_ptr<Tree> tree_;

public:

    //- Build the tree over a copy of the points
    explicit PointSearch(const PointArray& points);

    ~PointSearch();

    PointSearch(const PointSearch&) = delete;
    PointSearch& operator=(const PointSearch&) = delete;

    //- Number of points
    int size() const { return static_cast<int>(points_.rows()); }

    //- The points
    const PointArray& points() const { return points_; }

    //- Closest point to x: index and distance. Ties go to the lower index,
    //  so the answer does not depend on the tree's construction.
    Hit nearest(const Vec3& x) const;

    //- All points within distance r of x (r inclusive), sorted by index
    void withinRadius(const Vec3& x, double r, std::vector<Hit>& hits) const;

    //- The k points closest to x (all if fewer), by distance, ties by index
    void kNearest(const Vec3& x, int k, std::vector<Hit>& hits) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
