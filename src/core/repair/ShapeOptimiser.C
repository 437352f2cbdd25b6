/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "ShapeOptimiser.H"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

namespace
{

// OpenFOAM's (double precision) VSMALL and ROOTVSMALL, as its geometry
// functions use them
constexpr double vSmall = 1e-300;
constexpr double rootVSmall = 1e-150;

constexpr double great = std::numeric_limits<double>::max();

//- Escobar's regularised value h(q) = (q + sqrt(q^2 + 4 delta^2))/2,
//  without the cancellation for negative q; R = sqrt(q^2 + 4 delta^2)
inline double regularised(const double q, const double delta, double& R)
{
    R = std::sqrt(q*q + 4*delta*delta);
    return q >= 0 ? 0.5*(q + R) : 2*delta*delta/(R - q);
}

inline double regularised(const double q, const double delta)
{
    double R;
    return regularised(q, delta, R);
}

//- delta from the smallest quality: small while nothing is inverted,
//  growing with the worst inverted pyramid
inline double deltaFor(const double qMin)
{
    return qMin > 1e-3 ? 1e-3 : std::sqrt(1e-6 + 0.04*qMin*qMin);
}

inline rbfq::Vec3 row(const rbfq::PointArray& x, const int i)
{
    return x.row(i).transpose();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::ShapeOptimiser::ShapeOptimiser
(
    const PointArray& referenceNodes,
    const std::vector<Face>& faces,
    const std::vector<Cell>& cells
)
:
    faces_(faces),
    cells_(cells)
{
    const int nNodes = static_cast<int>(referenceNodes.rows());
    for (const Face& f : faces_)
    {
        if (f.size() < 3)
        {
            throw Error("ShapeOptimiser: a face of fewer than 3 nodes");
        }
        for (const int n : f)
        {
            if (n < 0 || n >= nNodes)
            {
                throw Error("ShapeOptimiser: a face's node out of range");
            }
        }
    }
    nodeCells_.assign(nNodes, std::vector<int>());
    cellNodes_.resize(cells_.size());
    firstPyramid_.resize(cells_.size());
    int nSlots = 0;
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        if (cells_[c].empty())
        {
            throw Error("ShapeOptimiser: a cell without faces");
        }
        std::vector<int>& cn = cellNodes_[c];
        for (const CellFace& cf : cells_[c])
        {
            if (cf.face < 0 || cf.face >= static_cast<int>(faces_.size()))
            {
                throw Error("ShapeOptimiser: a cell's face out of range");
            }
            if (cf.sign != 1 && cf.sign != -1)
            {
                throw Error("ShapeOptimiser: a cell's face sign not +1 or -1");
            }
            cn.insert(cn.end(), faces_[cf.face].begin(), faces_[cf.face].end());
        }
        std::sort(cn.begin(), cn.end());
        cn.erase(std::unique(cn.begin(), cn.end()), cn.end());
        for (const int n : cn)
        {
            nodeCells_[n].push_back(static_cast<int>(c));
        }
        firstPyramid_[c] = nSlots;
        nSlots += static_cast<int>(cells_[c].size());
    }

    // The reference pyramids: those not positive (to round-off) have no
    // reference shape and are left out
    const Geometry g0 = geometry(referenceNodes);
    volume0_.assign(nSlots, 0);
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        for (std::size_t i = 0; i < cells_[c].size(); ++i)
        {
            const int k = firstPyramid_[c] + static_cast<int>(i);
            const double a = g0.faceAreas.row(cells_[c][i].face).norm();
            if (g0.pyramidVolumes[k] > 1e-12*a*std::sqrt(a))
            {
                volume0_[k] = g0.pyramidVolumes[k];
                ++nKept_;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::ShapeOptimiser::faceGeometry
(
    const PointArray& nodes,
    const Face& f,
    Vec3& centre,
    Vec3& area
)
{
    // primitiveMesh::makeFaceCentresAndAreas
    const std::size_t n = f.size();
    if (n == 3)
    {
        const Vec3 a = row(nodes, f[0]), b = row(nodes, f[1]), c = row(nodes, f[2]);
        centre = (1.0/3.0)*(a + b + c);
        area = 0.5*(b - a).cross(c - a);
        return;
    }
    Vec3 mean = row(nodes, f[0]);
    for (std::size_t i = 1; i < n; ++i)
    {
        mean += row(nodes, f[i]);
    }
    mean /= double(n);
    Vec3 sumN = Vec3::Zero(), sumAc = Vec3::Zero();
    double sumA = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3 p = row(nodes, f[i]);
        const Vec3 q = row(nodes, f[i + 1 == n ? 0 : i + 1]);
        const Vec3 c = p + q + mean;
        const Vec3 t = (q - p).cross(mean - p);
        const double a = t.norm();
        sumN += t;
        sumA += a;
        sumAc += a*c;
    }
    if (sumA < rootVSmall)
    {
        centre = mean;
        area = Vec3::Zero();
    }
    else
    {
        centre = (1.0/3.0)*sumAc/sumA;
        area = 0.5*sumN;
    }
}


double rbfq::ShapeOptimiser::typicalEdge
(
    const PointArray& nodes,
    const std::vector<int>& faces
) const
{
    // The mean of the faces' shortest edges: the cells' size across their
    // thinnest direction (a 2D case's side faces are long in the third)
    double sum = 0;
    const std::size_t n = faces.empty() ? faces_.size() : faces.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Face& f = faces_[faces.empty() ? i : faces[i]];
        double shortest = great;
        for (std::size_t j = 0; j < f.size(); ++j)
        {
            shortest = std::min
            (
                shortest,
                (row(nodes, f[j]) - row(nodes, f[(j + 1) % f.size()])).norm()
            );
        }
        sum += shortest;
    }
    return n > 0 && sum > 0 ? sum/n : 1;
}


void rbfq::ShapeOptimiser::geometryOf
(
    const PointArray& nodes,
    const std::vector<int>* cells,
    Geometry& g
) const
{
    const std::size_t nCells = cells ? cells->size() : cells_.size();
    const auto cellAt = [&](const std::size_t i)
    {
        return cells ? (*cells)[i] : static_cast<int>(i);
    };
    if (g.faceCentres.rows() != Eigen::Index(faces_.size()))
    {
        g.faceCentres.setZero(faces_.size(), 3);
        g.faceAreas.setZero(faces_.size(), 3);
        g.cellCentres.setZero(cells_.size(), 3);
        g.pyramidVolumes.assign
        (
            cells_.empty() ? 0 : firstPyramid_.back() + cells_.back().size(), 0
        );
    }
    const auto setFace = [&](const int f)
    {
        Vec3 c, a;
        faceGeometry(nodes, faces_[f], c, a);
        g.faceCentres.row(f) = c.transpose();
        g.faceAreas.row(f) = a.transpose();
    };
    if (cells)
    {
        for (const int f : facesOf(*cells))
        {
            setFace(f);
        }
    }
    else
    {
        for (std::size_t f = 0; f < faces_.size(); ++f)
        {
            setFace(static_cast<int>(f));
        }
    }

    // primitiveMesh::makeCellCentresAndVols, the face normals turned out of
    // the cell; then checkFacePyramids' pyramid of each face and the centre
    for (std::size_t ci = 0; ci < nCells; ++ci)
    {
        const int c = cellAt(ci);
        const Cell& cell = cells_[c];
        Vec3 cEst = Vec3::Zero();
        for (const CellFace& cf : cell)
        {
            cEst += row(g.faceCentres, cf.face);
        }
        cEst /= double(cell.size());
        Vec3 sumVc = Vec3::Zero();
        double sumV = 0;
        for (const CellFace& cf : cell)
        {
            const Vec3 fc = row(g.faceCentres, cf.face);
            const double v = cf.sign*row(g.faceAreas, cf.face).dot(fc - cEst);
            sumVc += v*((3.0/4.0)*fc + (1.0/4.0)*cEst);
            sumV += v;
        }
        const Vec3 cc = std::abs(sumV) > vSmall ? Vec3(sumVc/sumV) : cEst;
        g.cellCentres.row(c) = cc.transpose();
        for (std::size_t i = 0; i < cell.size(); ++i)
        {
            const CellFace& cf = cell[i];
            g.pyramidVolumes[firstPyramid_[c] + i] =
                (1.0/3.0)*cf.sign
               *row(g.faceAreas, cf.face).dot(row(g.faceCentres, cf.face) - cc);
        }
    }
}


rbfq::ShapeOptimiser::Geometry rbfq::ShapeOptimiser::geometry
(
    const PointArray& nodes
) const
{
    Geometry g;
    geometryOf(nodes, nullptr, g);
    return g;
}


std::vector<double> rbfq::ShapeOptimiser::qualities
(
    const PointArray& nodes
) const
{
    const Geometry g = geometry(nodes);
    std::vector<double> q;
    q.reserve(nKept_);
    for (std::size_t k = 0; k < volume0_.size(); ++k)
    {
        if (volume0_[k] > 0)
        {
            q.push_back(g.pyramidVolumes[k]/volume0_[k]);
        }
    }
    return q;
}


void rbfq::ShapeOptimiser::cellQualities
(
    const PointArray& nodes,
    const std::vector<int>* cells,
    std::vector<double>& q
) const
{
    Geometry g;
    geometryOf(nodes, cells, g);
    q.resize(cells_.size(), great);
    const std::size_t nCells = cells ? cells->size() : cells_.size();
    for (std::size_t ci = 0; ci < nCells; ++ci)
    {
        const int c = cells ? (*cells)[ci] : static_cast<int>(ci);
        q[c] = great;
        for (std::size_t i = 0; i < cells_[c].size(); ++i)
        {
            const int k = firstPyramid_[c] + static_cast<int>(i);
            if (volume0_[k] > 0)
            {
                q[c] = std::min(q[c], g.pyramidVolumes[k]/volume0_[k]);
            }
        }
    }
}


double rbfq::ShapeOptimiser::minQuality(const PointArray& nodes) const
{
    std::vector<double> q;
    cellQualities(nodes, nullptr, q);
    double m = great;
    for (const double v : q)
    {
        m = std::min(m, v);
    }
    return m;
}


std::vector<int> rbfq::ShapeOptimiser::facesOf
(
    const std::vector<int>& cells
) const
{
    std::vector<int> f;
    for (const int c : cells)
    {
        for (const CellFace& cf : cells_[c])
        {
            f.push_back(cf.face);
        }
    }
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    return f;
}


void rbfq::ShapeOptimiser::weights
(
    const PointArray& nodes,
    const std::vector<int>& cells,
    const std::vector<int>& faces,
    Weights& w
) const
{
    w.face.resize(faces_.size());
    w.cellNodes.resize(cells_.size());
    w.cell.resize(cells_.size());

    // The face centre (1/3) sum_i a_i (x_i + x_(i+1) + m)/sum a_i with the
    // triangles' areas a_i frozen: node j's weight is
    // (a_(j-1) + a_j)/(3 sum a) + 1/(3 n)
    std::vector<Vec3> fc(faces_.size()), fa(faces_.size());
    for (const int f : faces)
    {
        const Face& face = faces_[f];
        const std::size_t n = face.size();
        std::vector<double>& wf = w.face[f];
        wf.assign(n, 1.0/double(n));
        faceGeometry(nodes, face, fc[f], fa[f]);
        if (n == 3)
        {
            continue;
        }
        Vec3 mean = Vec3::Zero();
        for (const int p : face)
        {
            mean += row(nodes, p);
        }
        mean /= double(n);
        std::vector<double> a(n);
        double sumA = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec3 p = row(nodes, face[i]);
            const Vec3 q = row(nodes, face[i + 1 == n ? 0 : i + 1]);
            a[i] = (q - p).cross(mean - p).norm();
            sumA += a[i];
        }
        if (sumA < rootVSmall)
        {
            continue;
        }
        for (std::size_t j = 0; j < n; ++j)
        {
            wf[j] = (a[j == 0 ? n - 1 : j - 1] + a[j])/(3*sumA) + 1.0/(3*n);
        }
    }

    // The cell centre sum_f v_f (3/4 C_f + 1/4 cEst)/sum v, cEst the mean of
    // the face centres, with the pyramid volumes v_f frozen: face f's weight
    // is 3/4 v_f/sum v + 1/(4 nf), spread over its nodes by theirs
    std::vector<std::pair<int, double>> terms;
    for (const int c : cells)
    {
        const Cell& cell = cells_[c];
        const double nf = double(cell.size());
        Vec3 cEst = Vec3::Zero();
        for (const CellFace& cf : cell)
        {
            cEst += fc[cf.face];
        }
        cEst /= nf;
        std::vector<double> v(cell.size());
        double sumV = 0;
        for (std::size_t i = 0; i < cell.size(); ++i)
        {
            v[i] = cell[i].sign*fa[cell[i].face].dot(fc[cell[i].face] - cEst);
            sumV += v[i];
        }
        const bool weighted = std::abs(sumV) > vSmall;
        terms.clear();
        for (std::size_t i = 0; i < cell.size(); ++i)
        {
            const double beta =
                weighted ? 0.75*v[i]/sumV + 0.25/nf : 1/nf;
            const Face& face = faces_[cell[i].face];
            for (std::size_t j = 0; j < face.size(); ++j)
            {
                terms.emplace_back(face[j], beta*w.face[cell[i].face][j]);
            }
        }
        std::stable_sort
        (
            terms.begin(), terms.end(),
            [](const std::pair<int, double>& x, const std::pair<int, double>& y)
            {
                return x.first < y.first;
            }
        );
        std::vector<int>& cn = w.cellNodes[c];
        std::vector<double>& wc = w.cell[c];
        cn.clear();
        wc.clear();
        for (const auto& t : terms)
        {
            if (cn.empty() || cn.back() != t.first)
            {
                cn.push_back(t.first);
                wc.push_back(t.second);
            }
            else
            {
                wc.back() += t.second;
            }
        }
    }
}


double rbfq::ShapeOptimiser::objectiveWith
(
    const PointArray& nodes,
    const std::vector<int>& cells,
    const std::vector<int>& faces,
    const Weights& w,
    const double delta,
    const double power,
    PointArray* grad,
    Workspace& ws
) const
{
    // Scratch indexed by face (only the listed faces' entries are used)
    ws.fc.resize(faces_.size());
    ws.N.resize(faces_.size());
    ws.cc.resize(cells.size());
    ws.ell.clear();
    ws.dEll.clear();

    // The faces' centres (frozen weights) and vector areas
    // N = (1/2) sum_i (x_i - x_0) x (x_(i+1) - x_0)
    for (const int f : faces)
    {
        const Face& face = faces_[f];
        Vec3 c = Vec3::Zero();
        for (std::size_t j = 0; j < face.size(); ++j)
        {
            c += w.face[f][j]*row(nodes, face[j]);
        }
        ws.fc[f] = c;
        const Vec3 o = row(nodes, face[0]);
        Vec3 n = Vec3::Zero();
        for (std::size_t j = 1; j + 1 < face.size(); ++j)
        {
            n += (row(nodes, face[j]) - o).cross(row(nodes, face[j + 1]) - o);
        }
        ws.N[f] = 0.5*n;
    }

    // The pyramids: h(q) and the derivative of -log h in q
    double hMin = great;
    for (std::size_t ci = 0; ci < cells.size(); ++ci)
    {
        const int c = cells[ci];
        Vec3 x = Vec3::Zero();
        for (std::size_t j = 0; j < w.cellNodes[c].size(); ++j)
        {
            x += w.cell[c][j]*row(nodes, w.cellNodes[c][j]);
        }
        ws.cc[ci] = x;
    }
    forKeptPyramids
    (
        cells,
        [&](const std::size_t ci, const CellFace& cf, const double v0)
        {
            const double V =
                (1.0/3.0)*cf.sign*ws.N[cf.face].dot(ws.fc[cf.face] - ws.cc[ci]);
            double R;
            const double h = regularised(V/v0, delta, R);
            ws.ell.push_back(h);
            ws.dEll.push_back(-1/R);
            hMin = std::min(hMin, h);
        }
    );

    // The gradient's rows: all of them the first time, then those of the
    // listed faces' nodes (the only ones it has)
    if (grad)
    {
        if (grad->rows() != nodes.rows() || grad->cols() != 3)
        {
            grad->setZero(nodes.rows(), 3);
        }
        else
        {
            for (const int f : faces)
            {
                for (const int n : faces_[f])
                {
                    grad->row(n).setZero();
                }
            }
        }
    }
    if (ws.ell.empty())
    {
        return 0;
    }

    // exp(p (-log h + log hMin)) = (hMin/h)^p, by squaring for an integer
    // p (the default, 8: three products)
    const int intPower = static_cast<int>(power);
    const bool integral = intPower == power && intPower > 0 && intPower <= 64;
    double sum = 0;
    for (double& e : ws.ell)
    {
        const double r = hMin/e;
        if (integral)
        {
            double base = r, value = 1;
            for (int n = intPower; n > 0; n >>= 1, base *= base)
            {
                if (n & 1)
                {
                    value *= base;
                }
            }
            e = value;
        }
        else
        {
            e = std::pow(r, power);
        }
        sum += e;
    }
    const double F = -std::log(hMin) + std::log(sum)/power;
    if (!grad)
    {
        return F;
    }

    // dF/dq_k = omega_k dEll_k (omega: the softmax weights), dF/dV = that/V0;
    // V = (s/3) N.(C - c)
    ws.gFc.resize(faces_.size());
    ws.gN.resize(faces_.size());
    ws.gCc.assign(cells.size(), Vec3::Zero());
    for (const int f : faces)
    {
        ws.gFc[f].setZero();
        ws.gN[f].setZero();
    }
    std::size_t p = 0;
    forKeptPyramids
    (
        cells,
        [&](const std::size_t ci, const CellFace& cf, const double v0)
        {
            const double dV = (ws.ell[p]/sum)*ws.dEll[p]/v0*cf.sign/3.0;
            ws.gFc[cf.face] += dV*ws.N[cf.face];
            ws.gCc[ci] -= dV*ws.N[cf.face];
            ws.gN[cf.face] += dV*(ws.fc[cf.face] - ws.cc[ci]);
            ++p;
        }
    );
    for (const int f : faces)
    {
        const Face& face = faces_[f];
        const std::size_t n = face.size();
        for (std::size_t j = 0; j < n; ++j)
        {
            // d(g.N)/dx_j = (1/2) g x (x_(j-1) - x_(j+1))
            const Vec3 prev = row(nodes, face[j == 0 ? n - 1 : j - 1]);
            const Vec3 next = row(nodes, face[j + 1 == n ? 0 : j + 1]);
            grad->row(face[j]) +=
            (
                w.face[f][j]*ws.gFc[f] + 0.5*ws.gN[f].cross(prev - next)
            ).transpose();
        }
    }
    for (std::size_t ci = 0; ci < cells.size(); ++ci)
    {
        const int c = cells[ci];
        for (std::size_t j = 0; j < w.cellNodes[c].size(); ++j)
        {
            grad->row(w.cellNodes[c][j]) +=
                (w.cell[c][j]*ws.gCc[ci]).transpose();
        }
    }
    return F;
}


double rbfq::ShapeOptimiser::objective
(
    const PointArray& nodes,
    const PointArray& weightsAt,
    const std::vector<int>& cells,
    const double delta,
    const double power,
    PointArray* grad
) const
{
    for (const int c : cells)
    {
        if (c < 0 || c >= static_cast<int>(cells_.size()))
        {
            throw Error("ShapeOptimiser: a cell out of range");
        }
    }
    const std::vector<int> faces(facesOf(cells));
    Weights w;
    weights(weightsAt, cells, faces, w);
    Workspace ws;
    if (grad)
    {
        grad->setZero(nodes.rows(), 3);
    }
    return objectiveWith(nodes, cells, faces, w, delta, power, grad, ws);
}


int rbfq::ShapeOptimiser::minimise
(
    PointArray& nodes,
    const std::vector<int>& variableOfNode,
    const std::vector<Eigen::Matrix3d>& projection,
    const std::vector<int>& activeVariables,
    const std::vector<int>& movingNodes,
    const std::vector<int>& cells,
    const std::vector<int>& faces,
    const Weights& w,
    const double delta,
    const Settings& settings,
    const int maxIterations,
    const double fStop,
    const double stepLength,
    int& evaluations
) const
{
    const int nVar = static_cast<int>(activeVariables.size());
    std::vector<int> slotOf(projection.size(), -1);
    for (int s = 0; s < nVar; ++s)
    {
        slotOf[activeVariables[s]] = s;
    }
    const PointArray start(nodes);
    PointArray x(start), nodeGrad;
    Workspace ws;

    const auto place = [&](const Eigen::VectorXd& z)
    {
        for (const int n : movingNodes)
        {
            const int v = variableOfNode[n];
            x.row(n) = start.row(n)
              + (projection[v]*z.segment<3>(3*slotOf[v])).transpose();
        }
    };
    const auto evaluate = [&](const Eigen::VectorXd& z, Eigen::VectorXd& g)
    {
        ++evaluations;
        place(z);
        const double f = objectiveWith
        (
            x, cells, faces, w, delta, settings.power, &nodeGrad, ws
        );
        g.setZero(3*nVar);
        for (const int n : movingNodes)
        {
            const int v = variableOfNode[n];
            g.segment<3>(3*slotOf[v]) +=
                projection[v].transpose()*nodeGrad.row(n).transpose();
        }
        return f;
    };

    Eigen::VectorXd z = Eigen::VectorXd::Zero(3*nVar), g, zNew, gNew;
    double f = evaluate(z, g);
    const double g0 = g.lpNorm<Eigen::Infinity>();
    if (!(g0*stepLength > 1e-14) || !std::isfinite(f))
    {
        nodes = start;
        return 0;
    }

    std::deque<Eigen::VectorXd> S, Y;
    std::deque<double> rho;
    int it = 0;
    for (; it < maxIterations; ++it)
    {
        // Converged, or F (at least -log of the smallest h) so low that
        // every pyramid of the pass has reached the target
        if
        (
            g.lpNorm<Eigen::Infinity>() <= settings.gradientTolerance*g0
         || f <= fStop
        )
        {
            break;
        }

        // Two-loop recursion
        Eigen::VectorXd d = -g;
        if (S.empty())
        {
            d *= stepLength/g.lpNorm<Eigen::Infinity>();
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
            d = -g*(stepLength/g.lpNorm<Eigen::Infinity>());
            slope = g.dot(d);
        }

        // Backtracking line search (Armijo)
        double alpha = 1, fNew = 0;
        bool accepted = false;
        for (int k = 0; k < 30; ++k, alpha *= 0.5)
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

        const Eigen::VectorXd s = zNew - z, y = gNew - g;
        const double sy = s.dot(y);
        if (sy > 1e-12*s.norm()*y.norm())
        {
            S.push_back(s); Y.push_back(y); rho.push_back(1/sy);
            if (int(S.size()) > settings.memory)
            {
                S.pop_front(); Y.pop_front(); rho.pop_front();
            }
        }
        const bool stalled = f - fNew <= 1e-12*std::max(1.0, std::abs(f));
        z = zNew; g = gNew; f = fNew;
        if (stalled)
        {
            ++it;
            break;
        }
    }

    place(z);
    nodes = x;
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
    if (variableOfNode.size() != nodeCells_.size())
    {
        throw Error("ShapeOptimiser: one variable per node expected");
    }
    if (nodes.rows() != static_cast<Eigen::Index>(nodeCells_.size()))
    {
        throw Error("ShapeOptimiser: one position per node expected");
    }
    std::vector<std::vector<int>> nodesOfVariable(projection.size());
    for (std::size_t n = 0; n < variableOfNode.size(); ++n)
    {
        const int v = variableOfNode[n];
        if (v >= static_cast<int>(projection.size()))
        {
            throw Error("ShapeOptimiser: a node's variable out of range");
        }
        if (v >= 0)
        {
            nodesOfVariable[v].push_back(static_cast<int>(n));
        }
    }

    Result result;
    std::vector<double> cq;
    cellQualities(nodes, nullptr, cq);
    double qMin = great;
    for (const double q : cq)
    {
        qMin = std::min(qMin, q);
    }
    result.minQualityBefore = qMin;
    result.minQualityAfter = qMin;

    PointArray x(nodes), best(nodes);
    double bestQ = qMin;
    int stale = 0;
    std::vector<char> marked(projection.size(), 0);

    // A pass may stop once F (at least -log of the smallest h) shows every
    // pyramid it evaluates above the target, with a margin
    const double fStop =
        settings.targetQuality > 0
      ? -std::log(1.05*settings.targetQuality)
      : -great;
    while
    (
        qMin < settings.targetQuality
     && result.iterations < settings.maxIterations
     && stale < 2
    )
    {
        // The cells of the worst pyramids, their free variables
        const double delta = deltaFor(qMin);
        const double hBand = settings.activeBand*regularised(qMin, delta);
        std::vector<int> active;
        std::fill(marked.begin(), marked.end(), 0);
        for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            if
            (
                !(cq[c] < settings.activeQuality)
             && !(cq[c] < great && regularised(cq[c], delta) <= hBand)
            )
            {
                continue;
            }
            for (const int n : cellNodes_[c])
            {
                const int v = variableOfNode[n];
                if (v >= 0 && !marked[v])
                {
                    marked[v] = 1;
                    active.push_back(v);
                }
            }
        }
        if (active.empty())
        {
            break;
        }
        std::sort(active.begin(), active.end());

        // The nodes they move, and the cells those touch
        std::vector<int> moving, cells;
        for (const int v : active)
        {
            moving.insert
            (
                moving.end(), nodesOfVariable[v].begin(), nodesOfVariable[v].end()
            );
        }
        std::sort(moving.begin(), moving.end());
        for (const int n : moving)
        {
            cells.insert(cells.end(), nodeCells_[n].begin(), nodeCells_[n].end());
        }
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        const std::vector<int> faces(facesOf(cells));

        Weights w;
        weights(x, cells, faces, w);
        const int it = minimise
        (
            x, variableOfNode, projection, active, moving, cells, faces, w,
            delta, settings,
            std::min
            (
                settings.maxIterations - result.iterations,
                settings.passIterations
            ),
            fStop,
            0.1*typicalEdge(x, faces),
            result.evaluations
        );
        result.iterations += it;
        ++result.passes;

        // The exact qualities decide (those of the cells the pass moved)
        cellQualities(x, &cells, cq);
        qMin = great;
        for (const double q : cq)
        {
            qMin = std::min(qMin, q);
        }
        if (qMin > bestQ + 1e-3*std::max(std::abs(bestQ), 1e-3))
        {
            stale = 0;
        }
        else
        {
            ++stale;
        }
        if (qMin > bestQ)
        {
            best = x;
            bestQ = qMin;
        }
        if (it == 0)
        {
            break;
        }
    }

    result.minQualityAfter = bestQ;
    result.applied = bestQ > result.minQualityBefore;
    if (result.applied)
    {
        nodes = best;
    }
    return result;
}


// ************************************************************************* //
