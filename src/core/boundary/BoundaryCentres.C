/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "BoundaryCentres.H"
#include "CentreMerge.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

//- A candidate centre: its position in the plane, its rank (0 moving, 1
//  static), its source (moving surface and point, -1 -1 for static) and
//  its local spacing.  Sorted as a tuple: by position, then rank
typedef std::tuple<double, double, double, int, int, int, double> Candidate;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::BoundaryCentres::BoundaryCentres
(
    const std::vector<BoundarySurface>& movingSurfaces,
    const PointArray& staticPoints,
    const std::vector<double>& staticSpacing,
    const MotionPlane& plane,
    const MirrorPlane& mirror,
    double mergeTol
)
:
    plane_(plane),
    mirror_(mirror),
    positions_(0, 3),
    sources_(),
    sourcePoints_(0, 3),
    nMerged_(0)
{
    if (static_cast<std::size_t>(staticPoints.rows()) != staticSpacing.size())
    {
        std::ostringstream msg;
        msg << "BoundaryCentres: " << staticPoints.rows()
            << " static points, " << staticSpacing.size() << " spacings";
        throw Error(msg.str());
    }

    std::vector<Candidate> candidates;
    for (int m = 0; m < static_cast<int>(movingSurfaces.size()); ++m)
    {
        const PointArray& sp = movingSurfaces[m].points();
        const std::vector<double> h
        (
            shortestEdges(sp, movingSurfaces[m].faces(), plane_)
        );
        for (int i = 0; i < sp.rows(); ++i)
        {
            const Vec3 p(plane_.point(sp.row(i).transpose()));
            candidates.push_back(Candidate(p.x(), p.y(), p.z(), 0, m, i, h[i]));
        }
    }
    for (int i = 0; i < staticPoints.rows(); ++i)
    {
        const Vec3 p(plane_.point(staticPoints.row(i).transpose()));
        candidates.push_back
        (
            Candidate(p.x(), p.y(), p.z(), 1, -1, -1, staticSpacing[i])
        );
    }

    // Sorted, exact duplicates removed (the smallest spacing kept)
    std::sort(candidates.begin(), candidates.end());
    std::vector<Vec3> centres;
    std::vector<double> spacing;
    std::vector<int> priority;
    for (const Candidate& c : candidates)
    {
        const Vec3 x(std::get<0>(c), std::get<1>(c), std::get<2>(c));
        const double h = std::get<6>(c);
        if (!centres.empty() && (centres.back() - x).norm() <= mergeTol)
        {
            if (h > 0 && (spacing.back() == 0 || h < spacing.back()))
            {
                spacing.back() = h;
            }
            continue;
        }
        centres.push_back(x);
        spacing.push_back(h);
        priority.push_back(std::get<3>(c));
        Source src;
        src.moving = std::get<4>(c);
        src.point = std::get<5>(c);
        src.mirror = false;
        sources_.push_back(src);
    }

    // Their mirror images (those not on the plane)
    if (mirror_.active())
    {
        const std::size_t nOwn = centres.size();
        for (std::size_t k = 0; k < nOwn; ++k)
        {
            if (std::abs(mirror_.distance(centres[k])) > mergeTol)
            {
                centres.push_back(mirror_.point(centres[k]));
                spacing.push_back(spacing[k]);
                priority.push_back(2);
                Source src(sources_[k]);
                src.mirror = true;
                sources_.push_back(src);
            }
        }
    }

    // Near-coincident centres are one: the lowest priority's
    PointArray all(static_cast<Eigen::Index>(centres.size()), 3);
    for (std::size_t k = 0; k < centres.size(); ++k)
    {
        all.row(k) = centres[k].transpose();
    }
    const CentreMerge merge(all, spacing, priority, 1e-3, mergeTol);
    nMerged_ = merge.nMerged();

    positions_.resize(merge.nKept(), 3);
    sourcePoints_.setZero(merge.nKept(), 3);
    std::vector<Source> kept;
    for (std::size_t k = 0; k < centres.size(); ++k)
    {
        if (merge.kept(k))
        {
            const Eigen::Index j = static_cast<Eigen::Index>(kept.size());
            positions_.row(j) = centres[k].transpose();
            const Source& src = sources_[k];
            if (src.moving >= 0)
            {
                sourcePoints_.row(j) =
                    movingSurfaces[src.moving].points().row(src.point);
            }
            kept.push_back(src);
        }
    }
    sources_.swap(kept);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<double> rbfq::BoundaryCentres::shortestEdges
(
    const PointArray& points,
    const BoundarySurface::FaceList& faces,
    const MotionPlane& plane
)
{
    const double none = std::numeric_limits<double>::infinity();
    std::vector<double> h(points.rows(), none);
    for (const BoundarySurface::Face& f : faces)
    {
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            const int a = f[k];
            const int b = f[(k + 1) % f.size()];
            const Vec3 d
            (
                plane.point(points.row(a).transpose())
              - plane.point(points.row(b).transpose())
            );
            // The length summed as OpenFOAM's mag does: x^2 + y^2 + z^2
            const double l = std::sqrt(d[0]*d[0] + d[1]*d[1] + d[2]*d[2]);
            if (l > 0)
            {
                h[a] = std::min(h[a], l);
                h[b] = std::min(h[b], l);
            }
        }
    }
    for (double& hi : h)
    {
        if (hi == none)
        {
            hi = 0;
        }
    }
    return h;
}


std::vector<int> rbfq::BoundaryCentres::bodies() const
{
    std::vector<int> b(sources_.size());
    for (std::size_t k = 0; k < sources_.size(); ++k)
    {
        b[k] = sources_[k].moving;
    }
    return b;
}


void rbfq::BoundaryCentres::motions
(
    const std::vector<PointArray>& surfaceDisplacements,
    const std::vector<std::vector<RigidMotion>>& surfaceMotions,
    PointArray& displacements,
    std::vector<RigidMotion>& rigidMotions
) const
{
    const int n = size();
    displacements.resize(n, 3);
    rigidMotions.resize(n);
    for (int c = 0; c < n; ++c)
    {
        const Source& src = sources_[c];
        if (src.moving < 0)
        {
            displacements.row(c).setZero();
            rigidMotions[c] = RigidMotion::identity();
            continue;
        }
        if
        (
            src.moving >= static_cast<int>(surfaceDisplacements.size())
         || src.moving >= static_cast<int>(surfaceMotions.size())
         || src.point >= surfaceDisplacements[src.moving].rows()
         || src.point >= static_cast<int>(surfaceMotions[src.moving].size())
        )
        {
            throw Error
            (
                "BoundaryCentres: the moving surfaces' motions do not fit"
                " the surfaces the centres were collected from"
            );
        }
        displacements.row(c) = surfaceDisplacements[src.moving].row(src.point);
        RigidMotion rm = surfaceMotions[src.moving][src.point];
        if (src.mirror)
        {
            const Vec3 d(displacements.row(c).transpose());
            displacements.row(c) = mirror_.displacement(d).transpose();
            rm = mirror_.motion(rm);
        }
        // In 2D the centre sits in the plane: its motion is moved there
        // too, so that it applies to projected points
        rigidMotions[c] = plane_.motion(rm, sourcePoints_.row(c).transpose());
    }
}

// ************************************************************************* //
