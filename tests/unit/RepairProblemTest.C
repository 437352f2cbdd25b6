// Unit tests: rbfq::RepairProblem (the shape repair's problem assembled
// from pieces of a region, independent of how the region is split)

#include "RepairProblem.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

namespace
{

//- Two unit hexahedra side by side along x: 12 points
std::vector<rbfq::Vec3> points()
{
    std::vector<rbfq::Vec3> p;
    for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
    {
        p.push_back(rbfq::Vec3(i, j, k));
    }
    return p;
}

int at(int i, int j, int k) { return i + 3*j + 6*k; }

//- The faces of hexahedron h (0 or 1), outward
std::vector<std::vector<int>> hexFaces(int h)
{
    const int i0 = h, i1 = h + 1;
    return
    {
        {at(i0, 0, 0), at(i0, 0, 1), at(i0, 1, 1), at(i0, 1, 0)},
        {at(i1, 0, 0), at(i1, 1, 0), at(i1, 1, 1), at(i1, 0, 1)},
        {at(i0, 0, 0), at(i1, 0, 0), at(i1, 0, 1), at(i0, 0, 1)},
        {at(i0, 1, 0), at(i0, 1, 1), at(i1, 1, 1), at(i1, 1, 0)},
        {at(i0, 0, 0), at(i0, 1, 0), at(i1, 1, 0), at(i1, 0, 0)},
        {at(i0, 0, 1), at(i1, 0, 1), at(i1, 1, 1), at(i0, 1, 1)}
    };
}

//- A piece of the given cells: its nodes in the order given by order
//  (mesh points), every face starting at its second point when rotate is
//  set (the same outward face, stored from another point)
struct Piece
{
    std::vector<double> nodeData;
    std::vector<int> cellCodes;
    std::vector<int> meshPoint;

    Piece
    (
        const std::vector<int>& cells,
        const std::vector<int>& order,
        bool rotate,
        const rbfq::Vec3& shift,
        const std::vector<bool>& free
    )
    {
        const std::vector<rbfq::Vec3> p(points());
        std::map<int, int> nodeOf;
        for (const int q : order)
        {
            nodeOf[q] = static_cast<int>(meshPoint.size());
            meshPoint.push_back(q);
            rbfq::RepairProblem::appendNode
            (
                nodeData, p[q], p[q] + shift*q, p[q],
                Eigen::Matrix3d::Identity(), free[q]
            );
        }
        for (const int c : cells)
        {
            std::vector<int> cp;
            for (const auto& f : hexFaces(c))
            {
                cp.insert(cp.end(), f.begin(), f.end());
            }
            std::sort(cp.begin(), cp.end());
            cp.erase(std::unique(cp.begin(), cp.end()), cp.end());
            cellCodes.push_back(static_cast<int>(cp.size()));
            for (const int q : cp)
            {
                cellCodes.push_back(nodeOf.at(q));
            }
            cellCodes.push_back(6);
            for (auto f : hexFaces(c))
            {
                if (rotate)
                {
                    std::rotate(f.begin(), f.begin() + 1, f.end());
                }
                cellCodes.push_back(static_cast<int>(f.size()));
                for (const int q : f)
                {
                    cellCodes.push_back(nodeOf.at(q));
                }
            }
        }
    }
};

std::vector<int> range(int n)
{
    std::vector<int> r(n);
    for (int i = 0; i < n; ++i) r[i] = i;
    return r;
}

} // End anonymous namespace


TEST(RepairProblem, NodeRecordLayout)
{
    std::vector<double> d;
    Eigen::Matrix3d P;
    P << 1, 2, 3, 4, 5, 6, 7, 8, 9;
    rbfq::RepairProblem::appendNode
    (
        d, rbfq::Vec3(1, 2, 3), rbfq::Vec3(4, 5, 6), rbfq::Vec3(7, 8, 9), P,
        true
    );
    ASSERT_EQ(int(d.size()), rbfq::RepairProblem::nodeWidth);
    EXPECT_EQ(d[3], 4);
    EXPECT_EQ(d[6], 7);
    EXPECT_EQ(d[9 + 1], 2);     // row by row
    EXPECT_EQ(d[9 + 3], 4);
    EXPECT_EQ(d[18], 1);
}


