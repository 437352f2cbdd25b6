/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "SlidingProjection.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr double rbfq::SlidingProjection::independence;


// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

//- a . b summed x, y, z (as OpenFOAM's vector & vector)
double dot(const rbfq::Vec3& a, const rbfq::Vec3& b)
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Eigen::Matrix3d rbfq::SlidingProjection::fromNormals
(
    const std::vector<Vec3>& normals
)
{
    // Independent normals (Gram-Schmidt)
    std::vector<Vec3> basis;
    for (const Vec3& n : normals)
    {
        Vec3 r(n);
        for (const Vec3& b : basis)
        {
            const double s = dot(r, b);
            for (int k = 0; k < 3; ++k)
            {
                r[k] -= s*b[k];
            }
        }
        const double l = std::sqrt(dot(r, r));
        if (l > independence)
        {
            basis.push_back(Vec3(r[0]/l, r[1]/l, r[2]/l));
        }
    }

    Eigen::Matrix3d P(Eigen::Matrix3d::Identity());
    for (const Vec3& b : basis)
    {
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
            {
                P(i, j) -= b[i]*b[j];
            }
        }
    }
    return P;
}

// ************************************************************************* //
