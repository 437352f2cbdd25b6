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
    (METHOD.md section 5; formulas in KnuppMetrics).

    Size and inversion.
        The measure of a cell is its volume, computed as OpenFOAM computes
        it (face centres and area vectors from triangles fanned about the
        face's point average, face pyramids about the average of the face
        centres), so that a cell is inverted here exactly when checkMesh
        reports it among its "zero or negative cell volumes": measure <= 0.
        For a 2D cell (one with an in-plane face) the measure is the signed
        area of its in-plane face: the face's area vector projected on the
        cell's outward direction (face centre minus the average of the
        cell's points, which keeps its sign when the face turns over).
        f_size = min(tau, 1/tau), tau = measure / reference measure.

    Shape: which cells get which metric (decided once, from the topology).
        - 2D triangle: Knupp's triangle shape (exact, METHOD.md), oriented
          by the cell's outward direction.
        - 2D quadrilateral: Knupp's quadrilateral shape, the harmonic mean
          of the four corner shapes with the square's corner as target
          (KnuppMetrics::cornerShape2D at 90 degrees); 1 for a square.
        - 2D polygon of 5 or more points: triangles fanned about the
          face's point average, harmonic mean of their triangle shapes
          (a regular hexagon gives 1, a regular pentagon 0.974, a regular
          octagon 0.947; corner targets would give 0 at the straight
          corners of hanging nodes).
        - Tetrahedron: Knupp's tetrahedron shape (exact, METHOD.md).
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
          degenerate): tetrahedra from the cell's point average, the face's
          point average and each edge of each face, harmonic mean of their
          tetrahedron shapes.  Not 1 for an ideal cell (a cube cut this way
          gives 0.80): these values compare such cells with each other, not
          with the ideal cells above.
        The harmonic mean n / sum(1/f_k) is Knupp's own way of combining
        corner shapes (his quadrilateral and hexahedron metrics are exactly
        that); it is 0 as soon as one corner or piece is degenerate or
        inverted, and still sees every corner (a minimum would not).
        VTK's vtkMeshQuality (Verdict) takes the minimum of the corner
        shapes for quadrilaterals and hexahedra instead: the two agree when
        all corners are alike (parallelograms, parallelepipeds), and
        Verdict's value is never the larger (tests/integration/qualityVtk).

    A degenerate or inverted cell (measure <= 0) gets f_size = f_shape =
    f_ss = 0.  A cell may also have f_shape = 0 with a positive measure: it
    is then valid for OpenFOAM but folded (a concave corner, a tangled
    piece); it is counted among the inverted cells only if its measure is
    not positive.

Usage
    \verbatim
    rbfq::MeshQuality q(connectivity, referencePoints);
    rbfq::MeshQuality::Values v;
    q.evaluate(points, v);                 // v.sizeShape[c], v.nInverted
    \endverbatim

SourceFiles
    MeshQuality.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshQuality_H
#define rbfq_MeshQuality_H

#include "KnuppMetrics.H"
#include "MeshConnectivity.H"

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

        //- Number of inverted cells
        int nInverted = 0;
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

        //- Measures of all cells; face centres and areas as work space
        void measures
        (
            const PointsRef& points,
            std::vector<double>& m,
            std::vector<Vec3>& faceCentres,
            std::vector<Vec3>& faceAreas
        ) const;

        //- Shape of cell c
        double shape
        (
            const int c,
            const PointsRef& points,
            const std::vector<Vec3>& faceCentres,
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
