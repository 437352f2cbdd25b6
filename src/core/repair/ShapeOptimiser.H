/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::ShapeOptimiser

Description
    Moves free nodes of a piece of polyhedral mesh so that its worst face
    pyramid, as checkMesh sees it, gets as large as it can against the
    reference mesh: the repair that follows the interpolation where it left
    cells close to (or past) invalid (rbfQuaternionMotionSolver's
    shapeRepair).

    The elements are the face pyramids of OpenFOAM's mesh checks: a face and
    the centre of one of its cells, volume V = (1/3) N . (C - c) with N the
    face's area vector pointing out of the cell, C its centre and c the
    cell's centre, all three computed as OpenFOAM computes them (the face's
    area-weighted centre over triangles about the mean of its points; the
    cell's volume-weighted centre over pyramids about the mean of its face
    centres; primitiveMesh's makeFaceCentresAndAreas and
    makeCellCentresAndVols).  checkMesh's "incorrectly oriented face
    pyramids" are those with V <= 0, and a cell's volume is the sum of its
    pyramids, so a piece whose pyramids are all positive passes both its
    volume and its pyramid checks.  The quality of a pyramid is
    q = V/V0, its volume against the reference's (1 for the reference,
    moved rigidly; 0 flat; negative inverted); a cell's is the smallest of
    its pyramids'.  Pyramids whose reference volume is not positive (below
    1e-12 of |N0|^(3/2)) have no reference and are left out.

    The objective raises the worst pyramid, not a sum that could trade it
    for the rest: a smooth maximum of -log h(q) over the pyramids,

        F = (1/p) log sum_k exp(-p log h(q_k)),
        h(q) = (q + sqrt(q^2 + 4 delta^2))/2,

    (p = power, 32 by default: F is within log(n)/p of -log of the smallest
    h).  h is Escobar et al.'s regularisation (simultaneous untangling and
    smoothing, 2003): positive and smooth across q = 0, so inverted
    pyramids are pulled back by the same objective; delta is 1e-3 unless
    pyramids are inverted, when it grows with the worst q.  In the
    objective the face and cell centres are linear in the nodes, with the
    weights OpenFOAM's formulas have at the start of a pass (frozen: the
    area-weighted centre's weights change little over a repair); N is exact
    (the polygon's vector area).  The qualities that decide are exact.

    Passes: each moves only the variables of the cells whose worst pyramid
    is within a factor (activeBand) of the piece's worst h, evaluates only
    the cells those variables touch, and minimises F over them by
    limited-memory BFGS with a backtracking (Armijo) line search; the
    weights are then computed again at the result and the next pass picks
    its cells again, until the worst quality reaches targetQuality, a pass
    gains nothing, or the iterations (all passes together) run out.  The
    result is the iterate with the best exact worst quality; if that is not
    better than the start's, nothing is applied: the repair never leaves
    the worst pyramid worse than it found it.

    A node's position is its start plus P z, with z the unknown of its
    variable and P the variable's projection (identity, a plane, a line):
    nodes that share a variable move together (the front and back points of
    a 2D column), a node on a symmetry plane slides in it.  Fixed nodes
    (variable -1) do not move.  Every loop runs in the order of the given
    lists, so equal input gives bitwise equal output.

SourceFiles
    ShapeOptimiser.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_ShapeOptimiser_H
#define rbfq_ShapeOptimiser_H

#include "rbfqTypes.H"

#include <Eigen/Core>

#include <vector>

namespace rbfq
{

class ShapeOptimiser
{
public:

    //- A face: its nodes in order
    typedef std::vector<int> Face;

    //- A cell's face: the face and +1 if the face's normal (right-hand
    //  rule over its nodes) points out of the cell, -1 if into it
    struct CellFace
    {
        int face;
        int sign;
    };

    //- A cell: its faces
    typedef std::vector<CellFace> Cell;

    struct Settings
    {
        //- Most L-BFGS iterations, all passes together
        int maxIterations = 200;

        //- Stop once the worst quality reaches this
        double targetQuality = 1;

        //- p of the smooth maximum
        double power = 8;

        //- A pass moves the cells whose worst h is at most this factor
        //  times the piece's worst
        double activeBand = 1.5;

        //- Most iterations of a pass
        int passIterations = 25;

        //- A pass moves the cells below this quality too (by default the
        //  inverted ones: all of them need to move to be untangled)
        double activeQuality = 0;

        //- A pass stops when the largest gradient component has fallen by
        //  this factor
        double gradientTolerance = 1e-4;

        //- Pairs of steps kept by L-BFGS
        int memory = 7;
    };

    struct Result
    {
        //- Iterations, objective evaluations and passes
        int iterations = 0;
        int evaluations = 0;
        int passes = 0;

        //- The smallest pyramid quality before and after
        double minQualityBefore = 0;
        double minQualityAfter = 0;

        //- Was the result kept?  Only when its smallest quality is above
        //  the start's (the nodes are otherwise left as they were)
        bool applied = false;
    };

    //- The exact geometry of the piece at some node positions
    struct Geometry
    {
        PointArray faceCentres;
        PointArray faceAreas;
        PointArray cellCentres;

        //- Per pyramid (cell by cell, face by face), its volume
        std::vector<double> pyramidVolumes;
    };


private:

    //- A pyramid: cell, its face's place in the cell, reference volume
    struct Pyramid
    {
        int cell;
        int cellFace;
        double volume0;
    };

    //- Frozen weights of the centres: per face, per node of the face; per
    //  cell, its nodes and their weights
    struct Weights
    {
        std::vector<std::vector<double>> face;
        std::vector<std::vector<int>> cellNodes;
        std::vector<std::vector<double>> cell;
    };

    //- Scratch space of objectiveWith (kept over a pass's evaluations)
    struct Workspace
    {
        std::vector<Vec3> fc, N, gFc, gN, cc, gCc;
        std::vector<double> ell, dEll;
    };

    //- The faces and cells
    std::vector<Face> faces_;
    std::vector<Cell> cells_;

    //- Per cell, the index of its first pyramid (pyramid of cell c's face
    //  i: firstPyramid_[c] + i)
    std::vector<int> firstPyramid_;

    //- Per pyramid slot, its reference volume (0: left out)
    std::vector<double> volume0_;

    //- Per cell its nodes, per node its cells (sorted)
    std::vector<std::vector<int>> cellNodes_;
    std::vector<std::vector<int>> nodeCells_;

    //- Number of pyramids kept
    int nKept_ = 0;


    //- Call f(ci, cellFace, V0) for every kept pyramid of the listed cells
    //  (ci: the cell's place in the list), cell by cell, face by face
    template<class Function>
    void forKeptPyramids
    (
        const std::vector<int>& cells,
        const Function& f
    ) const
    {
        for (std::size_t ci = 0; ci < cells.size(); ++ci)
        {
            const int c = cells[ci];
            for (std::size_t i = 0; i < cells_[c].size(); ++i)
            {
                const double v0 = volume0_[firstPyramid_[c] + i];
                if (v0 > 0)
                {
                    f(ci, cells_[c][i], v0);
                }
            }
        }
    }

    //- The frozen centre weights at these node positions, of the listed
    //  faces and cells (the faces those cells have)
    void weights
    (
        const PointArray& nodes,
        const std::vector<int>& cells,
        const std::vector<int>& faces,
        Weights& w
    ) const;

    //- The faces of the listed cells, sorted
    std::vector<int> facesOf(const std::vector<int>& cells) const;

    //- The exact geometry of the listed cells (all if none) and their
    //  faces; g's other entries are left as they were (zero if new)
    void geometryOf
    (
        const PointArray& nodes,
        const std::vector<int>* cells,
        Geometry& g
    ) const;

    //- The worst quality of each listed cell (all if none; GREAT if it has
    //  no pyramid kept) into q (the other cells' entries are kept)
    void cellQualities
    (
        const PointArray& nodes,
        const std::vector<int>* cells,
        std::vector<double>& q
    ) const;

    //- One L-BFGS pass over the given variables and cells of at most
    //  maxIterations; returns the iterations
    int minimise
    (
        PointArray& nodes,
        const std::vector<int>& variableOfNode,
        const std::vector<Eigen::Matrix3d>& projection,
        const std::vector<int>& activeVariables,
        const std::vector<int>& movingNodes,
        const std::vector<int>& cells,
        const std::vector<int>& faces,
        const Weights& w,
        const double delta,
        const Settings& settings,
        const int maxIterations,
        const double fStop,
        const double stepLength,
        int& evaluations
    ) const;

    //- The mean shortest edge of the listed faces (all if none listed)
    double typicalEdge
    (
        const PointArray& nodes,
        const std::vector<int>& faces
    ) const;


public:

    //- From the reference node positions, the faces and the cells.  Throws
    //  Error on an index out of range or a face of fewer than 3 nodes
    ShapeOptimiser
    (
        const PointArray& referenceNodes,
        const std::vector<Face>& faces,
        const std::vector<Cell>& cells
    );

    //- The pyramids kept (those with a positive reference volume)
    int nPyramids() const { return nKept_; }

    //- A face's centre and area vector, as OpenFOAM computes them
    static void faceGeometry
    (
        const PointArray& nodes,
        const Face& f,
        Vec3& centre,
        Vec3& area
    );

    //- The geometry at these node positions, as OpenFOAM computes it
    Geometry geometry(const PointArray& nodes) const;

    //- The qualities of the pyramids kept (V/V0), cell by cell
    std::vector<double> qualities(const PointArray& nodes) const;

    //- The smallest quality at these node positions
    double minQuality(const PointArray& nodes) const;

    //- The objective F over the pyramids of the given cells, with the
    //  centre weights OpenFOAM's formulas have at weightsAt; with grad, its
    //  gradient with respect to every node
    double objective
    (
        const PointArray& nodes,
        const PointArray& weightsAt,
        const std::vector<int>& cells,
        const double delta,
        const double power,
        PointArray* grad
    ) const;

    //- Move the free nodes of nodes (in: the start, out: the result).
    //  variableOfNode: per node its variable, -1 for a fixed node;
    //  projection: per variable, the projection of its moves
    Result optimise
    (
        PointArray& nodes,
        const std::vector<int>& variableOfNode,
        const std::vector<Eigen::Matrix3d>& projection,
        const Settings& settings
    ) const;


private:

    //- objective() with given weights, over the given cells and their faces
    double objectiveWith
    (
        const PointArray& nodes,
        const std::vector<int>& cells,
        const std::vector<int>& faces,
        const Weights& w,
        const double delta,
        const double power,
        PointArray* grad,
        Workspace& ws
    ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
