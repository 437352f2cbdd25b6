/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "ShapeOptimiser.H"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace
{

//- The cofactor matrix of S: d det(S) / dS
Eigen::Matrix3d cofactor(const Eigen::Matrix3d& S)
{
    Eigen::Matrix3d C;
    C.col(0) = S.col(1).cross(S.col(2));
    C.col(1) = S.col(2).cross(S.col(0));
    C.col(2) = S.col(0).cross(S.col(1));
    return C;
}

} // End anonymous namespace


rbfq::ShapeOptimiser::ShapeOptimiser
(
    const PointArray& referenceNodes,
    const std::vector<std::vector<int>>& vertices,
    const std::vector<Tet>& tets
)
:
    vertices_(vertices)
{
    for (const std::vector<int>& v : vertices_)
    {
        if (v.empty())
        {
            throw Error("ShapeOptimiser: a vertex without nodes");
        }
        for (const int n : v)
        {
            if (n < 0 || n >= referenceNodes.rows())
            {
                throw Error("ShapeOptimiser: a vertex's node out of range");
            }
        }
    }

    const PointArray ref = vertexPositions(referenceNodes);
    double lengthSum = 0;
    for (const Tet& t : tets)
    {
        for (const int v : t)
        {
            if (v < 0 || v >= static_cast<int>(vertices_.size()))
            {
                throw Error("ShapeOptimiser: a tetrahedron's vertex out of range");
            }
        }
        Eigen::Matrix3d E0;
        for (int i = 0; i < 3; ++i)
        {
            E0.col(i) = (ref.row(t[i + 1]) - ref.row(t[0])).transpose();
        }
        if (flat(E0))
        {
            continue;
        }
        tets_.push_back(t);
        referenceInverse_.push_back(E0.inverse());
        lengthSum += std::cbrt(std::abs(E0.determinant()));
    }
    if (!tets_.empty())
    {
        length_ = lengthSum/tets_.size();
    }
}


rbfq::PointArray rbfq::ShapeOptimiser::vertexPositions
(
    const PointArray& nodes
) const
{
    PointArray verts(vertices_.size(), 3);
    for (std::size_t v = 0; v < vertices_.size(); ++v)
    {
        Vec3 sum = Vec3::Zero();
        for (const int n : vertices_[v])
        {
            sum += nodes.row(n).transpose();
        }
        verts.row(v) = (sum/double(vertices_[v].size())).transpose();
    }
    return verts;
}


Eigen::Matrix3d rbfq::ShapeOptimiser::shapeMap
(
    const PointArray& verts,
    const int t
) const
{
    const Tet& tet = tets_[t];
    Eigen::Matrix3d E;
    for (int i = 0; i < 3; ++i)
    {
        E.col(i) = (verts.row(tet[i + 1]) - verts.row(tet[0])).transpose();
    }
    return E*referenceInverse_[t];
}


bool rbfq::ShapeOptimiser::flat(const Eigen::Matrix3d& E0)
{
    const double longest2 = std::max
    (
        E0.col(0).squaredNorm(),
        std::max(E0.col(1).squaredNorm(), E0.col(2).squaredNorm())
    );
    const double det = E0.determinant();
    return !(det*det > 1e-24*longest2*longest2*longest2);
}


double rbfq::ShapeOptimiser::qualityCubed(const Eigen::Matrix3d& S)
{
    const double fro = S.squaredNorm();
    if (!(fro > 0))
    {
        return 0;
    }
    // (3 sign(sigma) |sigma|^(2/3) / fro times the size)^3
    const double sigma = S.determinant();
    const double size = sigma > 0 ? std::min(sigma, 1/sigma) : 1;
    return 27*(sigma < 0 ? -1 : 1)*sigma*sigma*size*size*size/(fro*fro*fro);
}


double rbfq::ShapeOptimiser::quality(const Eigen::Matrix3d& S)
{
    return std::cbrt(qualityCubed(S));
}


double rbfq::ShapeOptimiser::minQuality(const PointArray& nodes) const
{
    const PointArray verts = vertexPositions(nodes);
    double q = std::numeric_limits<double>::max();
    for (int t = 0; t < nTets(); ++t)
    {
        q = std::min(q, quality(shapeMap(verts, t)));
    }
    return q;
}


