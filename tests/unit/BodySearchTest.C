// Unit tests: rbfq::BodySearch against brute force

#include "BodySearch.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

typedef rbfq::BodySearch::Hit Hit;

using rbfqTest::randomCloud;

// A static label -1 and three bodies, drawn at random
std::vector<int> randomBodies(int n, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_int_distribution<int> u(-1, 2);
    std::vector<int> bodies(n);
    for (int& b : bodies)
    {
        b = u(gen);
    }
    return bodies;
}

// By brute force: the closest point of every label other than body that is
// closer than radius (ties: lowest index), by ascending label
std::vector<Hit> bruteNearestOfOthers
(
    const rbfq::PointArray& points,
    const std::vector<int>& bodies,
    const rbfq::Vec3& x,
    int body,
    double radius
)
{
    std::vector<Hit> hits;
    for (int label = -1; label <= 2; ++label)
    {
        if (label == body)
        {
            continue;
        }
        Hit best(-1, std::numeric_limits<double>::infinity());
        for (int i = 0; i < points.rows(); ++i)
        {
            const double d = (points.row(i).transpose() - x).norm();
            if (bodies[i] == label && d < best.second)
            {
                best = Hit(i, d);
            }
        }
        if (best.first >= 0 && best.second < radius)
        {
            hits.push_back(best);
        }
    }
    return hits;
}

// Compares the hits: the same points (exactly), the same distances
void expectSameHits
(
    const std::vector<Hit>& hits,
    const std::vector<Hit>& expected,
    int query
)
{
    ASSERT_EQ(hits.size(), expected.size()) << "query " << query;
    for (std::size_t k = 0; k < hits.size(); ++k)
    {
        EXPECT_EQ(hits[k].first, expected[k].first) << "query " << query;
        EXPECT_NEAR(hits[k].second, expected[k].second, 1e-12)
            << "query " << query;
    }
}

} // End anonymous namespace


TEST(BodySearch, NearestOfEachOtherBodyAgainstBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(600, 31, -5, 5);
    const std::vector<int> bodies = randomBodies(600, 32);
    const rbfq::BodySearch search(cloud, bodies);
    ASSERT_EQ(search.nBodies(), 4);
    EXPECT_EQ(search.labels(), (std::vector<int>{-1, 0, 1, 2}));

    // The cloud's own points (their own point, at distance 0, must not be
    // found) and points elsewhere, as members of every body and of none
    const rbfq::PointArray elsewhere = randomCloud(200, 33, -5, 5);
    std::vector<Hit> hits;
    int query = 0;
    for (int i = 0; i < cloud.rows(); ++i, ++query)
    {
        const rbfq::Vec3 x = cloud.row(i).transpose();
        search.nearestOfOthers(x, bodies[i], hits);
        expectSameHits
        (
            hits,
            bruteNearestOfOthers
            (
                cloud, bodies, x, bodies[i],
                std::numeric_limits<double>::infinity()
            ),
            query
        );
        EXPECT_EQ(hits.size(), 3u);
    }
    for (int i = 0; i < elsewhere.rows(); ++i)
    {
        const rbfq::Vec3 x = elsewhere.row(i).transpose();
        for (int body = -1; body <= 3; ++body, ++query)
        {
            search.nearestOfOthers(x, body, hits);
            expectSameHits
            (
                hits,
                bruteNearestOfOthers
                (
                    cloud, bodies, x, body,
                    std::numeric_limits<double>::infinity()
                ),
                query
            );
            EXPECT_EQ(hits.size(), body == 3 ? 4u : 3u);
        }
    }
}


TEST(BodySearch, RadiusCutOffAgainstBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(600, 41, -5, 5);
    const std::vector<int> bodies = randomBodies(600, 42);
    const rbfq::BodySearch search(cloud, bodies);

    // About as far as the closest point of a body is: some in, some out
    const double radius = 1.0;
    std::vector<Hit> hits;
    int kept = 0, cut = 0;
    for (int i = 0; i < cloud.rows(); ++i)
    {
        const rbfq::Vec3 x = cloud.row(i).transpose();
        search.nearestOfOthers(x, bodies[i], hits, radius);
        expectSameHits
        (
            hits,
            bruteNearestOfOthers(cloud, bodies, x, bodies[i], radius),
            i
        );
        for (const Hit& h : hits)
        {
            EXPECT_NE(bodies[h.first], bodies[i]);
            EXPECT_LT(h.second, radius);
        }
        kept += static_cast<int>(hits.size());
        cut += 3 - static_cast<int>(hits.size());
    }
    EXPECT_GT(kept, 200);
    EXPECT_GT(cut, 200);

    // The cut-off is strict: a point exactly at the radius is out
    const rbfq::Vec3 x = cloud.row(0).transpose();
    search.nearestOfOthers(x, bodies[0], hits);
    ASSERT_FALSE(hits.empty());
    const Hit first = hits[0];
    search.nearestOfOthers(x, bodies[0], hits, first.second);
    for (const Hit& h : hits)
    {
        EXPECT_NE(h.first, first.first);
    }
    search.nearestOfOthers
    (
        x, bodies[0], hits, std::nextafter(first.second, 1e300)
    );
    ASSERT_FALSE(hits.empty());
    EXPECT_EQ(hits[0].first, first.first);
}


TEST(BodySearch, DistanceToOthersAgainstBruteForce)
{
    const rbfq::PointArray cloud = randomCloud(500, 51, -5, 5);
    const std::vector<int> bodies = randomBodies(500, 52);
    const rbfq::BodySearch search(cloud, bodies);
    const rbfq::PointArray queries = randomCloud(300, 53, -5, 5);

    for (int q = 0; q < queries.rows(); ++q)
    {
        const rbfq::Vec3 x = queries.row(q).transpose();
        for (int body = -1; body <= 2; ++body)
        {
            double d = std::numeric_limits<double>::infinity();
            for (int i = 0; i < cloud.rows(); ++i)
            {
                if (bodies[i] != body)
                {
                    d = std::min(d, (cloud.row(i).transpose() - x).norm());
                }
            }
            EXPECT_NEAR(search.distanceToOthers(x, body), d, 1e-12)
                << "query " << q << " body " << body;
        }
    }
}


TEST(BodySearch, OneBodyAndNoPoints)
{
    // One body: no other body to find; any other label finds it
    const rbfq::PointArray cloud = randomCloud(50, 61, -5, 5);
    const rbfq::BodySearch one(cloud, std::vector<int>(50, 4));
    const rbfq::Vec3 x(0.1, 0.2, 0.3);
    std::vector<Hit> hits(1, Hit(7, 7.0));
    one.nearestOfOthers(x, 4, hits);
    EXPECT_TRUE(hits.empty());
    EXPECT_EQ(one.distanceToOthers(x, 4), std::numeric_limits<double>::infinity());
    one.nearestOfOthers(x, -1, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(one.distanceToOthers(x, -1), hits[0].second, 0);

    const rbfq::BodySearch none(rbfq::PointArray(0, 3), std::vector<int>());
    EXPECT_EQ(none.nBodies(), 0);
    none.nearestOfOthers(x, 0, hits);
    EXPECT_TRUE(hits.empty());
    EXPECT_EQ(none.distanceToOthers(x, 0), std::numeric_limits<double>::infinity());
}


TEST(BodySearch, OneLabelPerPoint)
{
    const rbfq::PointArray cloud = randomCloud(10, 71, -5, 5);
    EXPECT_THROW
    (
        rbfq::BodySearch(cloud, std::vector<int>(9, 0)),
        rbfq::InputError
    );
}
