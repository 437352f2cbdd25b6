/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MeshConnectivity.H"

#include <string>
#include <utility>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MeshConnectivity::MeshConnectivity
(
    const int nPoints,
    const int nCells,
    std::vector<int> faceStart,
    std::vector<int> facePoints,
    std::vector<int> owner,
    std::vector<int> neighbour
)
:
    nPoints_(nPoints),
    nCells_(nCells),
    faceStart_(std::move(faceStart)),
    facePoints_(std::move(facePoints)),
    owner_(std::move(owner)),
    neighbour_(std::move(neighbour))
{
    const std::size_t nFaces = owner_.size();

    if (nPoints_ < 0 || nCells_ < 0)
    {
        throw InputError("mesh", "negative number of points or cells");
    }
    if (faceStart_.size() != nFaces + 1 || faceStart_[0] != 0)
    {
        throw InputError
        (
            "mesh",
            "face starts: expected nFaces + 1 = "
          + std::to_string(nFaces + 1) + " entries starting at 0"
        );
    }
    if (static_cast<std::size_t>(faceStart_.back()) != facePoints_.size())
    {
        throw InputError("mesh", "face starts do not end at the point count");
    }
    if (neighbour_.size() > nFaces)
    {
        throw InputError("mesh", "more neighbours than faces");
    }
    for (std::size_t f = 0; f < nFaces; ++f)
    {
        if (faceStart_[f + 1] - faceStart_[f] < 3)
        {
            throw InputError
            (
                "mesh", "face " + std::to_string(f) + " has fewer than 3 points"
            );
        }
    }
    for (const int p : facePoints_)
    {
        if (p < 0 || p >= nPoints_)
        {
            throw InputError("mesh", "point index out of range");
        }
    }

    // Cells' faces, counted then filled (faces in increasing order)
    std::vector<int> count(nCells_ + 1, 0);
    for (std::size_t f = 0; f < nFaces; ++f)
    {
        const int c = owner_[f];
        if (c < 0 || c >= nCells_)
        {
            throw InputError("mesh", "owner index out of range");
        }
        ++count[c + 1];
    }
    for (const int c : neighbour_)
    {
        if (c < 0 || c >= nCells_)
        {
            throw InputError("mesh", "neighbour index out of range");
        }
        ++count[c + 1];
    }
    for (int c = 0; c < nCells_; ++c)
    {
        count[c + 1] += count[c];
    }
    cellStart_ = count;
    cellFaces_.assign(cellStart_.back(), 0);

    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t f = 0; f < nFaces; ++f)
    {
        const int fi = static_cast<int>(f);
        cellFaces_[fill[owner_[f]]++] = fi;
        if (f < neighbour_.size())
        {
            cellFaces_[fill[neighbour_[f]]++] = -fi - 1;
        }
    }

    for (int c = 0; c < nCells_; ++c)
    {
        if (cellSize(c) < 4)
        {
            throw InputError
            (
                "mesh", "cell " + std::to_string(c) + " has fewer than 4 faces"
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::MeshConnectivity::setPlaneFaces(std::vector<int> planeFace)
{
    if (static_cast<int>(planeFace.size()) != nCells_)
    {
        throw InputError("planeFaces", "expected one face per cell");
    }
    for (int c = 0; c < nCells_; ++c)
    {
        const int f = planeFace[c];
        if (f == -1)
        {
            continue;
        }
        if (f < 0 || f >= nFaces() || owner_[f] != c)
        {
            throw InputError
            (
                "planeFaces",
                "the in-plane face of cell " + std::to_string(c)
              + " is not a face it owns"
            );
        }
    }
    planeFace_ = std::move(planeFace);
}


// ************************************************************************* //