double rbfq::ShapeOptimiser::objective
(
    const PointArray& nodes,
    const double delta,
    PointArray* grad
) const
{
    const PointArray verts = vertexPositions(nodes);
    PointArray vertGrad;
    if (grad)
    {
        vertGrad.setZero(verts.rows(), 3);
    }

    double sum = 0;
    for (int t = 0; t < nTets(); ++t)
    {
        const Eigen::Matrix3d S = shapeMap(verts, t);
        const double sigma = S.determinant();
        const double fro = S.squaredNorm();
        const double r = std::sqrt(sigma*sigma + 4*delta*delta);
        const double h = 0.5*(sigma + r);
        const double c = std::cbrt(h);
        const double shape = fro/(3*c*c);
        const double size = 0.5*(sigma + 1/h);
        const double eta = shape*size;
        sum += eta*eta;

        if (grad)
        {
            // d(eta^2)/dS = 2 eta (size d shape/dS + shape d size/dS),
            // d shape/dS = 2 S/(3 h^(2/3)) - (2/3) (shape/h) (dh/dsigma) cof S,
            // d size/dS = (1 - (dh/dsigma)/h^2)/2 cof S, dh/dsigma = h/r
            const Eigen::Matrix3d dS = 2*eta*
            (
                size*(2.0/(3*c*c))*S
              + (
                    -size*(2.0/3.0)*(shape/r)
                  + shape*0.5*(1 - 1/(h*r))
                )*cofactor(S)
            );
            const Eigen::Matrix3d dE = dS*referenceInverse_[t].transpose();
            const Tet& tet = tets_[t];
            for (int i = 0; i < 3; ++i)
            {
                vertGrad.row(tet[i + 1]) += dE.col(i).transpose();
                vertGrad.row(tet[0]) -= dE.col(i).transpose();
            }
        }
    }

    if (grad)
    {
        grad->setZero(nodes.rows(), 3);
        for (std::size_t v = 0; v < vertices_.size(); ++v)
        {
            const double share = 1.0/double(vertices_[v].size());
            for (const int n : vertices_[v])
            {
                grad->row(n) += share*vertGrad.row(v);
            }
        }
    }
    return sum;
}


int rbfq::ShapeOptimiser::minimise
(
    PointArray& nodes,
    const std::vector<int>& variableOfNode,
    const std::vector<Eigen::Matrix3d>& projection,
    const double delta,
    const Settings& settings,
    const int maxIterations,
    bool& converged
) const
{
    converged = false;
    const int nVar = static_cast<int>(projection.size());
    const int nNodes = static_cast<int>(nodes.rows());
    const PointArray start(nodes);

    const auto place = [&](const Eigen::VectorXd& z, PointArray& x)
    {
        x = start;
        for (int n = 0; n < nNodes; ++n)
        {
            const int v = variableOfNode[n];
            if (v >= 0)
            {
                x.row(n) += (projection[v]*z.segment<3>(3*v)).transpose();
            }
        }
    };
    PointArray x(start), nodeGrad;
    const auto evaluate = [&](const Eigen::VectorXd& z, Eigen::VectorXd& g)
    {
        place(z, x);
        const double f = objective(x, delta, &nodeGrad);
        g.setZero(3*nVar);
        for (int n = 0; n < nNodes; ++n)
        {
            const int v = variableOfNode[n];
            if (v >= 0)
            {
                g.segment<3>(3*v) +=
                    projection[v].transpose()*nodeGrad.row(n).transpose();
            }
        }
        return f;
    };

    Eigen::VectorXd z = Eigen::VectorXd::Zero(3*nVar), g, zNew, gNew;
    double f = evaluate(z, g);
    const double g0 = g.lpNorm<Eigen::Infinity>();
    // Already at the optimum (to round-off: the reference shape itself,
    // moved rigidly) or nothing to move
    if (!(g0*length_ > 1e-10) || !std::isfinite(f))
    {
        converged = true;
        return 0;
    }

    std::deque<Eigen::VectorXd> S, Y;
    std::deque<double> rho;
    int it = 0;
    for (; it < maxIterations; ++it)
    {
        if (g.lpNorm<Eigen::Infinity>() <= settings.gradientTolerance*g0)
        {
            converged = true;
            break;
        }

        // Two-loop recursion
        Eigen::VectorXd d = -g;
        if (S.empty())
        {
            d *= 0.1*length_/g.lpNorm<Eigen::Infinity>();
        }
        else
        {
            std::vector<double> a(S.size());
            for (int k = int(S.size()) - 1; k >= 0; --k)
            {
                a[k] = rho[k]*S[k].dot(d);
                d -= a[k]*Y[k];
            }
            d *= S.back().dot(Y.back())/Y.back().squaredNorm();
            for (std::size_t k = 0; k < S.size(); ++k)
            {
                const double b = rho[k]*Y[k].dot(d);
                d += (a[k] - b)*S[k];
            }
        }
        double slope = g.dot(d);
        if (!(slope < 0))
        {
            S.clear(); Y.clear(); rho.clear();
            d = -g*(0.1*length_/g.lpNorm<Eigen::Infinity>());
            slope = g.dot(d);
        }

        // Backtracking line search (Armijo)
        double alpha = 1, fNew = 0;
        bool accepted = false;
        for (int k = 0; k < 40; ++k, alpha *= 0.5)
        {
            zNew = z + alpha*d;
            fNew = evaluate(zNew, gNew);
            if (std::isfinite(fNew) && fNew <= f + 1e-4*alpha*slope)
            {
                accepted = true;
                break;
            }
        }
        if (!accepted)
        {
            break;
        }

        Eigen::VectorXd s = zNew - z, y = gNew - g;
        const double sy = s.dot(y);
        if (sy > 1e-12*s.norm()*y.norm())
        {
            S.push_back(s); Y.push_back(y); rho.push_back(1/sy);
            if (int(S.size()) > settings.memory)
            {
                S.pop_front(); Y.pop_front(); rho.pop_front();
            }
        }
        const bool stalled = f - fNew <= 1e-15*std::abs(f);
        z = zNew; g = gNew; f = fNew;
        if (stalled)
        {
            ++it;
            break;
        }
    }

    place(z, nodes);
    return it;
}


