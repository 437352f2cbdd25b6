/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "HybridBlend.H"
#include "BodySearch.H"
#include "PointSearch.H"

#include <algorithm>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::HybridBlend::HybridBlend
(
    const PointArray& boundaryPoints,
    const PointArray& points
)
:
    nBoundary_(static_cast<int>(boundaryPoints.rows())),
    points_(points),
    closest_(points.rows(), -1),
    distance_(points.rows(), 0.0),
    gap_(points.rows(), 1.0),
    weight_()
{
    if (nBoundary_ == 0)
    {
        throw InputError
        (
            "patches",
            "HybridBlend: no boundary point to take the motion from"
        );
    }
    if (points_.rows() == 0)
    {
        return;
    }

    const PointSearch search(boundaryPoints);
    for (int i = 0; i < size(); ++i)
    {
        const PointSearch::Hit hit = search.nearest(points_.row(i).transpose());
        closest_[i] = hit.first;
        distance_[i] = hit.second;
    }
}


rbfq::HybridBlend::HybridBlend
(
    const PointArray& boundaryPoints,
    const PointArray& points,
    const std::vector<int>& bodies
)
:
    HybridBlend(boundaryPoints, points)
{
    if (static_cast<int>(bodies.size()) != nBoundary_)
    {
        std::ostringstream msg;
        msg << "HybridBlend: " << bodies.size() << " body labels for "
            << nBoundary_ << " boundary points";
        throw InputError("bodies", msg.str());
    }

    if (points_.rows() == 0)
    {
        return;
    }
    const BodySearch search(boundaryPoints, bodies);

    for (int i = 0; i < size(); ++i)
    {
        const Vec3 x(points_.row(i).transpose());
        const int own = bodies[closest_[i]];
        if (own < 0)
        {
            // A fixed wall: its motion is zero, which the RBF matches
            // there already; pulling towards it only squeezes the cells
            // between it and a moving body
            gap_[i] = 0;
            continue;
        }
        // Infinite with no other body: s = 0, g = 1
        const double d2 = search.distanceToOthers(x, own);
        gap_[i] = gapFactorOf(d2 > 0 ? distance_[i]/d2 : 1.0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const double rbfq::HybridBlend::gapEnd = 1.0/3.0;


double rbfq::HybridBlend::gapFactorOf(double s)
{
    const double t = std::min(std::max(s/gapEnd, 0.0), 1.0);
    return (1 - t)*(1 - t)*(1 + 2*t);
}


double rbfq::HybridBlend::localMaxDistance() const
{
    double dMax = 0;
    for (std::size_t i = 0; i < distance_.size(); ++i)
    {
        dMax = std::max(dMax, distance_[i]);
    }
    return dMax;
}


void rbfq::HybridBlend::setWeight(const Weight& w)
{
    weight_.resize(distance_.size());
    for (std::size_t i = 0; i < distance_.size(); ++i)
    {
        weight_[i] = w.value(distance_[i])*gap_[i];
    }
}


void rbfq::HybridBlend::apply
(
    const std::vector<RigidMotion>& boundaryMotions,
    const PointArray& rbfDisplacement,
    PointArray& displacement,
    const std::vector<double>& factor
) const
{
    if (!hasWeight())
    {
        throw InputError
        (
            "weight",
            "HybridBlend::apply: no weighting function set (setWeight)"
        );
    }
    if (static_cast<int>(boundaryMotions.size()) != nBoundary_)
    {
        std::ostringstream msg;
        msg << "HybridBlend::apply: " << boundaryMotions.size()
            << " boundary motions given for " << nBoundary_
            << " boundary points";
        throw InputError("boundaryMotions", msg.str());
    }
    if (rbfDisplacement.rows() != points_.rows())
    {
        std::ostringstream msg;
        msg << "HybridBlend::apply: " << rbfDisplacement.rows()
            << " RBF displacements given for " << points_.rows()
            << " points";
        throw InputError("rbfDisplacement", msg.str());
    }
    if (!factor.empty() && static_cast<int>(factor.size()) != size())
    {
        std::ostringstream msg;
        msg << "HybridBlend::apply: " << factor.size()
            << " weight factors given for " << size() << " points";
        throw InputError("factor", msg.str());
    }

    displacement.resize(points_.rows(), 3);
    for (int i = 0; i < size(); ++i)
    {
        const Vec3 x0 = points_.row(i).transpose();
        const Vec3 dq = boundaryMotions[closest_[i]].displacement(x0);
        const double w = factor.empty() ? weight_[i] : weight_[i]*factor[i];
        displacement.row(i) =
            (w*dq + (1 - w)*rbfDisplacement.row(i).transpose()).transpose();
    }
}

// ************************************************************************* //
