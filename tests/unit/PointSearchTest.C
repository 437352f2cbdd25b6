// Unit tests: rbfq::PointSearch against brute force

#include "PointSearch.H"

#include <gtest/gtest.h>

#include <random>

namespace
{

rbfq::PointArray randomCloud(int n, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    rbfq::PointArray p(n, 3);
    for (int i = 0; i < n; ++i)
    {
        p.row(i) << u(gen), u(gen), u(gen);
    }
    return p;
}

} // End anonymous namespace


TEST(PointSearch, NearestAgreesWithBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(2000, 1);
    const rbfq::PointArray queries = randomCloud(500, 2);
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
    const rbfq::PointArray cloud = randomCloud(1500, 3);
    const rbfq::PointArray queries = randomCloud(100, 4);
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
    rbfq::PointArray cloud(3, 3);
    cloud << 1, 0, 0,
             -1, 0, 0,
             0, 5, 0;
    const rbfq::PointSearch search(cloud);
    EXPECT_EQ(search.nearest(rbfq::Vec3(0, 0, 0)).first, 0);
}


TEST(PointSearch, EmptyCloudIsAnInputError)
{
    EXPECT_THROW(rbfq::PointSearch(rbfq::PointArray(0, 3)), rbfq::InputError);
}
