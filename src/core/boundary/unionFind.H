/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    A union-find forest over the indices 0..n-1 (parent[i] == i at a root),
    as the point merges use it: unionFind::root with path halving, and
    unionFind::join, which makes the smaller root the root of both, so that
    a cluster's root is its lowest index.

\*---------------------------------------------------------------------------*/

#ifndef rbfq_unionFind_H
#define rbfq_unionFind_H

#include <algorithm>
#include <vector>

namespace rbfq
{
namespace unionFind
{

//- Root of i
inline int root(std::vector<int>& parent, int i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

//- Join the trees of i and j
inline void join(std::vector<int>& parent, int i, int j)
{
    const int a = root(parent, i);
    const int b = root(parent, j);
    if (a != b)
    {
        parent[std::max(a, b)] = std::min(a, b);
    }
}

} // End namespace unionFind
} // End namespace rbfq

#endif

// ************************************************************************* //
