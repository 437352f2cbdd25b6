/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::SlidingProjection

Description
    The projection of a boundary point's displacement onto the directions
    in which it may slide: a point that must stay in the planes with the
    given normals (symmetry planes, the tangent planes of symmetry or
    sliding patches) keeps only the components of its displacement along
    all of them: I - n n for one plane, t t along the line where two meet,
    0 where three meet.

    The normals are made independent by Gram-Schmidt (a normal whose part
    independent of the ones before it is shorter than 1e-3 adds nothing,
    e.g. two patches in one plane), with the arithmetic of OpenFOAM's
    vector operations (x, y, z summed in that order).

Usage
    \verbatim
    const Eigen::Matrix3d P = rbfq::SlidingProjection::fromNormals(normals);
    d = P*d;
    \endverbatim

SourceFiles
    SlidingProjection.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_SlidingProjection_H
#define rbfq_SlidingProjection_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class SlidingProjection
{
public:

    //- The shortest independent part of a normal that counts
    static constexpr double independence = 1e-3;

    //- The projection for a point that must stay in the planes of these
    //  unit normals (none: the identity)
    static Eigen::Matrix3d fromNormals(const std::vector<Vec3>& normals);
};

} // End namespace rbfq

#endif

// ************************************************************************* //
