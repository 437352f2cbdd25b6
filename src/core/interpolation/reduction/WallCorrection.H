/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::WallCorrection

Description
    Carries the error a reduced RBF interpolation leaves at the boundary
    points that are not centres into the points near the boundary, so that
    the walls are still matched exactly.

    With e_j the error (wanted minus interpolated value) at boundary point
    c_j, a point x gets

        e(x) = beta(r_1/R_c) sum_j a_j(x) e_j

    where the sum runs over the k boundary points closest to x and

      - a_j are modified Shepard weights (Franke and Little): with r_j the
        distance to c_j and R the distance to the (k+1)-th closest boundary
        point, w_j = ((R - r_j)/(R r_j))^2 and a_j = w_j / sum w.  They
        interpolate (a point on c_j gets e_j), and they are continuous: a
        boundary point enters or leaves the k closest with zero weight;
      - beta(s) = (1 - s)^4 (4 s + 1) for s < 1, 0 beyond, of the distance
        r_1 to the closest boundary point (a continuous function of x, even
        where the closest point changes): 1 on the wall, 0 from R_c on.

    So the correction is exact on the walls, continuous everywhere, and
    vanishes beyond the correction radius R_c.  There is no system to solve,
    so near-coincident boundary points cost nothing.  The stencils and
    weights are computed once, from the reference positions; each step is a
    sparse product.

SourceFiles
    WallCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WallCorrection_H
#define rbfq_WallCorrection_H

#include "rbfqTypes.H"

#include <vector>

namespace rbfq
{

class WallCorrection
{
    // Private data

        //- For point i: boundary points index_[start_[i] .. start_[i+1])
        //  with weights weight_[...] (beta included)
        std::vector<long> start_;
        std::vector<int> index_;
        std::vector<double> weight_;

        //- Number of boundary points
        int nBoundary_;


public:

    // Constructors

        //- The stencils of the points for the boundary points, with k
        //  neighbours (>= 1) and the correction radius (> 0)
        WallCorrection
        (
            const PointArray& boundary,
            const PointArray& points,
            int nNeighbours,
            double radius
        );


    // Member Functions

        //- Add the correction of the boundary errors (nBoundary x m) to out
        //  (nPoints x m)
        void add(const Eigen::MatrixXd& errors, RowMatrix& out) const;

        //- Number of points with a non-empty stencil
        long nCorrected() const;

        //- Number of points
        int nPoints() const
        {
            return static_cast<int>(start_.size()) - 1;
        }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
