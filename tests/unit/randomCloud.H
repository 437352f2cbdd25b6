// Unit-test helper: a random point cloud, uniform in a box, shared by the
// search, hybrid blend and RBF interpolator tests

#ifndef rbfqTest_randomCloud_H
#define rbfqTest_randomCloud_H

#include "rbfqTypes.H"

#include <random>

namespace rbfqTest
{

// n points, every coordinate uniform in [lo, hi), from the given seed
inline rbfq::PointArray randomCloud
(
    int n,
    unsigned seed,
    double lo = 0,
    double hi = 1
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    rbfq::PointArray p(n, 3);
    for (int i = 0; i < n; ++i)
    {
        p.row(i) << u(gen), u(gen), u(gen);
    }
    return p;
}

} // End namespace rbfqTest

#endif
