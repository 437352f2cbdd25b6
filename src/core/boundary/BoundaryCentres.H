/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::BoundaryCentres

Description
    The RBF centres of a mesh motion, collected from the boundary once, and
    where each comes from: a point of a moving patch's surface, a point of
    a static patch, or the mirror image of either across a symmetry plane.

    Collection (constructor), from the moving patches' surfaces (gathered
    over every processor) and the static patches' points with their
    shortest edges (shortestEdges()):
      - every position is taken in the plane of a 2D case (MotionPlane);
      - sorted by position, exact duplicates removed (a point several
        processors hold, the front and back of a 2D column, a point two
        patches share): the same centres in the same order on every
        processor, whatever the decomposition; a moving patch's point
        comes before a static patch's at the same position;
      - with a mirror plane, the images of the centres that are not on it
        (farther than the merge tolerance) are centres too;
      - near-coincident centres (closer than 1e-3 of the local spacing, the
        shortest edge there: a baffle's two sides, a trailing edge closed
        far below its cells, a point a hair off the symmetry plane and its
        image) are one (CentreMerge): the moving patch's, then the static
        patch's, then the mirror image's.

    Every step, motions() gives each centre its displacement and rigid
    motion from those of the moving surfaces' points (static centres: zero
    and the identity; images: mirrored; 2D: moved into the plane).

Usage
    \verbatim
    const rbfq::BoundaryCentres centres
    (
        surfaces, staticPoints, staticSpacing, plane, mirror, mergeTol
    );
    centres.motions(surfaceDisplacements, surfaceMotions, disp, motions);
    \endverbatim

SourceFiles
    BoundaryCentres.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_BoundaryCentres_H
#define rbfq_BoundaryCentres_H

#include "rbfqTypes.H"
#include "BoundarySurface.H"
#include "MirrorPlane.H"
#include "MotionPlane.H"
#include "RigidMotion.H"

#include <vector>

namespace rbfq
{

class BoundaryCentres
{
public:

    //- Where a centre comes from
    struct Source
    {
        //- Index of its moving surface, or -1 for a static patch point
        int moving;

        //- Index into that moving surface's points (-1: static)
        int point;

        //- The mirror image of that point across the mirror plane?
        bool mirror;
    };


private:

    // Private data

        //- The plane of a 2D case
        MotionPlane plane_;

        //- The mirror plane (inactive: none)
        MirrorPlane mirror_;

        //- Centre positions (in the plane of a 2D case)
        PointArray positions_;

        //- Where each centre comes from
        std::vector<Source> sources_;

        //- The reference position of each centre's surface point, as the
        //  surface holds it (off the plane in 2D; zero for static centres)
        PointArray sourcePoints_;

        //- Number of near-coincident centres merged into others
        int nMerged_;


public:

    // Constructors

        //- Collect the centres.  movingSurfaces: every moving patch,
        //  gathered; staticPoints, staticSpacing: the static patches'
        //  points and their shortest edges (0: unknown), from every
        //  processor; mergeTol: the distance below which two positions are
        //  one (and a centre is on the mirror plane)
        BoundaryCentres
        (
            const std::vector<BoundarySurface>& movingSurfaces,
            const PointArray& staticPoints,
            const std::vector<double>& staticSpacing,
            const MotionPlane& plane,
            const MirrorPlane& mirror,
            double mergeTol
        );


    // Member Functions

        //- The shortest edge at each point of faces over points, in the
        //  plane (a 2D case's thickness is not an edge); 0 at a point no
        //  edge of non-zero length touches
        static std::vector<double> shortestEdges
        (
            const PointArray& points,
            const BoundarySurface::FaceList& faces,
            const MotionPlane& plane
        );

        //- Number of centres
        int size() const { return static_cast<int>(positions_.rows()); }

        //- Centre positions
        const PointArray& positions() const { return positions_; }

        //- Where each centre comes from
        const std::vector<Source>& sources() const { return sources_; }

        //- The body of each centre: its moving surface, -1 for the static
        //  patches (fixed walls)
        std::vector<int> bodies() const;

        //- Number of near-coincident centres merged into others
        int nMerged() const { return nMerged_; }

        //- Each centre's displacement and rigid motion, from those of the
        //  moving surfaces' points (surfaceDisplacements[m] has a row,
        //  surfaceMotions[m] an entry, per point of surface m)
        void motions
        (
            const std::vector<PointArray>& surfaceDisplacements,
            const std::vector<std::vector<RigidMotion>>& surfaceMotions,
            PointArray& displacements,
            std::vector<RigidMotion>& rigidMotions
        ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
