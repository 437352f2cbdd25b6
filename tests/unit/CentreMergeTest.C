// Unit tests: merging near-coincident centres with a tolerance relative to
// the local mesh spacing

#include "CentreMerge.H"

#include <gtest/gtest.h>

TEST(CentreMerge, FindsPairsThatAreNotNeighboursInSortedOrder)
{
    // Sorted by x, then y: a, b, c.  a and c are 2e-10 apart in x but b
    // sits between them in that order (a lexicographic scan compares a
    // with b and b with c only)
    rbfq::PointArray p(3, 3);
    p << 0,     0, 0,
         1e-10, 5, 0,
         2e-10, 0, 0;
    const std::vector<double> h(3, 0.01);
    const rbfq::CentreMerge m(p, h, std::vector<int>(3, 0), 1e-3, 0);
    EXPECT_EQ(m.nKept(), 2);
    EXPECT_TRUE(m.kept(0));
    EXPECT_TRUE(m.kept(1));
    EXPECT_EQ(m.keptAs(2), 0);
}


TEST(CentreMerge, ToleranceFollowsTheLocalSpacing)
{
    // Two points 1e-6 apart: one centre where the cells are 1e-2, two
    // where they are 1e-4 (a fine wall layer: 1e-3 of it is 1e-7)
    rbfq::PointArray p(4, 3);
    p << 0, 0, 0,
         1e-6, 0, 0,
         5, 0, 0,
         5 + 1e-6, 0, 0;
    const std::vector<double> h({1e-2, 1e-2, 1e-4, 1e-4});
    const rbfq::CentreMerge m(p, h, std::vector<int>(4, 0), 1e-3, 1e-12);
    EXPECT_EQ(m.keptAs(1), 0);
    EXPECT_TRUE(m.kept(2));
    EXPECT_TRUE(m.kept(3));
    EXPECT_EQ(m.nMerged(), 1);

    // The smaller spacing of the two decides
    const std::vector<double> mixed({1e-2, 1e-4, 1, 1});
    const rbfq::CentreMerge n(p, mixed, std::vector<int>(4, 0), 1e-3, 1e-12);
    EXPECT_TRUE(n.kept(1));
}


TEST(CentreMerge, ChainsMergeAndTheLowestPriorityIsKept)
{
    // A chain 0 - 1 - 2, each link within the tolerance, 0 and 2 not:
    // one cluster; point 2 has the best (lowest) priority
    rbfq::PointArray p(3, 3);
    p << 0, 0, 0,
         8e-6, 0, 0,
         1.6e-5, 0, 0;
    const std::vector<double> h(3, 1e-2);
    const rbfq::CentreMerge m(p, h, std::vector<int>({1, 1, 0}), 1e-3, 0);
    EXPECT_EQ(m.nKept(), 1);
    EXPECT_EQ(m.keptAs(0), 2);
    EXPECT_EQ(m.keptAs(1), 2);
    EXPECT_TRUE(m.kept(2));
}


TEST(CentreMerge, AbsoluteToleranceAloneWithoutLengths)
{
    rbfq::PointArray p(2, 3);
    p << 0, 0, 0,
         1e-13, 0, 0;
    const rbfq::CentreMerge m(p, std::vector<double>(2, 0),
        std::vector<int>(2, 0), 1e-3, 1e-12);
    EXPECT_EQ(m.nKept(), 1);
    const rbfq::CentreMerge none(p, std::vector<double>(2, 0),
        std::vector<int>(2, 0), 1e-3, 0);
    EXPECT_EQ(none.nKept(), 2);
}
