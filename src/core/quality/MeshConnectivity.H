/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MeshConnectivity

Description
    The connectivity of a polyhedral mesh in OpenFOAM's face-based layout,
    without OpenFOAM: faces as point lists (compressed rows), an owner cell
    for every face and a neighbour cell for the first nInternalFaces faces.
    A face's points are ordered so that the right-hand normal points out of
    its owner (into its neighbour), as in OpenFOAM.

    The cells' faces are derived from owner/neighbour, each with its
    orientation: cellFace() returns f for a face the cell owns (outward)
    and -f-1 for a face whose neighbour it is (to be read backwards).

    For one-cell-thick 2D meshes, setPlaneFaces() names one in-plane face
    per cell (a face the cell owns on the empty side, so outward); the
    quality of such a cell is that of this face (see MeshQuality).

Usage
    \verbatim
    // one tetrahedron: 4 boundary faces, outward
    rbfq::MeshConnectivity c
    (
        4, 1,
        {0, 3, 6, 9, 12},                          // face starts
        {0, 2, 1,  0, 1, 3,  1, 2, 3,  0, 3, 2},   // face points
        {0, 0, 0, 0},                              // owners
        {}                                         // neighbours
    );
    \endverbatim

SourceFiles
    MeshConnectivity.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshConnectivity_H
#define rbfq_MeshConnectivity_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class MeshConnectivity
{
    // Private data

        //- Number of points
        int nPoints_;

        //- Number of cells
        int nCells_;

        //- Start of each face in facePoints_ (nFaces + 1 entries)
        std::vector<int> faceStart_;

        //- Point indices of all faces
        std::vector<int> facePoints_;

        //- Owner cell of every face
        std::vector<int> owner_;

        //- Neighbour cell of the internal faces (the first ones)
        std::vector<int> neighbour_;

        //- Start of each cell in cellFaces_ (nCells + 1 entries)
        std::vector<int> cellStart_;

        //- Faces of each cell: f (owned) or -f-1 (neighbour side)
        std::vector<int> cellFaces_;

        //- In-plane face of each cell (2D), empty when not set
        std::vector<int> planeFace_;


public:

    // Constructors

        //- From OpenFOAM-style arrays (copied or moved in).
        //  Throws InputError on inconsistent sizes or indices.
        MeshConnectivity
        (
            const int nPoints,
            const int nCells,
            std::vector<int> faceStart,
            std::vector<int> facePoints,
            std::vector<int> owner,
            std::vector<int> neighbour
        );


    // Member Functions

        //- Number of points
        int nPoints() const { return nPoints_; }

        //- Number of cells
        int nCells() const { return nCells_; }

        //- Number of faces
        int nFaces() const { return static_cast<int>(owner_.size()); }

        //- Number of internal faces
        int nInternalFaces() const
        {
            return static_cast<int>(neighbour_.size());
        }

        //- Number of points of face f
        int faceSize(const int f) const
        {
            return faceStart_[f + 1] - faceStart_[f];
        }

        //- The points of face f (faceSize(f) of them)
        const int* facePoints(const int f) const
        {
            return facePoints_.data() + faceStart_[f];
        }

        //- Owner of face f
        int owner(const int f) const { return owner_[f]; }

        //- Number of faces of cell c
        int cellSize(const int c) const
        {
            return cellStart_[c + 1] - cellStart_[c];
        }

        //- The i-th face of cell c: f if c owns it, -f-1 otherwise
        int cellFace(const int c, const int i) const
        {
            return cellFaces_[cellStart_[c] + i];
        }

        //- The face index of an encoded cellFace() entry
        static int faceIndex(const int encoded)
        {
            return encoded >= 0 ? encoded : -encoded - 1;
        }

        //- Whether an encoded cellFace() entry is read backwards
        static bool flipped(const int encoded) { return encoded < 0; }

        //- Set the in-plane face of every cell (2D meshes): a face that
        //  the cell owns, or -1 for a cell to be treated in 3D.
        //  Throws InputError otherwise.
        void setPlaneFaces(std::vector<int> planeFace);

        //- Whether in-plane faces are set
        bool twoD() const { return !planeFace_.empty(); }

        //- In-plane face of cell c (-1: none, or not 2D)
        int planeFace(const int c) const
        {
            return planeFace_.empty() ? -1 : planeFace_[c];
        }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
