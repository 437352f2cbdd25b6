/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RepairProblem

Description
    The shape repair's problem for ShapeOptimiser, assembled from the
    pieces of a region of cells (one piece per processor) in an order that
    depends on the reference coordinates alone, so that the problem, and so
    the result, do not depend on how the region is split into pieces.

    A piece is given as two flat arrays:
      - node data: per node (a mesh point of the region) nodeWidth numbers:
        its reference position (3), current position (3), the key of its
        variable (3: nodes with one key move together, e.g. the front and
        back points of a 2D column: their position in the plane), the
        projection of its moves (9, row by row) and 1 if it may move, 0 if
        not (a node is free only if every piece says so);
      - cell codes: per cell, the number of its distinct points and their
        node indices (into the piece's nodes), then the number of its faces
        and per face the number of its points and their node indices, in
        the order that turns the face's normal (right-hand rule) out of the
        cell (an OpenFOAM face as stored for its owner, reversed for its
        neighbour).

    Assembly:
      - nodes: one per reference position, numbered in the order of the
        positions (a point several pieces hold is one node);
      - variables: one per key of the free nodes, numbered in key order;
      - faces: one per distinct set of nodes, in a canonical order (from
        its smallest node, towards the smaller of that node's two
        neighbours), numbered in the order of these node lists: a face two
        pieces hold (a processor face, stored reversed on one side) is one
        face;
      - cells: numbered in the order of their sorted node lists, each with
        its faces in face order and per face +1 if the canonical order
        turns its normal out of the cell, -1 if into it.

Usage
    \verbatim
    rbfq::RepairProblem problem(nodeData, cellCodes);
    rbfq::ShapeOptimiser::Result r = problem.optimise(settings);
    rbfq::PointArray mine = problem.piecePositions(piece);
    \endverbatim

SourceFiles
    RepairProblem.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RepairProblem_H
#define rbfq_RepairProblem_H

#include "ShapeOptimiser.H"

#include <vector>

namespace rbfq
{

class RepairProblem
{
public:

    //- Numbers per node in a piece's node data
    static const int nodeWidth = 19;


private:

    // Private data

        //- Reference positions of the nodes
        PointArray reference_;

        //- Current positions of the nodes (after optimise(): the result)
        PointArray current_;

        //- Faces (canonical node order) and cells
        std::vector<ShapeOptimiser::Face> faces_;
        std::vector<ShapeOptimiser::Cell> cells_;

        //- Per node its variable, -1 for a fixed node
        std::vector<int> variableOfNode_;

        //- Per variable, the projection of its moves
        std::vector<Eigen::Matrix3d> projection_;

        //- Per piece, per node of the piece: its node
        std::vector<std::vector<int>> pieceNodes_;

        //- Number of free nodes
        int nFree_;


    // Private Member Functions

        //- The nodes of every piece, numbered by reference position
        void assembleNodes(const std::vector<std::vector<double>>& nodeData);

        //- The variables of the free nodes, numbered by key
        void assembleVariables(const std::vector<std::vector<double>>& nodeData);

        //- The faces and cells of every piece's cell codes
        void assembleCells(const std::vector<std::vector<int>>& cellCodes);


public:

    // Constructors

        //- From every piece's node data and cell codes.  Throws Error if
        //  the arrays do not fit together.
        RepairProblem
        (
            const std::vector<std::vector<double>>& nodeData,
            const std::vector<std::vector<int>>& cellCodes
        );


    // Member Functions

        //- Append a node's record to a piece's node data
        static void appendNode
        (
            std::vector<double>& nodeData,
            const Vec3& reference,
            const Vec3& current,
            const Vec3& variableKey,
            const Eigen::Matrix3d& projection,
            bool free
        );

        //- Number of nodes
        int nNodes() const { return static_cast<int>(reference_.rows()); }

        //- Number of free nodes
        int nFree() const { return nFree_; }

        //- Reference positions of the nodes
        const PointArray& referenceNodes() const { return reference_; }

        //- Current positions of the nodes
        const PointArray& currentNodes() const { return current_; }

        //- Faces, each in its canonical node order
        const std::vector<ShapeOptimiser::Face>& faces() const
        {
            return faces_;
        }

        //- Cells: their faces and orientations
        const std::vector<ShapeOptimiser::Cell>& cells() const
        {
            return cells_;
        }

        //- Per node its variable, -1 for a fixed node
        const std::vector<int>& variableOfNode() const
        {
            return variableOfNode_;
        }

        //- Per variable, the projection of its moves
        const std::vector<Eigen::Matrix3d>& projection() const
        {
            return projection_;
        }

        //- Per node of a piece, its node
        const std::vector<int>& pieceNodes(int piece) const
        {
            return pieceNodes_[piece];
        }

        //- Minimise (ShapeOptimiser::optimise) from the current positions,
        //  which become the result
        ShapeOptimiser::Result optimise(const ShapeOptimiser::Settings& s);

        //- The current positions of a piece's nodes, in the piece's order
        PointArray piecePositions(int piece) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
