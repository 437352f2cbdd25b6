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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::RotationTaper::RotationTaper
(
    const PointArray& centres,
    const std::vector<int>& bodies,
    double length
)
:
    length_(length > 0 ? length : 0),
    near_(centres.rows())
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
        for (const std::pair<int, double>& other : near_[j])
        {
            const double x = other.second/length_;
            const double s = x*x*(3 - 2*x);
            const double m =
                std::min((omega[j] - omega[other.first]).norm()/fullMismatch, 1.0);
            alpha[j] = std::min(alpha[j], 1 - (1 - s)*m);
        }
    }
}

// ************************************************************************* //