TEST(RepairProblem, SamePiecesWhateverTheSplit)
{
    // The whole region in one piece against two pieces (one cell each,
    // nodes in another order, faces stored from another point in the
    // second): the same nodes, faces, cells and variables
    const rbfq::Vec3 shift(0.001, -0.002, 0.0005);
    std::vector<bool> free(12, false);
    free[at(1, 0, 0)] = free[at(1, 1, 1)] = true;

    const Piece whole({0, 1}, range(12), false, shift, free);
    const rbfq::RepairProblem one({whole.nodeData}, {whole.cellCodes});

    std::vector<int> order0, order1;
    for (int q = 11; q >= 0; --q)
    {
        if (q % 3 != 2) order0.push_back(q);
        if (q % 3 != 0) order1.insert(order1.begin(), q);
    }
    const Piece a({0}, order0, false, shift, free);
    const Piece b({1}, order1, true, shift, free);
    const rbfq::RepairProblem two
    (
        {a.nodeData, b.nodeData}, {a.cellCodes, b.cellCodes}
    );

    EXPECT_EQ(two.nNodes(), 12);
    EXPECT_EQ(two.referenceNodes(), one.referenceNodes());
    EXPECT_EQ(two.currentNodes(), one.currentNodes());
    EXPECT_EQ(two.faces(), one.faces());
    ASSERT_EQ(two.cells().size(), one.cells().size());
    for (std::size_t c = 0; c < one.cells().size(); ++c)
    {
        ASSERT_EQ(two.cells()[c].size(), one.cells()[c].size());
        for (std::size_t i = 0; i < one.cells()[c].size(); ++i)
        {
            EXPECT_EQ(two.cells()[c][i].face, one.cells()[c][i].face);
            EXPECT_EQ(two.cells()[c][i].sign, one.cells()[c][i].sign);
        }
    }
    EXPECT_EQ(two.variableOfNode(), one.variableOfNode());
    EXPECT_EQ(two.nFree(), 2);

    // 2 hexahedra: 11 faces (the middle one shared), in canonical order
    // (the smallest node first, then its smaller neighbour), sorted; the
    // shared face points out of one cell and into the other
    ASSERT_EQ(int(one.faces().size()), 11);
    EXPECT_TRUE(std::is_sorted(one.faces().begin(), one.faces().end()));
    for (const auto& f : one.faces())
    {
        EXPECT_EQ(*std::min_element(f.begin(), f.end()), f[0]);
        EXPECT_LT(f[1], f.back());
    }
    int shared = 0;
    for (const auto& cf0 : one.cells()[0])
    {
        for (const auto& cf1 : one.cells()[1])
        {
            if (cf0.face == cf1.face)
            {
                ++shared;
                EXPECT_EQ(cf0.sign, -cf1.sign);
            }
        }
    }
    EXPECT_EQ(shared, 1);

    // Every pyramid of the reference is positive: the signs turn the faces
    // out of their cells
    const rbfq::ShapeOptimiser opt(one.referenceNodes(), one.faces(), one.cells());
    EXPECT_EQ(opt.nPyramids(), 12);
    for (const double q : opt.qualities(one.referenceNodes()))
    {
        EXPECT_DOUBLE_EQ(q, 1);
    }

    // Each piece's nodes back in its own order
    const rbfq::PointArray pb = two.piecePositions(1);
    for (std::size_t n = 0; n < b.meshPoint.size(); ++n)
    {
        const int q = b.meshPoint[n];
        EXPECT_EQ(pb.row(n), (points()[q] + shift*q).transpose());
    }
}


TEST(RepairProblem, FreeOnlyWhereEveryPieceSaysSoAndKeysShareVariables)
{
    // The shared face's points (x = 1) are free in one piece only: fixed.
    // Two free points with one key (a 2D column) are one variable
    std::vector<bool> freeA(12, true), freeB(12, false);
    const Piece a({0}, {0, 1, 3, 4, 6, 7, 9, 10}, false, rbfq::Vec3::Zero(), freeA);
    const Piece b({1}, {1, 2, 4, 5, 7, 8, 10, 11}, false, rbfq::Vec3::Zero(), freeB);
    const rbfq::RepairProblem p({a.nodeData, b.nodeData}, {a.cellCodes, b.cellCodes});
    EXPECT_EQ(p.nFree(), 4);    // x = 0 only
    for (int c = 0; c < p.nNodes(); ++c)
    {
        const bool atZero = p.referenceNodes()(c, 0) == 0;
        EXPECT_EQ(p.variableOfNode()[c] >= 0, atZero);
    }

    std::vector<double> nd;
    for (int z = 0; z < 2; ++z)
    {
        rbfq::RepairProblem::appendNode
        (
            nd, rbfq::Vec3(0, 0, z), rbfq::Vec3(0, 0, z), rbfq::Vec3::Zero(),
            Eigen::Matrix3d::Identity(), true
        );
    }
    const rbfq::RepairProblem column({nd}, {std::vector<int>()});
    EXPECT_EQ(column.variableOfNode(), std::vector<int>({0, 0}));
    EXPECT_EQ(int(column.projection().size()), 1);
}


TEST(RepairProblem, OptimiseUntanglesAndBadInputThrows)
{
    // A free middle point pushed through the far side: the optimiser
    // moves it back inside (the start's worst quality is negative)
    std::vector<bool> free(12, false);
    free[at(1, 0, 0)] = true;
    const Piece whole({0, 1}, range(12), false, rbfq::Vec3::Zero(), free);
    std::vector<double> nd(whole.nodeData);
    nd[rbfq::RepairProblem::nodeWidth*at(1, 0, 0) + 3] = 2.5;
    nd[rbfq::RepairProblem::nodeWidth*at(1, 0, 0) + 4] = 0.8;
    nd[rbfq::RepairProblem::nodeWidth*at(1, 0, 0) + 5] = 0.7;
    rbfq::RepairProblem p({nd}, {whole.cellCodes});
    const rbfq::ShapeOptimiser::Result r = p.optimise(rbfq::ShapeOptimiser::Settings());
    EXPECT_LT(r.minQualityBefore, 0);
    EXPECT_GT(r.minQualityAfter, r.minQualityBefore);
    EXPECT_LT(p.currentNodes()(at(1, 0, 0), 0), 2);

    std::vector<int> badCodes(whole.cellCodes);
    badCodes[1] = 99;
    EXPECT_THROW(rbfq::RepairProblem({whole.nodeData}, {badCodes}), rbfq::Error);
    EXPECT_THROW
    (
        rbfq::RepairProblem({whole.nodeData}, std::vector<std::vector<int>>()),
        rbfq::Error
    );
}
