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
#include <set>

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


void rbfq::RepairProblem::assembleTets
(
    const std::vector<std::vector<int>>& cellCodes
)
{
    typedef std::vector<int> Corner;
    std::vector<std::array<Corner, 4>> tetCorners;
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
            Corner cc;
            const int nCp = code[i++];
            for (int k = 0; k < nCp; ++k)
            {
                cc.push_back(node(i++));
            }
            std::sort(cc.begin(), cc.end());
            const int nFaces = i < code.size() ? code[i++] : 0;
            for (int fi = 0; fi < nFaces; ++fi)
            {
                const int nFp = i < code.size() ? code[i++] : 0;
                Corner fp;
                for (int k = 0; k < nFp; ++k)
                {
                    fp.push_back(node(i + k));
                }
                Corner fc(fp);
                std::sort(fc.begin(), fc.end());
                for (int k = 0; k < nFp; ++k)
                {
                    const int a = fp[k], b = fp[(k + 1) % nFp];
                    tetCorners.push_back
                    ({{
                        {std::min(a, b)}, {std::max(a, b)}, fc, cc
                    }});
                }
                i += nFp;
            }
        }
    }

    // The vertices: every distinct corner, in order
    std::set<Corner> cornerSet;
    for (const auto& t : tetCorners)
    {
        cornerSet.insert(t.begin(), t.end());
    }
    std::map<Corner, int> cornerIndex;
    vertices_.clear();
    for (const Corner& c : cornerSet)
    {
        cornerIndex.emplace(c, static_cast<int>(vertices_.size()));
        vertices_.push_back(c);
    }
    tets_.clear();
    tets_.reserve(tetCorners.size());
    for (const auto& t : tetCorners)
    {
        tets_.push_back
        ({{
            cornerIndex[t[0]], cornerIndex[t[1]],
            cornerIndex[t[2]], cornerIndex[t[3]]
        }});
    }
    std::sort(tets_.begin(), tets_.end());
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
    assembleTets(cellCodes);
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
    const ShapeOptimiser optimiser(reference_, vertices_, tets_);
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
