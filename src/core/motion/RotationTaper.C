/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "RotationTaper.H"
#include "BodySearch.H"
#include "PointSearch.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const double rbfq::RotationTaper::fullMismatch = M_PI/180.0;

const int rbfq::RotationTaper::maxProbes = 256;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RotationTaper::RotationTaper
(
    const PointArray& centres,
    const std::vector<int>& bodies,
    double length
)
:
    length_(length > 0 ? length : 0),
    near_(centres.rows()),
    own_(centres.rows())
{
    const int n = static_cast<int>(centres.rows());
    if (!bodies.empty() && static_cast<int>(bodies.size()) != n)
    {
        throw std::invalid_argument
        (
            "RotationTaper: one body label per centre expected"
        );
    }
    if (length_ == 0 || n == 0)
    {
        return;
    }

    if (bodies.empty())
    {
        // Each centre its own body: every other centre within the length
        PointSearch tree(centres);
        std::vector<PointSearch::Hit> hits;
        for (int j = 0; j < n; ++j)
        {
            tree.withinRadius(centres.row(j).transpose(), length_, hits);
            for (const PointSearch::Hit& h : hits)
            {
                if (h.first != j)
                {
                    near_[j].push_back(h);
                }
            }
        }
        return;
    }

    // The closest centre of each other body within the length
    const BodySearch search(centres, bodies);
    for (int j = 0; j < n; ++j)
    {
        search.nearestOfOthers
        (
            centres.row(j).transpose(), bodies[j], near_[j], length_
        );
    }

    // Probes of each body (every k-th of its centres, in index order: the
    // same on every processor), and those within the length of each centre
    // of that body
    std::vector<int> labels(bodies);
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    for (const int b : labels)
    {
        std::vector<int> members;
        for (int j = 0; j < n; ++j)
        {
            if (bodies[j] == b)
            {
                members.push_back(j);
            }
        }
        const std::size_t stride =
            (members.size() + maxProbes - 1)/maxProbes;
        std::vector<int> probes;
        for (std::size_t k = 0; k < members.size(); k += stride)
        {
            probes.push_back(members[k]);
        }
        PointArray at(probes.size(), 3);
        for (std::size_t k = 0; k < probes.size(); ++k)
        {
            at.row(k) = centres.row(probes[k]);
        }
        const PointSearch tree(at);
        std::vector<PointSearch::Hit> hits;
        for (const int j : members)
        {
            tree.withinRadius(centres.row(j).transpose(), length_, hits);
            for (const PointSearch::Hit& h : hits)
            {
                if (probes[h.first] != j)
                {
                    own_[j].emplace_back(probes[h.first], h.second);
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::RotationTaper::shares
(
    const std::vector<Vec3>& omega,
    std::vector<double>& alpha
) const
{
    if (omega.size() != near_.size())
    {
        throw std::invalid_argument
        (
            "RotationTaper::shares: one rotation vector per centre expected"
        );
    }
    alpha.assign(omega.size(), 1.0);
    for (std::size_t j = 0; j < near_.size(); ++j)
    {
        // Other bodies, then the probes of its own body (deformation)
        for (const auto* list : {&near_[j], &own_[j]})
        {
            for (const std::pair<int, double>& other : *list)
            {
                const double x = other.second/length_;
                const double s = x*x*(3 - 2*x);
                const double m = std::min
                (
                    (omega[j] - omega[other.first]).norm()/fullMismatch, 1.0
                );
                alpha[j] = std::min(alpha[j], 1 - (1 - s)*m);
            }
        }
    }
}

// ************************************************************************* //
