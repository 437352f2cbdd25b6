/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MeshQuality

Description
    Knupp's cell metrics f_size, f_shape and f_ss = f_size f_shape of every
    cell of a polyhedral mesh, against the same cell in a reference mesh
    (doc/method.md; formulas in KnuppMetrics), and whether each cell
    is valid for OpenFOAM.

    Geometry as OpenFOAM computes it (primitiveMeshFaceCentresAndAreas,
    primitiveMeshCellCentresAndVols): face centres and area vectors from
    triangles fanned about the face's point average; cell volumes from
    face pyramids about the average of the face centres; cell centres the
    volume-weighted centres of those pyramids.

    Validity: OpenFOAM's criterion.
        A cell is invalid when checkMesh and polyMesh::checkMeshMotion
        count it as a failure:
        - its volume is not positive ("Zero or negative cell volume
          detected": inverted), or
        - one of its face pyramids is wrongly oriented ("Error in face
          pyramids: N faces are incorrectly oriented"): the pyramid from
          the cell centre to a face, (1/3) S_f . (c_f - c_cell) for a face
          the cell owns (its negative for a face whose neighbour it is),
          is below -1e-15 (OpenFOAM's -SMALL, as checkMesh and
          checkMeshMotion call checkFacePyramids).  The rules are
          MeshValidity's, which the motion solver's check uses too.
        Values::nWrongPyramids counts the wrong pyramids, one per (cell,
        face), which is checkMesh's N (it counts a face twice when both of
        its pyramids are wrong) in serial and in parallel alike.  On
        meshes of hexahedra and polyhedra face pyramids turn over long
        before volumes do (a concave corner puts the cell centre behind a
        face).  Cell volume, face pyramids and the cell centre are always
        those of the 3D cell, also for 2D meshes.

    Size.
        The measure of a cell is its volume (3D), or (2D, a cell with an
        in-plane face) the signed area of its in-plane face: its area,
        negative when its area vector points against the cell's outward
        direction (face centre minus the average of the cell's points,
        which keeps its sign when the face turns over).  A cell is inverted when its measure is not
        positive; for 3D cells that is checkMesh's zero or negative
        volume.  f_size = min(tau, 1/tau), tau = measure / reference
        measure.

    Shape: which cells get which metric (decided once, from the topology).
        - 2D triangle: Knupp's triangle shape (exact, doc/method.md), oriented
          by the cell's outward direction.
        - 2D quadrilateral: Knupp's quadrilateral shape, the harmonic mean
          of the four corner shapes with the square's corner as target
          (KnuppMetrics::cornerShape2D at 90 degrees); 1 for a square.
        - 2D polygon of 5 or more points: triangles fanned about the
          face's point average, harmonic mean of their triangle shapes
          (a regular hexagon gives 1, a regular pentagon 0.974, a regular
          octagon 0.947; corner targets would give 0 at the straight
          corners of hanging nodes).
        - Tetrahedron: Knupp's tetrahedron shape (exact, doc/method.md).
        - Cells with triangle and quadrilateral faces only (hexahedra,
          prisms, pyramids, and the like): the harmonic mean of the corner
          shapes at every point shared by exactly three faces, the target
          corner having the angles of the regular faces that meet there
          (90 degrees for a quadrilateral, 60 for a triangle).  This is
          Knupp's hexahedron shape (1 for a cube); it gives 1 for a prism
          with equilateral ends and square sides and, at its four base
          corners, for the square pyramid with all edges equal.  A point
          shared by more faces (a pyramid's apex) has no corner of its own
          but is the end of the corners' edges, so that its moves count.
        - Any other cell (polyhedra, cells with hanging points on split
          faces, whose straight corners the corner metric would call
          degenerate): OpenFOAM's own decomposition, tetrahedra from the
          cell centre, the face centre and each edge of each face (the
          tetrahedra of one face add up to its face pyramid), harmonic
          mean of their tetrahedron shapes.  Not 1 for an ideal cell (a
          cube cut this way gives 0.80): these values compare such cells
          with each other, not with the ideal cells above.
        The harmonic mean n / sum(1/f_k) is Knupp's own way of combining
        corner shapes (his quadrilateral and hexahedron metrics are exactly
        that); it is 0 as soon as one corner or piece is degenerate or
        inverted, and still sees every corner (a minimum would not).
        VTK's vtkMeshQuality (Verdict) takes the minimum of the corner
        shapes for quadrilaterals and hexahedra instead: the two agree when
        all corners are alike (parallelograms, parallelepipeds), and
        Verdict's value is never the larger (tests/integration/qualityVtk).

    A valid cell never gets f_shape = 0.
        A cell can be valid for OpenFOAM while a corner metric is 0: a
        snapped hexahedron with a flat or concave corner (non-positive
        corner Jacobian), an arrowhead quadrilateral.  A corner counts as
        flat when det A <= 1e-6 |e1| |e2| |e3| (2D: |e1 x e2| <= 1e-6 |e1|
        |e2|), so that corners flat up to round-off (snapped onto a plane)
        are flat, whatever the sign of their rounding.  Such a cell gets
        instead the shape of the decomposition above (2D: triangles fanned
        about the cell centre projected on the in-plane face), each face
        whose tetrahedra are not all positive (a warped face) taken as one
        piece, its face pyramid, with the mean det T and the mean
        trace(T^T T) of its tetrahedra in Knupp's formula
        (KnuppMetrics::shapeFromTerms).  Every piece is then positive when
        the cell is valid: the triangles' areas have the signs of the side
        faces' pyramids, a face pyramid is positive by validity (unless it
        is flat to round-off, between -1e-15 and 0).  The switch is not
        continuous: a corner about to flatten (det A just above the
        tolerance) gives a small value, a flat one the decomposition's.  It is the valid reference cells that
        matter most: with f_shape = 0 there, a cell could never be judged.

    An invalid cell gets f_shape = f_ss = 0; f_size is that of its measure
    (0 for an inverted cell, which gets 0 throughout).

Usage
    \verbatim
    rbfq::MeshQuality q(connectivity, referencePoints);
    rbfq::MeshQuality::Values v;
    q.evaluate(points, v);                 // v.sizeShape[c], v.nInvalid
    \endverbatim

SourceFiles
    MeshQuality.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshQuality_H
#define rbfq_MeshQuality_H

#include "KnuppMetrics.H"
#include "MeshConnectivity.H"
#include "MeshValidity.H"

#include <vector>

namespace rbfq
{

class MeshQuality
{
public:

    //- How a cell's shape is measured (see the description)
    enum CellKind
    {
        triangle2D,
        quadrilateral2D,
        polygon2D,
        tetrahedron,
        cornerCell,
        decomposedCell
    };

    //- Points: a PointArray, or a Map of a pointField, without copy
    typedef Eigen::Ref<const PointArray> PointsRef;

    //- Per-cell results
    struct Values
    {
        //- f_size
        std::vector<double> size;

        //- f_shape
        std::vector<double> shape;

        //- f_ss = f_size f_shape
        std::vector<double> sizeShape;

        //- Volume (3D) or signed in-plane area (2D)
        std::vector<double> measure;

        //- 1 for a cell whose measure is not positive
        std::vector<char> inverted;

        //- Number of wrongly oriented face pyramids of each cell
        std::vector<int> wrongPyramids;

        //- 1 for a cell invalid for OpenFOAM: inverted, or a wrongly
        //  oriented face pyramid
        std::vector<char> invalid;

        //- Number of inverted cells
        int nInverted = 0;

        //- Number of wrongly oriented face pyramids (checkMesh's count)
        int nWrongPyramids = 0;

        //- Number of cells with a wrongly oriented face pyramid
        int nWrongPyramidCells = 0;

        //- Number of invalid cells
        int nInvalid = 0;
    };


private:

    //- A corner (3D corner metric), or a tetrahedron's points (v, e0..e2)
    struct Corner
    {
        //- The corner point
        int v;

        //- The ends of its three edges, right-handed when valid
        int e[3];

        //- Index of the ideal corner in targets_ (-1 for a tetrahedron)
        int target;
    };

    //- OpenFOAM's geometry of a mesh (of the 3D cells, also in 2D)
    struct Geometry
    {
        //- Face centres
        std::vector<Vec3> faceCentres;

        //- Face area vectors
        std::vector<Vec3> faceAreas;

        //- Cell volumes
        std::vector<double> volumes;

        //- Cell centres
        std::vector<Vec3> cellCentres;
    };


    // Private data

        //- The connectivity
        MeshConnectivity mesh_;

        //- Metric of each cell
        std::vector<unsigned char> kind_;

        //- Start of each cell's distinct points in cellPoints_
        std::vector<int> cellPointStart_;

        //- Distinct points of the cells
        std::vector<int> cellPoints_;

        //- Start of each cell's corners in corners_
        std::vector<int> cornerStart_;

        //- Corners of the corner cells, points of the tetrahedra
        std::vector<Corner> corners_;

        //- Ideal corners met so far
        std::vector<KnuppMetrics::CornerTarget> targets_;

        //- Codes of the ideal corners (faces' point counts), as targets_
        std::vector<int> targetCodes_;

        //- Reference measure of each cell
        std::vector<double> referenceMeasure_;


    // Private Member Functions

        //- Classify a cell and set up its corners
        void classify(const int c);

        //- Try the corner metric for cell c: false if it does not apply
        bool setCorners(const int c);

        //- Index of the ideal corner for faces of n12, n13, n23 points
        int target(const int n12, const int n13, const int n23);

        //- Points of face (encoded as in cellFace) in outward order
        void orientedFace(const int encoded, std::vector<int>& pts) const;

        //- OpenFOAM's geometry and the measures of all cells
        void measures
        (
            const PointsRef& points,
            std::vector<double>& m,
            Geometry& g
        ) const;

        //- Number of wrongly oriented face pyramids of cell c
        int wrongPyramids(const int c, const Geometry& g) const;

        //- Shape of cell c by its kind's metric
        double shape
        (
            const int c,
            const PointsRef& points,
            const Geometry& g,
            std::vector<int>& work
        ) const;

        //- Shape of cell c by the decomposition about its centre, warped
        //  faces as one piece (2D: triangles about the projected centre)
        double decomposedShape
        (
            const int c,
            const PointsRef& points,
            const Geometry& g,
            std::vector<int>& work
        ) const;

        //- Average of the points of cell c
        Vec3 cellPointAverage(const int c, const PointsRef& points) const;


public:

    // Constructors

        //- From the connectivity (kept) and the reference points.
        //  Throws InputError when the points do not fit the connectivity.
        MeshQuality(MeshConnectivity mesh, const PointsRef& referencePoints);


    // Member Functions

        //- The connectivity
        const MeshConnectivity& connectivity() const { return mesh_; }

        //- Number of cells
        int nCells() const { return mesh_.nCells(); }

        //- How cell c is measured
        CellKind kind(const int c) const
        {
            return static_cast<CellKind>(kind_[c]);
        }

        //- Reference measure of each cell
        const std::vector<double>& referenceMeasures() const
        {
            return referenceMeasure_;
        }

        //- All metrics of all cells for the given points.
        //  Throws InputError when the number of points is wrong.
        void evaluate(const PointsRef& points, Values& values) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
