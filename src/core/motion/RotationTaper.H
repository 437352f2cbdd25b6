/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RotationTaper

Description
    The share of its own rotation that each centre hands to rigidMotionRbf,
    where another body close by turns differently.

    rigidMotionRbf interpolates the centres' rigid motions.  A slat turning
    about its hinge a few thousandths of a chord from the fixed main
    element gives rotation data that jump from the slat's angle to zero
    across that gap.  The RBF fit of such a jump has large, oscillating
    weights, and the interpolated rotation, multiplied by the lever arm of
    every point from the hinge, moved cells one chord away by many times
    the largest boundary displacement (doc/slatsAndFlapsStudy.md).

    The taper removes the jump from the data, not from the motion.  Centre
    j keeps the share alpha_j of its rotation vector omega_j and takes the
    translation that still moves it exactly where its body moves it:

        R_j' = exp(alpha_j omega_j),  T_j' = c_j + d_j - R_j' c_j,

    (c_j its reference position, d_j its displacement), so every boundary
    point is still reproduced exactly, whatever alpha_j is.  alpha_j = 0 is
    a pure translation: near a gap the method turns into the rbf method's
    interpolation of displacements, which has no jump there.

        alpha_j = min over bodies b other than j's of
                  1 - (1 - s(r_jb / L)) m(|omega_j - omega_b| / theta0),

        s(x) = x^2 (3 - 2 x) for x < 1, 1 beyond;   m(y) = min(y, 1),

    r_jb the distance from c_j to the closest centre of body b (found once,
    in the reference configuration), omega_b that centre's rotation, L the
    taper length (rotationTaper) and theta0 = 1 degree.  So:
      - alpha_j = 1 (no change) farther than L from every other body, and
        wherever the bodies near by turn alike (the four elements of an
        airfoil turning together; a whole case moving rigidly);
      - alpha_j falls smoothly (s is C1) to 1 - m at the other body's wall;
      - alpha_j is continuous in time (m is), so no step jumps.
    Bodies are the caller's labels (each moving patch one body, the static
    patches one, label -1); no labels: each centre is its own body.

    The taper depends only on distances and on differences of rotations:
    shifting or turning the whole case changes nothing.  Set up once (one
    k-d tree per body: BodySearch); per step it costs O(centres x nearby
    bodies).

SourceFiles
    RotationTaper.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RotationTaper_H
#define rbfq_RotationTaper_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class RotationTaper
{
public:

    //- Rotation difference at which another body counts in full (1 degree)
    static const double fullMismatch;


private:

    // Private data

        //- Taper length (0: no taper)
        double length_;

        //- Per centre: the closest centre of each other body within length_,
        //  and its distance
        std::vector<std::vector<std::pair<int, double>>> near_;


public:

    //- Set up from the reference centres and their bodies (empty: each
    //  centre its own body); length <= 0: no taper
    RotationTaper
    (
        const PointArray& centres,
        const std::vector<int>& bodies,
        double length
    );

    //- Taper length
    double length() const { return length_; }

    //- Number of other bodies within the taper length of centre j
    int nNear(int j) const { return static_cast<int>(near_[j].size()); }

    //- The share alpha_j in [0, 1] of every centre's rotation vector
    void shares
    (
        const std::vector<Vec3>& omega,
        std::vector<double>& alpha
    ) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
