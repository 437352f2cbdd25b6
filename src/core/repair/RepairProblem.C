/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RepairProblem.H"

#include <algorithm>
#include <array>
#include <map>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const int rbfq::RepairProblem::nodeWidth;


// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

//- A position as a key of an ordered map
typedef std::array<double, 3> Key;

Key keyAt(const double* d)
{
    return Key{{d[0], d[1], d[2]}};
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void rbfq::RepairProblem::assembleNodes
(
    const std::vector<std::vector<double>>& nodeData
)
{
    std::map<Key, int> canon;
    for (const std::vector<double>& nd : nodeData)
    {
        if (nd.size() % nodeWidth)
        {
            throw Error("RepairProblem: node data not a multiple of nodeWidth");
        }
        for (std::size_t n = 0; n < nd.size()/nodeWidth; ++n)
        {
            canon.emplace(keyAt(&nd[nodeWidth*n]), 0);
        }
    }
    int index = 0;
    for (auto& kv : canon)
    {
        kv.second = index++;
    }

    reference_.resize(index, 3);
    current_.resize(index, 3);
    pieceNodes_.assign(nodeData.size(), std::vector<int>());
    for (std::size_t piece = 0; piece < nodeData.size(); ++piece)
    {
        const std::vector<double>& nd = nodeData[piece];
        std::vector<int>& pc = pieceNodes_[piece];
        pc.resize(nd.size()/nodeWidth);
        for (std::size_t n = 0; n < pc.size(); ++n)
        {
            const double* d = &nd[nodeWidth*n];
            const int c = canon[keyAt(d)];
            pc[n] = c;
            for (int k = 0; k < 3; ++k)
            {
                reference_(c, k) = d[k];
                current_(c, k) = d[3 + k];
            }
        }
    }
}


void rbfq::RepairProblem::assembleVariables
(
    const std::vector<std::vector<double>>& nodeData
)
{
    const int nNodes = static_cast<int>(reference_.rows());
    std::vector<char> isFree(nNodes, 1);
    std::vector<Key> varKey(nNodes);
    std::vector<Eigen::Matrix3d> nodeProjection(nNodes);
    for (std::size_t piece = 0; piece < nodeData.size(); ++piece)
    {
        const std::vector<int>& pc = pieceNodes_[piece];
        for (std::size_t n = 0; n < pc.size(); ++n)
        {
            const double* d = &nodeData[piece][nodeWidth*n];
            const int c = pc[n];
            varKey[c] = keyAt(d + 6);
            for (int r = 0; r < 3; ++r)
            {
                for (int s = 0; s < 3; ++s)
                {
                    nodeProjection[c](r, s) = d[9 + 3*r + s];
                }
            }
            isFree[c] = isFree[c] && d[18] > 0.5;
        }
    }

    // One variable per key of the free nodes, in key order
    std::map<Key, int> varIndex;
    for (int c = 0; c < nNodes; ++c)
    {
        if (isFree[c])
        {
            varIndex.emplace(varKey[c], 0);
        }
    }
    projection_.clear();
    for (auto& kv : varIndex)
    {
        kv.second = static_cast<int>(projection_.size());
        projection_.push_back(Eigen::Matrix3d::Identity());
    }
    variableOfNode_.assign(nNodes, -1);
    nFree_ = 0;
    for (int c = 0; c < nNodes; ++c)
    {
        if (isFree[c])
        {
            variableOfNode_[c] = varIndex[varKey[c]];
            projection_[variableOfNode_[c]] = nodeProjection[c];
            ++nFree_;
        }
    }
}


void rbfq::RepairProblem::assembleCells
(
    const std::vector<std::vector<int>>& cellCodes
)
{
    typedef std::vector<int> NodeList;

    // Every piece's cells: their sorted nodes and their faces (outward)
    std::map<NodeList, std::vector<NodeList>> cellFaces;
    for (std::size_t piece = 0; piece < cellCodes.size(); ++piece)
    {
        const std::vector<int>& code = cellCodes[piece];
        const std::vector<int>& pc = pieceNodes_[piece];
        auto node = [&](const std::size_t i)
        {
            if (i >= code.size() || code[i] < 0 || code[i] >= int(pc.size()))
            {
                throw Error("RepairProblem: a cell code out of range");
            }
            return pc[code[i]];
        };
        std::size_t i = 0;
        while (i < code.size())
        {
            NodeList cn;
            const int nCp = code[i++];
            for (int k = 0; k < nCp; ++k)
            {
                cn.push_back(node(i++));
            }
            std::sort(cn.begin(), cn.end());
            const int nFaces = i < code.size() ? code[i++] : 0;
            if (nFaces < 4)
            {
                throw Error("RepairProblem: a cell of fewer than 4 faces");
            }
            std::vector<NodeList> fs;
            for (int fi = 0; fi < nFaces; ++fi)
            {
                const int nFp = i < code.size() ? code[i++] : 0;
                if (nFp < 3)
                {
                    throw Error("RepairProblem: a face of fewer than 3 points");
                }
                NodeList fp;
                for (int k = 0; k < nFp; ++k)
                {
                    fp.push_back(node(i++));
                }
                fs.push_back(fp);
            }
            if (!cellFaces.emplace(cn, fs).second)
            {
                throw Error("RepairProblem: a cell given twice");
            }
        }
    }

    // A face in its canonical order: from its smallest node, towards the
    // smaller of its two neighbours; sign -1 if that reverses it
    const auto canonical = [](const NodeList& f, int& sign)
    {
        const std::size_t n = f.size();
        const std::size_t m =
            std::min_element(f.begin(), f.end()) - f.begin();
        const bool forward = f[(m + 1) % n] < f[(m + n - 1) % n];
        sign = forward ? 1 : -1;
        NodeList c(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            c[k] = forward ? f[(m + k) % n] : f[(m + n - k) % n];
        }
        return c;
    };

    std::map<NodeList, int> faceIndex;
    for (const auto& kv : cellFaces)
    {
        for (const NodeList& f : kv.second)
        {
            int sign;
            faceIndex.emplace(canonical(f, sign), 0);
        }
    }
    faces_.clear();
    for (auto& kv : faceIndex)
    {
        kv.second = static_cast<int>(faces_.size());
        faces_.push_back(kv.first);
    }
    cells_.clear();
    for (const auto& kv : cellFaces)
    {
        ShapeOptimiser::Cell cell;
        for (const NodeList& f : kv.second)
        {
            int sign;
            const NodeList c(canonical(f, sign));
            cell.push_back({faceIndex[c], sign});
        }
        std::sort
        (
            cell.begin(), cell.end(),
            [](const ShapeOptimiser::CellFace& a, const ShapeOptimiser::CellFace& b)
            {
                return a.face < b.face;
            }
        );
        cells_.push_back(cell);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RepairProblem::RepairProblem
(
    const std::vector<std::vector<double>>& nodeData,
    const std::vector<std::vector<int>>& cellCodes
)
:
    reference_(0, 3),
    current_(0, 3),
    nFree_(0)
{
    if (nodeData.size() != cellCodes.size())
    {
        throw Error("RepairProblem: node data and cell codes of different pieces");
    }
    assembleNodes(nodeData);
    assembleVariables(nodeData);
    assembleCells(cellCodes);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::RepairProblem::appendNode
(
    std::vector<double>& nodeData,
    const Vec3& reference,
    const Vec3& current,
    const Vec3& variableKey,
    const Eigen::Matrix3d& projection,
    bool free
)
{
    for (int k = 0; k < 3; ++k)
    {
        nodeData.push_back(reference[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
        nodeData.push_back(current[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
        nodeData.push_back(variableKey[k]);
    }
    for (int r = 0; r < 3; ++r)
    {
        for (int s = 0; s < 3; ++s)
        {
            nodeData.push_back(projection(r, s));
        }
    }
    nodeData.push_back(free ? 1 : 0);
}


rbfq::ShapeOptimiser::Result rbfq::RepairProblem::optimise
(
    const ShapeOptimiser::Settings& s
)
{
    const ShapeOptimiser optimiser(reference_, faces_, cells_);
    return optimiser.optimise(current_, variableOfNode_, projection_, s);
}


rbfq::PointArray rbfq::RepairProblem::piecePositions(int piece) const
{
    const std::vector<int>& pc = pieceNodes_[piece];
    PointArray p(static_cast<Eigen::Index>(pc.size()), 3);
    for (std::size_t n = 0; n < pc.size(); ++n)
    {
        p.row(n) = current_.row(pc[n]);
    }
    return p;
}

// ************************************************************************* //
