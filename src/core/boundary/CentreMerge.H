/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::CentreMerge

Description
    Merges near-coincident centres.  Two boundary points closer than

        max(absTol, relTol min(h_i, h_j))

    are one centre, with h_i the length of the shortest boundary edge at
    point i (its local mesh spacing): a tolerance that follows the mesh, so
    that a baffle's two sides, a trailing edge closed by a gap far below its
    cells, or a point a hair off a symmetry plane and its mirror image merge,
    while two points of a fine wall layer stay apart.  Every pair within the
    tolerance is found (a k-d tree, not only neighbours in a sorted order),
    and merging is transitive (a chain of close points is one cluster).

    Each cluster keeps the member of lowest priority value (ties: lowest
    index), so a caller can rank moving patches before static ones.

SourceFiles
    CentreMerge.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_CentreMerge_H
#define rbfq_CentreMerge_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class CentreMerge
{
    // Private data

        //- For every point the point it merges into (itself if kept)
        std::vector<int> keptAs_;

        //- Number of points kept
        int nKept_;


public:

    // Constructors

        //- Merge the points with their local lengths (> 0, or 0: unknown,
        //  only absTol then) and priorities (lower is kept)
        CentreMerge
        (
            const PointArray& points,
            const std::vector<double>& localLength,
            const std::vector<int>& priority,
            double relTol,
            double absTol
        );


    // Member Functions

        //- The point that point i merges into (i itself if kept)
        int keptAs(int i) const
        {
            return keptAs_[i];
        }

        //- Is point i kept?
        bool kept(int i) const
        {
            return keptAs_[i] == i;
        }

        //- Number of points kept
        int nKept() const
        {
            return nKept_;
        }

        //- Number of points merged away
        int nMerged() const
        {
            return static_cast<int>(keptAs_.size()) - nKept_;
        }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
