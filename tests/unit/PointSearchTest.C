// Unit tests: rbfq::PointSearch against brute force

#include "PointSearch.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace
{

using rbfqTest::randomCloud;

} // End anonymous namespace


TEST(PointSearch, NearestAgreesWithBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(2000, 1, -5, 5);
    const rbfq::PointArray queries = randomCloud(500, 2, -5, 5);
    const rbfq::PointSearch search(cloud);

    for (int q = 0; q < queries.rows(); ++q)
    {
        const rbfq::Vec3 x = queries.row(q).transpose();
        int best = -1;
        double bestD = 1e300;
        for (int i = 0; i < cloud.rows(); ++i)
        {
            const double d = (cloud.row(i).transpose() - x).norm();
            if (d < bestD) { bestD = d; best = i; }
        }
        const rbfq::PointSearch::Hit hit = search.nearest(x);
        EXPECT_EQ(hit.first, best);
        EXPECT_NEAR(hit.second, bestD, 1e-12);
    }
}


TEST(PointSearch, RadiusAgreesWithBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(1500, 3, -5, 5);
    const rbfq::PointArray queries = randomCloud(100, 4, -5, 5);
    const rbfq::PointSearch search(cloud);
    std::vector<rbfq::PointSearch::Hit> hits;

    for (int q = 0; q < queries.rows(); ++q)
    {
        const rbfq::Vec3 x = queries.row(q).transpose();
        const double r = 1.5;
        search.withinRadius(x, r, hits);

        std::vector<int> expected;
        for (int i = 0; i < cloud.rows(); ++i)
        {
            if ((cloud.row(i).transpose() - x).norm() <= r)
            {
                expected.push_back(i);
            }
        }
        ASSERT_EQ(hits.size(), expected.size());
        for (std::size_t k = 0; k < hits.size(); ++k)
        {
            EXPECT_EQ(hits[k].first, expected[k]);
            EXPECT_NEAR
            (
                hits[k].second,
                (cloud.row(expected[k]).transpose() - x).norm(),
                1e-12
            );
        }
    }
}


TEST(PointSearch, TieGoesToLowerIndex)
{
    // A lattice with its points numbered at random, queried at the middle
    // of every edge: two points exactly equidistant (0.5, exact in floating
    // point), the others at least 1.1 away.  The tree finds the two in an
    // order of its own; the answer must be the lower index, as a brute-force
    // search that keeps the first of equal distances gives it.
    const int n = 6;
    std::vector<int> label(n*n*n);
    for (std::size_t i = 0; i < label.size(); ++i)
    {
        label[i] = static_cast<int>(i);
    }
    std::mt19937 gen(5);
    std::shuffle(label.begin(), label.end(), gen);
    rbfq::PointArray cloud(n*n*n, 3);
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            for (int k = 0; k < n; ++k)
            {
                cloud.row(label[(i*n + j)*n + k]) << i, j, k;
            }
        }
    }
    const rbfq::PointSearch search(cloud);

    int queries = 0, higherFirst = 0;
    for (int q = 0; q < cloud.rows(); ++q)
    {
        for (int d = 0; d < 3; ++d)
        {
            rbfq::Vec3 x = cloud.row(q).transpose();
            if (x[d] == n - 1)
            {
                continue;
            }
            x[d] += 0.5;
            int best = -1;
            double bestD2 = 1e300;
            for (int i = 0; i < cloud.rows(); ++i)
            {
                const double d2 = (cloud.row(i).transpose() - x).squaredNorm();
                if (d2 < bestD2) { bestD2 = d2; best = i; }
            }
            const rbfq::PointSearch::Hit hit = search.nearest(x);
            EXPECT_EQ(hit.first, best) << "query " << x.transpose();
            EXPECT_EQ(hit.second, 0.5);
            ++queries;
            // is the lower index the upper point of the edge?
            rbfq::Vec3 y = x;
            y[d] += 0.5;
            higherFirst += (cloud.row(best).transpose() - y).norm() == 0;
        }
    }
    EXPECT_EQ(queries, 3*n*n*(n - 1));
    // both occur: the numbering is not the lattice's order
    EXPECT_GT(higherFirst, 0);
    EXPECT_LT(higherFirst, queries);
}


TEST(PointSearch, EmptyCloudIsAnInputError)
{
    EXPECT_THROW(rbfq::PointSearch(rbfq::PointArray(0, 3)), rbfq::InputError);
}