rbfq::ShapeOptimiser::Result rbfq::ShapeOptimiser::optimise
(
    PointArray& nodes,
    const std::vector<int>& variableOfNode,
    const std::vector<Eigen::Matrix3d>& projection,
    const Settings& settings
) const
{
    if (variableOfNode.size() != std::size_t(nodes.rows()))
    {
        throw Error("ShapeOptimiser: one variable per node expected");
    }
    for (const int v : variableOfNode)
    {
        if (v >= static_cast<int>(projection.size()))
        {
            throw Error("ShapeOptimiser: a node's variable out of range");
        }
    }

    Result result;
    result.minQualityBefore = minQuality(nodes);
    const PointArray start(nodes);

    // delta from the smallest volume ratio: small for valid tetrahedra,
    // growing with the worst inverted one
    const auto smallestVolumeRatio = [&](const PointArray& x)
    {
        const PointArray verts = vertexPositions(x);
        double sigmaMin = std::numeric_limits<double>::max();
        for (int t = 0; t < nTets(); ++t)
        {
            sigmaMin = std::min(sigmaMin, shapeMap(verts, t).determinant());
        }
        return sigmaMin;
    };
    const auto deltaFor = [](const double sigmaMin)
    {
        return sigmaMin > 1e-3
            ? 1e-3
            : std::sqrt(1e-6 + 0.04*sigmaMin*sigmaMin);
    };

    // Passes until converged or out of iterations.  A pass that started
    // with inverted tetrahedra is followed by another, with delta from its
    // result: its large delta (and the large gradient of the inverted
    // tetrahedra it converged against) end it once they are untangled.  A
    // pass that stalls (a line search without decrease) is restarted too,
    // with a fresh L-BFGS memory
    for (int pass = 0; pass < 8; ++pass)
    {
        const double sigmaMin = smallestVolumeRatio(nodes);
        bool converged = false;
        const int it = minimise
        (
            nodes, variableOfNode, projection, deltaFor(sigmaMin), settings,
            settings.maxIterations - result.iterations, converged
        );
        result.iterations += it;
        if
        (
            (converged && sigmaMin > 0) || it == 0
         || result.iterations >= settings.maxIterations
        )
        {
            break;
        }
    }
    result.minQualityAfter = minQuality(nodes);

    // The sum can buy a better average with a worse worst tetrahedron:
    // never leave the worst one worse than it started
    result.applied = result.minQualityAfter >= result.minQualityBefore;
    if (!result.applied)
    {
        nodes = start;
    }
    return result;
}


// ************************************************************************* //
