/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::BoundarySurface

Description
    The surface of a boundary patch in the reference configuration: its
    points and its polygonal faces (local point indices, ordered so that the
    right-hand rule gives the outward area vector, as in OpenFOAM), with the
    point-face and point-point (sharing a face edge) connectivity built once.

    pointNormals() returns the area-weighted point normals of the reference
    or of any deformed positions with the same topology: the normalized sum
    of the area vectors of the faces around the point.  A face's area vector
    is summed over a triangle fan about the face's vertex average, which is
    the polygon's vector area (exact for warped faces too) and keeps the
    round-off small.

    merged() builds one surface from pieces that share points (a patch split
    across processors and gathered, or several patches of one body): points
    closer than a tolerance become one.  The merged points are sorted
    lexicographically and the faces put in a canonical order, so the result
    does not depend on the order of the pieces.

Usage
    \verbatim
    // One patch on one processor
    rbfq::BoundarySurface s(patchPoints, patchFaces);
    rbfq::PointArray n0 = s.pointNormals(s.points());
    rbfq::PointArray n  = s.pointNormals(deformedPoints);

    // Gathered pieces
    std::vector<std::vector<int>> map;
    rbfq::BoundarySurface all =
        rbfq::BoundarySurface::merged(refPieces, facePieces, 1e-9, map);
    rbfq::PointArray xd =
        rbfq::BoundarySurface::mergedPositions(deformedPieces, map, all.size());
    \endverbatim

SourceFiles
    BoundarySurface.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_BoundarySurface_H
#define rbfq_BoundarySurface_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class BoundarySurface
{
public:

    //- A polygon: indices into the surface's points
    typedef std::vector<int> Face;

    //- A list of polygons
    typedef std::vector<Face> FaceList;


private:

    // Private data

        //- Reference positions, one per row
        PointArray points_;

        //- The faces
        FaceList faces_;

        //- For every point, the faces that use it (ascending)
        std::vector<std::vector<int>> pointFaces_;

        //- For every point, the points sharing a face edge with it (ascending)
        std::vector<std::vector<int>> pointNeighbours_;


    // Private Member Functions

        //- Check the faces and build the connectivity
        void buildAddressing();


public:

    // Constructors

        //- An empty surface
        BoundarySurface();

        //- From reference points and faces.  A face with fewer than three
        //  points or an index out of range throws InputError("faces").
        BoundarySurface(const PointArray& points, const FaceList& faces);

        //- Merge pieces that share points.  Points of all pieces closer than
        //  mergeTolerance (>= 0; transitively) become one merged point, at
        //  the lexicographically smallest of their positions; the merged
        //  points are sorted lexicographically.  pieceToMerged[p][i] is the
        //  merged index of point i of piece p.  Faces are renumbered, each
        //  rotated to start at its smallest index (orientation kept), sorted,
        //  and a face present in two pieces is kept once.  A face that
        //  loses a vertex to the merge throws InputError("mergeTolerance").
        static BoundarySurface merged
        (
            const std::vector<PointArray>& pieces,
            const std::vector<FaceList>& pieceFaces,
            double mergeTolerance,
            std::vector<std::vector<int>>& pieceToMerged
        );

        //- Positions of the merged points from per-piece positions (e.g. the
        //  deformed ones) through the map that merged() returned.  The copies
        //  of a point should agree; if they do not, the lexicographically
        //  smallest is taken (independent of the order of the pieces).
        static PointArray mergedPositions
        (
            const std::vector<PointArray>& pieces,
            const std::vector<std::vector<int>>& pieceToMerged,
            int nMerged
        );


    // Member Functions

        //- Number of points
        int size() const { return static_cast<int>(points_.rows()); }

        //- Reference positions
        const PointArray& points() const { return points_; }

        //- The faces
        const FaceList& faces() const { return faces_; }

        //- Faces around every point
        const std::vector<std::vector<int>>& pointFaces() const
        {
            return pointFaces_;
        }

        //- Edge neighbours of every point
        const std::vector<std::vector<int>>& pointNeighbours() const
        {
            return pointNeighbours_;
        }

        //- Area vector of a face for the given positions (right-hand rule)
        static Vec3 faceAreaVector(const PointArray& positions, const Face& f);

        //- Unit area-weighted point normals for the given positions (the
        //  reference ones or deformed ones, one row per point).  A point
        //  whose faces' area vectors sum to zero, or that has no face,
        //  throws NumericalError; wrong row count throws InputError.
        PointArray pointNormals(const PointArray& positions) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
