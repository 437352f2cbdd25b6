/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MeshQuality.H"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace
{

//- Harmonic mean n / sum(1/f_k) of metrics, 0 once one of them is 0
class HarmonicMean
{
    //- Sum of 1/f_k
    double sumInverse_ = 0;

    //- Number of values
    int n_ = 0;

    //- Whether a value was not positive
    bool zero_ = false;

public:

    //- Add a value
    void add(const double f)
    {
        ++n_;
        if (f > 0)
        {
            sumInverse_ += 1/f;
        }
        else
        {
            zero_ = true;
        }
    }

    //- The mean (0 without values)
    double value() const
    {
        return (zero_ || n_ == 0) ? 0 : n_/sumInverse_;
    }
};


//- Whether a corner is flat (or concave): its Jacobian's determinant
//  det not above flatCornerTolerance times the product of its edge lengths
//  (the sine of its solid angle, roughly).  Snapped corners on a plane are
//  flat up to round-off, which may leave det a little positive: they are
//  flat here, so that a valid cell with them gets the decomposition
//  (MeshQuality.H), not a corner metric of 1e-10
const double flatCornerTolerance = 1e-6;

inline bool flatCorner(const double det, const double edgeProduct)
{
    return !(det > flatCornerTolerance*edgeProduct);
}


//- Row i of the points as a vector
inline rbfq::Vec3 point(const rbfq::MeshQuality::PointsRef& p, const int i)
{
    return p.row(i).transpose();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void rbfq::MeshQuality::orientedFace
(
    const int encoded,
    std::vector<int>& pts
) const
{
    const int f = MeshConnectivity::faceIndex(encoded);
    const int n = mesh_.faceSize(f);
    const int* fp = mesh_.facePoints(f);
    pts.resize(n);
    if (MeshConnectivity::flipped(encoded))
    {
        // Same cycle backwards, starting at the same point
        pts[0] = fp[0];
        for (int i = 1; i < n; ++i)
        {
            pts[i] = fp[n - i];
        }
    }
    else
    {
        std::copy(fp, fp + n, pts.begin());
    }
}


int rbfq::MeshQuality::target(const int n12, const int n13, const int n23)
{
    const int code = 100*n12 + 10*n13 + n23;
    for (std::size_t i = 0; i < targetCodes_.size(); ++i)
    {
        if (targetCodes_[i] == code)
        {
            return static_cast<int>(i);
        }
    }

    KnuppMetrics::CornerTarget t;
    if
    (
        !KnuppMetrics::cornerTarget
        (
            KnuppMetrics::regularPolygonAngle(n12),
            KnuppMetrics::regularPolygonAngle(n13),
            KnuppMetrics::regularPolygonAngle(n23),
            t
        )
    )
    {
        return -1;
    }
    targets_.push_back(t);
    targetCodes_.push_back(code);
    return static_cast<int>(targets_.size()) - 1;
}


bool rbfq::MeshQuality::setCorners(const int c)
{
    // A point's place in one face: the face's size and the point's
    // neighbours before and after it (outward order)
    struct Incidence
    {
        int size;
        int prev;
        int next;
    };

    const int p0 = cellPointStart_[c];
    const int nPts = cellPointStart_[c + 1] - p0;
    const int* cp = cellPoints_.data() + p0;

    std::vector<std::vector<Incidence>> inc(nPts);
    std::vector<int> fp;

    for (int i = 0; i < mesh_.cellSize(c); ++i)
    {
        orientedFace(mesh_.cellFace(c, i), fp);
        const int n = static_cast<int>(fp.size());
        if (n > 4)
        {
            return false;
        }
        for (int k = 0; k < n; ++k)
        {
            const int local =
                static_cast<int>(std::lower_bound(cp, cp + nPts, fp[k]) - cp);
            Incidence in;
            in.size = n;
            in.prev = fp[(k + n - 1) % n];
            in.next = fp[(k + 1) % n];
            inc[local].push_back(in);
        }
    }

    std::vector<Corner> corners;
    std::vector<int> skipped;
    for (int local = 0; local < nPts; ++local)
    {
        const std::vector<Incidence>& in = inc[local];
        if (in.size() > 3)
        {
            // No corner of its own (a pyramid's apex): must be the end of
            // a corner's edge, checked below
            skipped.push_back(cp[local]);
            continue;
        }
        if (in.size() != 3)
        {
            return false;
        }
        // Edges a, b of the first face; c the one edge not in it
        const int a = in[0].prev;
        const int b = in[0].next;
        int e3 = -1;
        int nAC = 0;
        int nBC = 0;
        for (int j = 1; j < 3; ++j)
        {
            const int u = in[j].prev;
            const int w = in[j].next;
            int other;
            if (u == a || u == b)
            {
                other = w;
            }
            else if (w == a || w == b)
            {
                other = u;
            }
            else
            {
                return false;
            }
            if (other == a || other == b || (e3 != -1 && other != e3))
            {
                return false;
            }
            e3 = other;
            if (u == a || w == a)
            {
                nAC = in[j].size;
            }
            else
            {
                nBC = in[j].size;
            }
        }
        if (nAC == 0 || nBC == 0)
        {
            return false;
        }
        Corner k;
        k.v = cp[local];
        k.e[0] = a;
        k.e[1] = b;
        k.e[2] = e3;
        k.target = target(in[0].size, nAC, nBC);
        if (k.target < 0)
        {
            return false;
        }
        corners.push_back(k);
    }

    if (corners.empty())
    {
        return false;
    }
    for (const int v : skipped)
    {
        bool reached = false;
        for (const Corner& k : corners)
        {
            reached = reached || k.e[0] == v || k.e[1] == v || k.e[2] == v;
        }
        if (!reached)
        {
            return false;
        }
    }

    corners_.insert(corners_.end(), corners.begin(), corners.end());
    return true;
}


void rbfq::MeshQuality::classify(const int c)
{
    const int pf = mesh_.planeFace(c);
    if (pf >= 0)
    {
        const int n = mesh_.faceSize(pf);
        kind_[c] =
            n == 3 ? triangle2D : (n == 4 ? quadrilateral2D : polygon2D);
        return;
    }

    const int nFaces = mesh_.cellSize(c);
    const int nPts = cellPointStart_[c + 1] - cellPointStart_[c];

    bool allTriangles = true;
    for (int i = 0; i < nFaces; ++i)
    {
        const int f = MeshConnectivity::faceIndex(mesh_.cellFace(c, i));
        allTriangles = allTriangles && mesh_.faceSize(f) == 3;
    }

    if (nFaces == 4 && nPts == 4 && allTriangles)
    {
        // Face 0 (a, b, c) is outward, so (a, c, b, d) is positive
        std::vector<int> fp;
        orientedFace(mesh_.cellFace(c, 0), fp);
        const int* cp = cellPoints_.data() + cellPointStart_[c];
        int d = -1;
        for (int i = 0; i < 4; ++i)
        {
            if (std::find(fp.begin(), fp.end(), cp[i]) == fp.end())
            {
                d = cp[i];
            }
        }
        Corner k;
        k.v = fp[0];
        k.e[0] = fp[2];
        k.e[1] = fp[1];
        k.e[2] = d;
        k.target = -1;
        corners_.push_back(k);
        kind_[c] = tetrahedron;
        return;
    }

    const std::size_t before = corners_.size();
    if (setCorners(c))
    {
        kind_[c] = cornerCell;
    }
    else
    {
        corners_.resize(before);
        kind_[c] = decomposedCell;
    }
}


rbfq::Vec3 rbfq::MeshQuality::cellPointAverage
(
    const int c,
    const PointsRef& points
) const
{
    Vec3 s = Vec3::Zero();
    const int b = cellPointStart_[c];
    const int e = cellPointStart_[c + 1];
    for (int i = b; i < e; ++i)
    {
        s += point(points, cellPoints_[i]);
    }
    return s/(e - b);
}


void rbfq::MeshQuality::measures
(
    const PointsRef& points,
    std::vector<double>& m,
    Geometry& g
) const
{
    const int nFaces = mesh_.nFaces();
    std::vector<Vec3>& faceCentres = g.faceCentres;
    std::vector<Vec3>& faceAreas = g.faceAreas;
    faceCentres.resize(nFaces);
    faceAreas.resize(nFaces);

    // Face centres and area vectors, as OpenFOAM's primitiveMesh makes
    // them: exact for triangles; otherwise triangles fanned about the
    // point average, centres weighted by the triangles' area magnitudes
    for (int f = 0; f < nFaces; ++f)
    {
        const int n = mesh_.faceSize(f);
        const int* fp = mesh_.facePoints(f);
        if (n == 3)
        {
            const Vec3 a = point(points, fp[0]);
            const Vec3 b = point(points, fp[1]);
            const Vec3 c = point(points, fp[2]);
            faceCentres[f] = (a + b + c)/3;
            faceAreas[f] = 0.5*(b - a).cross(c - a);
            continue;
        }

        Vec3 avg = Vec3::Zero();
        for (int i = 0; i < n; ++i)
        {
            avg += point(points, fp[i]);
        }
        avg /= n;

        Vec3 sumN = Vec3::Zero();
        Vec3 sumAc = Vec3::Zero();
        double sumA = 0;
        for (int i = 0; i < n; ++i)
        {
            const Vec3 p = point(points, fp[i]);
            const Vec3 q = point(points, fp[(i + 1) % n]);
            const Vec3 nt = (q - p).cross(avg - p);
            const double a = nt.norm();
            sumN += nt;
            sumA += a;
            sumAc += a*(p + q + avg);
        }
        if (sumA < 1e-150)
        {
            faceCentres[f] = avg;
            faceAreas[f] = Vec3::Zero();
        }
        else
        {
            faceCentres[f] = sumAc/(3*sumA);
            faceAreas[f] = 0.5*sumN;
        }
    }

    // Cell volumes and centres, as primitiveMesh::makeCellCentresAndVols:
    // pyramids from the average of the face centres, the centre the
    // volume-weighted average of the pyramids' centres
    const int nCells = mesh_.nCells();
    g.volumes.assign(nCells, 0.0);
    g.cellCentres.assign(nCells, Vec3::Zero());
    for (int c = 0; c < nCells; ++c)
    {
        const int nf = mesh_.cellSize(c);
        Vec3 cEst = Vec3::Zero();
        for (int i = 0; i < nf; ++i)
        {
            cEst += faceCentres[MeshConnectivity::faceIndex(mesh_.cellFace(c, i))];
        }
        cEst /= nf;

        double v3 = 0;
        Vec3 sumVc = Vec3::Zero();
        for (int i = 0; i < nf; ++i)
        {
            const int e = mesh_.cellFace(c, i);
            const int f = MeshConnectivity::faceIndex(e);
            const double pyr3 = faceAreas[f].dot(faceCentres[f] - cEst);
            const double signedPyr3 = MeshConnectivity::flipped(e) ? -pyr3 : pyr3;
            v3 += signedPyr3;
            sumVc += signedPyr3*(0.75*faceCentres[f] + 0.25*cEst);
        }
        g.cellCentres[c] = std::abs(v3) > 1e-300 ? Vec3(sumVc/v3) : cEst;
        g.volumes[c] = v3/3;
    }

    m = g.volumes;
    for (int c = 0; c < nCells; ++c)
    {
        const int pf = mesh_.planeFace(c);
        if (pf >= 0)
        {
            // The face's area, negative when its area vector points
            // against the cell's outward direction (turned over)
            const Vec3 out = faceCentres[pf] - cellPointAverage(c, points);
            const double side = faceAreas[pf].dot(out);
            m[c] = side > 0 ? faceAreas[pf].norm() : -faceAreas[pf].norm();
        }
    }
}


int rbfq::MeshQuality::wrongPyramids(const int c, const Geometry& g) const
{
    // primitiveMesh::checkFacePyramids: the pyramid (1/3) S_f . (c_cell -
    // c_f) of the owner must be negative, of the neighbour positive
    const Vec3& cc = g.cellCentres[c];
    int n = 0;
    for (int i = 0; i < mesh_.cellSize(c); ++i)
    {
        const int e = mesh_.cellFace(c, i);
        const int f = MeshConnectivity::faceIndex(e);
        const double v = MeshValidity::pyramidVolume
        (
            g.faceAreas[f].dot(cc - g.faceCentres[f])
        );
        if
        (
            MeshConnectivity::flipped(e)
          ? MeshValidity::wrongNeighbourPyramid(v)
          : MeshValidity::wrongOwnerPyramid(v)
        )
        {
            ++n;
        }
    }
    return n;
}


double rbfq::MeshQuality::shape
(
    const int c,
    const PointsRef& points,
    const Geometry& g,
    std::vector<int>& fp
) const
{
    const std::vector<Vec3>& faceCentres = g.faceCentres;
    const CellKind k = kind(c);

    if (k == triangle2D || k == quadrilateral2D || k == polygon2D)
    {
        const int pf = mesh_.planeFace(c);
        const int n = mesh_.faceSize(pf);
        const int* p = mesh_.facePoints(pf);
        const Vec3 out = faceCentres[pf] - cellPointAverage(c, points);

        if (k == triangle2D)
        {
            return KnuppMetrics::triangleShape
            (
                point(points, p[0]), point(points, p[1]), point(points, p[2]),
                out
            );
        }

        HarmonicMean h;
        if (k == quadrilateral2D)
        {
            const double beta = KnuppMetrics::regularPolygonAngle(4);
            const Vec3 unitOut = out.normalized();
            for (int i = 0; i < n; ++i)
            {
                const Vec3 v = point(points, p[i]);
                const Vec3 e1 = point(points, p[(i + 1) % n]) - v;
                const Vec3 e2 = point(points, p[(i + n - 1) % n]) - v;
                if (flatCorner(e1.cross(e2).dot(unitOut), e1.norm()*e2.norm()))
                {
                    return 0;
                }
                h.add(KnuppMetrics::cornerShape2D(e1, e2, out, beta));
            }
            return h.value();
        }

        Vec3 avg = Vec3::Zero();
        for (int i = 0; i < n; ++i)
        {
            avg += point(points, p[i]);
        }
        avg /= n;
        for (int i = 0; i < n; ++i)
        {
            h.add
            (
                KnuppMetrics::triangleShape
                (
                    avg, point(points, p[i]), point(points, p[(i + 1) % n]),
                    out
                )
            );
        }
        return h.value();
    }

    if (k == tetrahedron)
    {
        const Corner& t = corners_[cornerStart_[c]];
        return KnuppMetrics::tetShape
        (
            point(points, t.v),
            point(points, t.e[0]),
            point(points, t.e[1]),
            point(points, t.e[2])
        );
    }

    if (k == cornerCell)
    {
        HarmonicMean h;
        for (int i = cornerStart_[c]; i < cornerStart_[c + 1]; ++i)
        {
            const Corner& t = corners_[i];
            const Vec3 v = point(points, t.v);
            const Vec3 e1 = point(points, t.e[0]) - v;
            const Vec3 e2 = point(points, t.e[1]) - v;
            const Vec3 e3 = point(points, t.e[2]) - v;
            if
            (
                flatCorner
                (
                    e1.cross(e2).dot(e3), e1.norm()*e2.norm()*e3.norm()
                )
            )
            {
                return 0;
            }
            h.add(KnuppMetrics::cornerShape3D(e1, e2, e3, targets_[t.target]));
        }
        return h.value();
    }

    return decomposedShape(c, points, g, fp);
}


double rbfq::MeshQuality::decomposedShape
(
    const int c,
    const PointsRef& points,
    const Geometry& g,
    std::vector<int>& fp
) const
{
    const Vec3& cc = g.cellCentres[c];
    HarmonicMean h;

    const int pf = mesh_.planeFace(c);
    if (pf >= 0)
    {
        // 2D: triangles in the in-plane face fanned about the cell centre
        // projected on it; their areas have the signs of the pyramids of
        // the side faces
        const int n = mesh_.faceSize(pf);
        const int* p = mesh_.facePoints(pf);
        const Vec3 out = g.faceCentres[pf] - cellPointAverage(c, points);
        const Vec3& normal = g.faceAreas[pf];
        const double len2 = normal.squaredNorm();
        const Vec3 ccIn =
            len2 > 0
          ? Vec3(cc + normal*(normal.dot(g.faceCentres[pf] - cc)/len2))
          : cc;
        for (int i = 0; i < n; ++i)
        {
            h.add
            (
                KnuppMetrics::triangleShape
                (
                    ccIn, point(points, p[i]), point(points, p[(i + 1) % n]),
                    out
                )
            );
        }
        return h.value();
    }

    // 3D: tetrahedra (cell centre, edge, face centre), OpenFOAM's
    // decomposition; a face with a tetrahedron that is not positive (a
    // warped face) is one piece, its pyramid, with the means of the terms
    for (int i = 0; i < mesh_.cellSize(c); ++i)
    {
        const int e = mesh_.cellFace(c, i);
        const Vec3& fc = g.faceCentres[MeshConnectivity::faceIndex(e)];
        orientedFace(e, fp);
        const int n = static_cast<int>(fp.size());

        bool allPositive = true;
        double sumDet = 0;
        double sumTrace = 0;
        for (int j = 0; j < n; ++j)
        {
            double detT;
            double traceTT;
            KnuppMetrics::tetTerms
            (
                cc, point(points, fp[j]), point(points, fp[(j + 1) % n]), fc,
                detT, traceTT
            );
            allPositive = allPositive && detT > 0;
            sumDet += detT;
            sumTrace += traceTT;
        }
        if (allPositive)
        {
            for (int j = 0; j < n; ++j)
            {
                h.add
                (
                    KnuppMetrics::tetShape
                    (
                        cc, point(points, fp[j]), point(points, fp[(j + 1) % n]),
                        fc
                    )
                );
            }
        }
        else
        {
            h.add(KnuppMetrics::shapeFromTerms(sumDet/n, sumTrace/n));
        }
    }
    return h.value();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MeshQuality::MeshQuality
(
    MeshConnectivity mesh,
    const PointsRef& referencePoints
)
:
    mesh_(std::move(mesh))
{
    const int nCells = mesh_.nCells();

    // Distinct points of each cell, sorted
    cellPointStart_.assign(nCells + 1, 0);
    std::vector<int> pts;
    for (int c = 0; c < nCells; ++c)
    {
        pts.clear();
        for (int i = 0; i < mesh_.cellSize(c); ++i)
        {
            const int f = MeshConnectivity::faceIndex(mesh_.cellFace(c, i));
            const int* fp = mesh_.facePoints(f);
            pts.insert(pts.end(), fp, fp + mesh_.faceSize(f));
        }
        std::sort(pts.begin(), pts.end());
        pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
        cellPoints_.insert(cellPoints_.end(), pts.begin(), pts.end());
        cellPointStart_[c + 1] = static_cast<int>(cellPoints_.size());
    }

    kind_.assign(nCells, decomposedCell);
    cornerStart_.assign(nCells + 1, 0);
    for (int c = 0; c < nCells; ++c)
    {
        classify(c);
        cornerStart_[c + 1] = static_cast<int>(corners_.size());
    }

    if (referencePoints.rows() != mesh_.nPoints())
    {
        throw InputError
        (
            "reference",
            "reference mesh has " + std::to_string(referencePoints.rows())
          + " points, the connectivity "
          + std::to_string(mesh_.nPoints())
        );
    }
    Geometry g;
    measures(referencePoints, referenceMeasure_, g);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void rbfq::MeshQuality::evaluate
(
    const PointsRef& points,
    Values& values
) const
{
    if (points.rows() != mesh_.nPoints())
    {
        throw InputError
        (
            "points",
            "mesh has " + std::to_string(points.rows())
          + " points, the connectivity " + std::to_string(mesh_.nPoints())
        );
    }

    const int nCells = mesh_.nCells();
    Geometry g;
    measures(points, values.measure, g);

    values.size.assign(nCells, 0.0);
    values.shape.assign(nCells, 0.0);
    values.sizeShape.assign(nCells, 0.0);
    values.inverted.assign(nCells, 0);
    values.wrongPyramids.assign(nCells, 0);
    values.invalid.assign(nCells, 0);
    values.nInverted = 0;
    values.nWrongPyramids = 0;
    values.nWrongPyramidCells = 0;
    values.nInvalid = 0;

    std::vector<int> work;
    for (int c = 0; c < nCells; ++c)
    {
        const bool inverted = !(values.measure[c] > 0);
        const int wrong = wrongPyramids(c, g);
        values.inverted[c] = inverted;
        values.wrongPyramids[c] = wrong;
        values.invalid[c] =
            inverted || MeshValidity::badVolume(g.volumes[c]) || wrong > 0;
        values.nInverted += inverted;
        values.nWrongPyramids += wrong;
        values.nWrongPyramidCells += wrong > 0;
        values.nInvalid += values.invalid[c];

        if (inverted)
        {
            continue;
        }
        values.size[c] =
            KnuppMetrics::relativeSize(values.measure[c], referenceMeasure_[c]);
        if (values.invalid[c])
        {
            continue;
        }

        // A valid cell: its kind's metric, else (a corner metric at a flat
        // or concave corner) the decomposition
        double fh = shape(c, points, g, work);
        if (!(fh > 0) && kind(c) != decomposedCell)
        {
            fh = decomposedShape(c, points, g, work);
        }
        values.shape[c] = fh;
        values.sizeShape[c] = values.size[c]*fh;
    }
}


// ************************************************************************* //
