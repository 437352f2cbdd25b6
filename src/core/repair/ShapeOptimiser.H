/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::ShapeOptimiser

Description
    Moves free nodes of a piece of mesh so that its tetrahedra take back the
    shape and size they had in the reference mesh, untangling inverted ones
    on the way: the repair that follows the interpolation where it left
    cells badly shaped (rbfQuaternionMotionSolver's shapeRepair).

    The piece is given as tetrahedra whose corners are vertices, each vertex
    the mean of a list of nodes (a mesh point, a face centre, a cell
    centre), so that any polyhedral cell can be decomposed (a tetrahedron
    per face edge, with the face and the cell centre) without new unknowns.

    For a tetrahedron with edge matrix E (columns: the three edges from its
    first corner) and E0 in the reference, S = E E0^-1 is the map from the
    reference shape to the current one, sigma = det S its volume ratio.
    Each tetrahedron contributes

        eta = |S|_F^2 / (3 h^(2/3))  *  (sigma + 1/h) / 2,
        h = h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2:

    the inverse mean ratio of S (its shape against the reference's) times
    a size term, both with the regularised volume h of Escobar et al.
    (simultaneous untangling and smoothing, 2003).  eta is 1 (to delta)
    exactly when S is a rotation, the tetrahedron's reference shape and
    size, and grows as it departs from either; h stays positive for
    inverted tetrahedra (sigma <= 0), so the sum is smooth and finite
    across the fold, and its minimum (1/h large there) pulls them back.
    delta is small (1e-3 of the reference volume ratio) unless tetrahedra
    are inverted, when it grows with the worst sigma.

    The sum of eta^2 (the square weighs the worst tetrahedra more than a
    plain sum) is minimised over the free nodes by limited-memory BFGS
    with a backtracking (Armijo) line search, in passes that share one
    budget of iterations: a pass that began with inverted tetrahedra (its
    large delta, and their large gradient it converged against, end it
    once they are untangled) or that stalled (a line search without
    decrease) is followed by another, with delta from its result and a
    fresh memory.  A result whose smallest quality is below the start's is
    not kept: the repair never leaves the worst tetrahedron worse than it
    found it.  A node's position is its start plus
    P z, with z the unknown of its variable and P the variable's projection
    (identity, a plane, a line): nodes that share a variable move together
    (the front and back points of a 2D column), a node on a symmetry plane
    slides in it.  Fixed nodes (variable -1) do not move.  Every loop runs
    in the order of the given lists, so equal input gives bitwise equal
    output.

    The quality reported is the size-shape ratio q = 3 sign(sigma)
    |sigma|^(2/3) / |S|_F^2 times min(sigma, 1/sigma) (for sigma > 0): the
    mean ratio (the shape against the reference's, whatever the size)
    times the relative size, as Knupp's f_ss combines them; 1 for the
    reference shape and size (rotated), 0 for a flat tetrahedron, negative
    for an inverted one.  Tetrahedra that are flat in
    the reference (|det E0| below 1e-12 of the cube of their longest edge)
    have no reference shape and are left out.

SourceFiles
    ShapeOptimiser.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_ShapeOptimiser_H
#define rbfq_ShapeOptimiser_H

#include "rbfqTypes.H"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rbfq
{

class ShapeOptimiser
{
public:

    //- A tetrahedron: four vertex indices
    typedef std::array<int, 4> Tet;

    struct Settings
    {
        //- Most L-BFGS iterations, all passes together
        int maxIterations = 200;

        //- Stop when the largest gradient component has fallen by this
        //  factor (or, times the typical edge length, below 1e-10: the
        //  reference shape to round-off)
        double gradientTolerance = 1e-6;

        //- Pairs of steps kept by L-BFGS
        int memory = 7;
    };

    struct Result
    {
        //- Iterations of all passes
        int iterations = 0;

        //- The smallest tetrahedron quality before and after the
        //  minimisation
        double minQualityBefore = 0;
        double minQualityAfter = 0;

        //- Was the result kept?  Not when its smallest quality is below
        //  the start's (the nodes are then left as they were)
        bool applied = false;
    };


private:

    //- Vertices: the nodes each is the mean of
    std::vector<std::vector<int>> vertices_;

    //- The tetrahedra kept (not flat in the reference)
    std::vector<Tet> tets_;

    //- Per tetrahedron, E0^-1 of the reference
    std::vector<Eigen::Matrix3d> referenceInverse_;

    //- Typical edge length of the reference tetrahedra
    double length_ = 1;


    //- Vertex positions from node positions
    PointArray vertexPositions(const PointArray& nodes) const;

    //- The map from the reference shape of tetrahedron t
    Eigen::Matrix3d shapeMap(const PointArray& verts, const int t) const;

    //- One L-BFGS pass of at most maxIterations; returns the iterations,
    //  converged: stopped by the gradient tolerance
    int minimise
    (
        PointArray& nodes,
        const std::vector<int>& variableOfNode,
        const std::vector<Eigen::Matrix3d>& projection,
        const double delta,
        const Settings& settings,
        const int maxIterations,
        bool& converged
    ) const;


public:

    //- From the reference node positions, the vertices (each the mean of
    //  the listed nodes) and the tetrahedra over the vertices
    ShapeOptimiser
    (
        const PointArray& referenceNodes,
        const std::vector<std::vector<int>>& vertices,
        const std::vector<Tet>& tets
    );

    //- The tetrahedra kept (those not flat in the reference)
    int nTets() const { return static_cast<int>(tets_.size()); }

    //- Is a reference tetrahedron (edge matrix E0) flat: |det E0| below
    //  1e-12 of the cube of its longest edge?
    static bool flat(const Eigen::Matrix3d& E0);

    //- Size-shape ratio of a shape map S (see Description)
    static double quality(const Eigen::Matrix3d& S);

    //- Its cube, without the cube root (the same order, for a pass over a
    //  whole mesh)
    static double qualityCubed(const Eigen::Matrix3d& S);

    //- The smallest quality of the tetrahedra at these node positions
    double minQuality(const PointArray& nodes) const;

    //- Sum of eta^2 over the tetrahedra at these node positions; with grad,
    //  its gradient with respect to every node
    double objective
    (
        const PointArray& nodes,
        const double delta,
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
};

} // End namespace rbfq

#endif

// ************************************************************************* //
