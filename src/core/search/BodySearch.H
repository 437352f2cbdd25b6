/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::BodySearch

Description
    Nearest-point searches in a point cloud whose points belong to bodies
    (one integer label per point, any value, negative ones included): the
    closest point of each body other than a given one, or the distance to
    the closest point of any other body.  What the rotation taper of
    rigidMotionRbf (RotationTaper) and the gap-aware hybrid blend
    (HybridBlend) need to see how close another body is.

    One PointSearch per body, over that body's points, built once in the
    constructor.  Hits are (index into the points given to the
    constructor, distance); within a body, ties go to the lower index
    (PointSearch::nearest).  Bodies are taken by ascending label.

SourceFiles
    BodySearch.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_BodySearch_H
#define rbfq_BodySearch_H

#include "rbfqTypes.H"
#include "PointSearch.H"

#include <limits>
#include <memory>
#include <vector>

namespace rbfq
{

class BodySearch
{
public:

    //- A hit: index into the points and distance
    typedef PointSearch::Hit Hit;

private:

    //- The body labels, ascending
    std::vector<int> labels_;

    //- Per body: the indices of its points, ascending
    std::vector<std::vector<int>> members_;

    //- Per body: the tree over its points (in the order of members_)
    std::vector<std::unique_ptr<PointSearch>> trees_;

public:

    //- Group the points by body (one label per point, else InputError)
    //  and build one tree per body.  No points: no bodies.
    BodySearch(const PointArray& points, const std::vector<int>& bodies);

    BodySearch(const BodySearch&) = delete;
    BodySearch& operator=(const BodySearch&) = delete;

    //- Number of bodies
    int nBodies() const { return static_cast<int>(labels_.size()); }

    //- The body labels, ascending
    const std::vector<int>& labels() const { return labels_; }

    //- The closest point to x of every body other than the one labelled
    //  body, if it is closer than radius (strictly; default: no cut-off),
    //  by ascending body label
    void nearestOfOthers
    (
        const Vec3& x,
        int body,
        std::vector<Hit>& hits,
        double radius = std::numeric_limits<double>::infinity()
    ) const;

    //- Distance from x to the closest point of any body other than the one
    //  labelled body (infinity if there is none)
    double distanceToOthers(const Vec3& x, int body) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
