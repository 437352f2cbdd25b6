/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MeshValidity

Description
    OpenFOAM's validity rules for a moved mesh, written once: those of
    polyMesh::checkMeshMotion (and of checkMesh's corresponding checks),
    with OpenFOAM's double-precision VSMALL (1e-300) and SMALL (1e-15).
    Used by the motion solver's check of every step (which must give
    checkMeshMotion's verdict) and by MeshQuality, behind the function
    object.

    A mesh is invalid where
      - a cell volume is below VSMALL;
      - a face's area (the magnitude of its area vector) is below VSMALL;
      - a face pyramid is wrongly oriented (checkFacePyramids): the
        pyramid of a face with the centre of a cell beside it as apex has
        the volume (1/3) S . (c_cell - c_face), S the face's area vector
        (pointing out of its owner) and c_face its centre, as
        pyramid::mag computes it.  The owner's must be negative: wrong
        above SMALL; the neighbour's positive: wrong below -SMALL;
      - a face is 90 degrees or more non-orthogonal: its orthogonality
        (primitiveMeshTools::faceOrthogonality, the cosine of the angle
        between S and the line joining the cell centres) is at most SMALL.

    The callers compute the geometry in their own types; these functions
    only apply the rules to the numbers, with OpenFOAM's arithmetic where
    it matters for the verdict (the pyramid's factor 1/3).

SourceFiles
    MeshValidity.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshValidity_H
#define rbfq_MeshValidity_H

namespace rbfq
{

class MeshValidity
{
public:

    //- OpenFOAM's VSMALL and SMALL for double precision
    static constexpr double vSmall = 1e-300;
    static constexpr double small = 1e-15;

    //- A cell of this volume is invalid
    static bool badVolume(const double volume)
    {
        return volume < vSmall;
    }

    //- A face of this area (magnitude of its area vector) is invalid
    static bool badArea(const double area)
    {
        return area < vSmall;
    }

    //- The volume of a face pyramid from S . (c_cell - c_face)
    static double pyramidVolume(const double areaDotApexOffset)
    {
        return (1.0/3.0)*areaDotApexOffset;
    }

    //- Is the owner cell's pyramid of this volume wrongly oriented?
    static bool wrongOwnerPyramid(const double volume)
    {
        return volume > small;
    }

    //- Is the neighbour cell's pyramid of this volume wrongly oriented?
    static bool wrongNeighbourPyramid(const double volume)
    {
        return volume < -small;
    }

    //- Is a face of this orthogonality 90 degrees or more
    //  non-orthogonal?
    static bool nonOrthogonal(const double orthogonality)
    {
        return orthogonality <= small;
    }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
