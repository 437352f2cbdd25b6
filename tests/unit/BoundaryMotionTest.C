// Unit tests: rbfq::BoundarySurface (normals, connectivity, merging) and
// rbfq::boundaryMotions (a quaternion and a translation per boundary point)

#include "BoundarySurface.H"
#include "boundaryMotions.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace
{

typedef rbfq::BoundarySurface::Face Face;
typedef rbfq::BoundarySurface::FaceList FaceList;

const double pi = 3.14159265358979323846;

double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::min
    (
        (a.coeffs() - b.coeffs()).norm(),
        (a.coeffs() + b.coeffs()).norm()
    );
}


//- The closed surface of the box [0, L] with n x n quads per side
//  (outward right-hand-rule orientation); triangles = true splits every
//  quad into two triangles
struct Box
{
    rbfq::PointArray points;
    FaceList faces;
    std::vector<int> faceSide;      // 0..5: the side of every face

    Box(const rbfq::Vec3& L, int n, bool triangles)
    {
        std::map<std::vector<int>, int> index;
        std::vector<rbfq::Vec3> pts;
        for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k)
        {
            if (i == 0 || i == n || j == 0 || j == n || k == 0 || k == n)
            {
                std::vector<int> key(3);
                key[0] = i; key[1] = j; key[2] = k;
                index[key] = static_cast<int>(pts.size());
                pts.push_back
                (
                    rbfq::Vec3(L[0]*i/n, L[1]*j/n, L[2]*k/n)
                );
            }
        }
        points.resize(pts.size(), 3);
        for (std::size_t p = 0; p < pts.size(); ++p)
        {
            points.row(p) = pts[p].transpose();
        }

        for (int a = 0; a < 3; ++a)
        {
            const int u = (a + 1) % 3, v = (a + 2) % 3;
            for (int side = 0; side < 2; ++side)
            {
                for (int p = 0; p < n; ++p)
                for (int q = 0; q < n; ++q)
                {
                    // corners in (u, v), counter-clockwise seen from +a
                    const int cu[4] = {p, p + 1, p + 1, p};
                    const int cv[4] = {q, q, q + 1, q + 1};
                    Face f(4);
                    for (int c = 0; c < 4; ++c)
                    {
                        std::vector<int> key(3);
                        key[a] = side*n;
                        key[u] = cu[c];
                        key[v] = cv[c];
                        f[c] = index[key];
                    }
                    if (side == 0)
                    {
                        std::reverse(f.begin(), f.end());
                    }
                    if (triangles)
                    {
                        Face t1(3), t2(3);
                        t1[0] = f[0]; t1[1] = f[1]; t1[2] = f[2];
                        t2[0] = f[0]; t2[1] = f[2]; t2[2] = f[3];
                        faces.push_back(t1);
                        faces.push_back(t2);
                        faceSide.push_back(2*a + side);
                        faceSide.push_back(2*a + side);
                    }
                    else
                    {
                        faces.push_back(f);
                        faceSide.push_back(2*a + side);
                    }
                }
            }
        }
    }
};


//- Shift every point randomly (a box that is no longer symmetric)
void perturb(rbfq::PointArray& p, double amount, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-amount, amount);
    for (int i = 0; i < p.rows(); ++i)
    {
        p.row(i) += rbfq::Vec3(u(gen), u(gen), u(gen)).transpose();
    }
}


//- Apply x -> R x + t to all points
rbfq::PointArray moved
(
    const rbfq::PointArray& p,
    const Eigen::Matrix3d& R,
    const rbfq::Vec3& t
)
{
    rbfq::PointArray q(p.rows(), 3);
    for (int i = 0; i < p.rows(); ++i)
    {
        q.row(i) = (R*p.row(i).transpose() + t).transpose();
    }
    return q;
}


//- Every point's motion must be the body's: Q = R (up to sign), and the
//  motion maps the point, and any other point, like the body does
void expectRigid
(
    const std::vector<rbfq::RigidMotion>& m,
    const rbfq::PointArray& xu,
    const rbfq::PointArray& xd,
    const Eigen::Matrix3d& R,
    const rbfq::Vec3& t
)
{
    const Eigen::Quaterniond qR(R);
    const rbfq::Vec3 probe(0.37, -1.3, 2.1);
    ASSERT_EQ(static_cast<int>(m.size()), xu.rows());
    for (int i = 0; i < xu.rows(); ++i)
    {
        EXPECT_NEAR(rotationDistance(m[i].rotation, qR), 0, 1e-12)
            << "point " << i;
        EXPECT_NEAR(m[i].rotation.norm(), 1, 1e-15);
        EXPECT_NEAR
        (
            (m[i].apply(xu.row(i).transpose()) - xd.row(i).transpose()).norm(),
            0,
            1e-12
        ) << "point " << i;
        EXPECT_NEAR((m[i].apply(probe) - (R*probe + t)).norm(), 0, 1e-12);
    }
}


//- A one-cell-thick strip: a closed polygon in the xy plane extruded
//  from z = 0 (front, points 0..n-1) to z = h (back, points n..2n-1)
struct Strip
{
    rbfq::PointArray points;
    FaceList faces;
    int n;

    Strip(int nPoints, double h)
    :
        n(nPoints)
    {
        points.resize(2*n, 3);
        for (int i = 0; i < n; ++i)
        {
            // An irregular closed loop (a bumpy ellipse), counter-clockwise
            const double a = 2*pi*i/n + 0.1*std::sin(3.0*i);
            const double r = 1 + 0.2*std::cos(2.0*i);
            const double x = 2*r*std::cos(a) + 0.5;
            const double y = r*std::sin(a) - 0.25;
            points.row(i) << x, y, 0;
            points.row(n + i) << x, y, h;
        }
        for (int i = 0; i < n; ++i)
        {
            const int j = (i + 1) % n;
            Face f(4);
            f[0] = i; f[1] = j; f[2] = n + j; f[3] = n + i;
            faces.push_back(f);
        }
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Normals  * * * * * * * * * * * * * * * * //

TEST(BoundarySurface, CubeVertexNormalsAndNeighbours)
{
    const Box box(rbfq::Vec3(1, 1, 1), 1, false);
    const rbfq::BoundarySurface s(box.points, box.faces);
    ASSERT_EQ(s.size(), 8);
    ASSERT_EQ(s.faces().size(), 6u);

    const rbfq::PointArray n = s.pointNormals(s.points());
    for (int i = 0; i < 8; ++i)
    {
        const rbfq::Vec3 x = s.points().row(i).transpose();
        const rbfq::Vec3 expected =
            (2*x - rbfq::Vec3::Ones()).normalized();     // (+-1,+-1,+-1)/sqrt3
        EXPECT_NEAR((n.row(i).transpose() - expected).norm(), 0, 1e-15);
        EXPECT_EQ(s.pointNeighbours()[i].size(), 3u);
        EXPECT_EQ(s.pointFaces()[i].size(), 3u);
        for (std::size_t k = 0; k < 3; ++k)
        {
            const int j = s.pointNeighbours()[i][k];
            EXPECT_NEAR((s.points().row(j) - s.points().row(i)).norm(), 1, 0);
        }
    }
}


TEST(BoundarySurface, NormalsAreAreaWeighted)
{
    // Box 2 x 1 x 1: the x faces have area 1, the others area 2, so the
    // corner normals are (1, 2, 2)/3 up to sign, not (1, 1, 1)/sqrt3
    const Box box(rbfq::Vec3(2, 1, 1), 1, false);
    const rbfq::BoundarySurface s(box.points, box.faces);
    const rbfq::PointArray n = s.pointNormals(s.points());
    for (int i = 0; i < s.size(); ++i)
    {
        const rbfq::Vec3 x = s.points().row(i).transpose();
        const rbfq::Vec3 sgn(x[0] > 1 ? 1 : -1, x[1] > 0.5 ? 1 : -1, x[2] > 0.5 ? 1 : -1);
        const rbfq::Vec3 expected = sgn.cwiseProduct(rbfq::Vec3(1, 2, 2))/3;
        EXPECT_NEAR((n.row(i).transpose() - expected).norm(), 0, 1e-15);
    }

    // Same with triangles: 2 triangles per side, a vertex touches one or
    // two of each side's triangles.  Check against the sum written out.
    const Box tri(rbfq::Vec3(2, 1, 1), 1, true);
    const rbfq::BoundarySurface t(tri.points, tri.faces);
    const rbfq::PointArray nt = t.pointNormals(t.points());
    for (int i = 0; i < t.size(); ++i)
    {
        rbfq::Vec3 sum = rbfq::Vec3::Zero();
        for (std::size_t f = 0; f < tri.faces.size(); ++f)
        {
            const Face& g = tri.faces[f];
            if (std::find(g.begin(), g.end(), i) == g.end()) continue;
            const rbfq::Vec3 a = tri.points.row(g[0]).transpose();
            const rbfq::Vec3 b = tri.points.row(g[1]).transpose();
            const rbfq::Vec3 c = tri.points.row(g[2]).transpose();
            sum += 0.5*(b - a).cross(c - a);
        }
        EXPECT_NEAR((nt.row(i).transpose() - sum.normalized()).norm(), 0, 1e-15);
    }
}


TEST(BoundarySurface, FaceAreaVectors)
{
    // Regular hexagon of side 1 in the plane z = 3: area 3 sqrt(3)/2 along z
    rbfq::PointArray hex(6, 3);
    Face f(6);
    for (int i = 0; i < 6; ++i)
    {
        hex.row(i) << std::cos(pi*i/3), std::sin(pi*i/3), 3;
        f[i] = i;
    }
    const rbfq::Vec3 a = rbfq::BoundarySurface::faceAreaVector(hex, f);
    EXPECT_NEAR((a - rbfq::Vec3(0, 0, 1.5*std::sqrt(3.0))).norm(), 0, 1e-14);
    std::reverse(f.begin(), f.end());
    EXPECT_NEAR
    (
        (rbfq::BoundarySurface::faceAreaVector(hex, f) + a).norm(), 0, 1e-14
    );

    // Warped quads: the vector area is half the cross product of the
    // diagonals
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 50; ++k)
    {
        rbfq::PointArray q(4, 3);
        q << 0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0;
        for (int i = 0; i < 4; ++i)
        {
            q.row(i) += 0.3*rbfq::Vec3(u(gen), u(gen), u(gen)).transpose();
        }
        Face g(4);
        g[0] = 0; g[1] = 1; g[2] = 2; g[3] = 3;
        const rbfq::Vec3 d1 = (q.row(2) - q.row(0)).transpose();
        const rbfq::Vec3 d2 = (q.row(3) - q.row(1)).transpose();
        EXPECT_NEAR
        (
            (rbfq::BoundarySurface::faceAreaVector(q, g) - 0.5*d1.cross(d2)).norm(),
            0,
            1e-14
        );
    }
}


TEST(BoundarySurface, ErrorsAreThrown)
{
    rbfq::PointArray p(3, 3);
    p << 0, 0, 0,  1, 0, 0,  0, 1, 0;

    // Two faces back to back: the area vectors cancel at every point
    FaceList twin(2, Face(3));
    twin[0][0] = 0; twin[0][1] = 1; twin[0][2] = 2;
    twin[1][0] = 0; twin[1][1] = 2; twin[1][2] = 1;
    const rbfq::BoundarySurface s(p, twin);
    EXPECT_THROW(s.pointNormals(p), rbfq::NumericalError);

    // Wrong number of positions
    const rbfq::BoundarySurface one(p, FaceList(1, twin[0]));
    EXPECT_THROW(one.pointNormals(rbfq::PointArray(2, 3)), rbfq::InputError);

    // A point without faces has no normal
    rbfq::PointArray p4(4, 3);
    p4 << 0, 0, 0,  1, 0, 0,  0, 1, 0,  5, 5, 5;
    const rbfq::BoundarySurface lone(p4, FaceList(1, twin[0]));
    EXPECT_THROW(lone.pointNormals(p4), rbfq::NumericalError);

    // Bad faces
    FaceList bad(1, Face(3));
    bad[0][0] = 0; bad[0][1] = 1; bad[0][2] = 3;
    EXPECT_THROW(rbfq::BoundarySurface(p, bad), rbfq::InputError);
    EXPECT_THROW(rbfq::BoundarySurface(p, FaceList(1, Face(2, 0))), rbfq::InputError);
}


// * * * * * * * * * * * * * * * * Merging  * * * * * * * * * * * * * * * * //

namespace
{

//- Split a surface into pieces by a face -> piece map, each piece with
//  its own local numbering (points shared by pieces are duplicated);
//  globalIds[p][i] is the surface index of local point i of piece p
void split
(
    const rbfq::PointArray& pts,
    const FaceList& faces,
    const std::vector<int>& facePiece,
    int nPieces,
    std::vector<rbfq::PointArray>& pieces,
    std::vector<FaceList>& pieceFaces,
    std::vector<std::vector<int>>& globalIds
)
{
    pieces.assign(nPieces, rbfq::PointArray());
    pieceFaces.assign(nPieces, FaceList());
    globalIds.assign(nPieces, std::vector<int>());
    for (int p = 0; p < nPieces; ++p)
    {
        std::map<int, int> local;
        for (std::size_t f = 0; f < faces.size(); ++f)
        {
            if (facePiece[f] != p) continue;
            Face g(faces[f].size());
            for (std::size_t k = 0; k < g.size(); ++k)
            {
                const int gi = faces[f][k];
                if (!local.count(gi))
                {
                    const int li = static_cast<int>(globalIds[p].size());
                    local[gi] = li;
                    globalIds[p].push_back(gi);
                }
                g[k] = local[gi];
            }
            pieceFaces[p].push_back(g);
        }
        // Local order reversed, so it is not the global order
        std::reverse(globalIds[p].begin(), globalIds[p].end());
        const int n = static_cast<int>(globalIds[p].size());
        for (std::size_t f = 0; f < pieceFaces[p].size(); ++f)
        {
            for (std::size_t k = 0; k < pieceFaces[p][f].size(); ++k)
            {
                pieceFaces[p][f][k] = n - 1 - pieceFaces[p][f][k];
            }
        }
        pieces[p].resize(n, 3);
        for (int i = 0; i < n; ++i)
        {
            pieces[p].row(i) = pts.row(globalIds[p][i]);
        }
    }
}

} // End anonymous namespace


TEST(BoundarySurface, MergedPiecesGiveTheUnsplitNormalsAndMotions)
{
    Box box(rbfq::Vec3(1, 2, 1.5), 3, false);
    perturb(box.points, 0.05, 7);
    const rbfq::BoundarySurface whole(box.points, box.faces);

    // A deformed state: rotated, translated and a little non-rigid
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.8, rbfq::Vec3(1, -1, 2).normalized()).toRotationMatrix();
    rbfq::PointArray xd = moved(box.points, R, rbfq::Vec3(1, 2, 3));
    perturb(xd, 0.02, 8);

    const rbfq::PointArray n0 = whole.pointNormals(whole.points());
    const rbfq::PointArray n1 = whole.pointNormals(xd);
    const std::vector<rbfq::RigidMotion> m = rbfq::boundaryMotions(whole, xd);

    // Pieces: faces dealt out over 3 "processors" in a scattered way
    std::vector<int> facePiece(box.faces.size());
    for (std::size_t f = 0; f < facePiece.size(); ++f)
    {
        facePiece[f] = static_cast<int>((f*7 + f/5) % 3);
    }
    std::vector<rbfq::PointArray> pieces, deformedPieces;
    std::vector<FaceList> pieceFaces;
    std::vector<std::vector<int>> globalIds;
    split(box.points, box.faces, facePiece, 3, pieces, pieceFaces, globalIds);
    deformedPieces.resize(3);
    for (int p = 0; p < 3; ++p)
    {
        deformedPieces[p].resize(pieces[p].rows(), 3);
        for (int i = 0; i < pieces[p].rows(); ++i)
        {
            deformedPieces[p].row(i) = xd.row(globalIds[p][i]);
        }
    }

    std::vector<std::vector<int>> map;
    const rbfq::BoundarySurface merged =
        rbfq::BoundarySurface::merged(pieces, pieceFaces, 1e-9, map);
    ASSERT_EQ(merged.size(), whole.size());
    ASSERT_EQ(merged.faces().size(), whole.faces().size());

    const rbfq::PointArray xdm =
        rbfq::BoundarySurface::mergedPositions(deformedPieces, map, merged.size());
    const rbfq::PointArray m0 = merged.pointNormals(merged.points());
    const rbfq::PointArray m1 = merged.pointNormals(xdm);
    const std::vector<rbfq::RigidMotion> mm = rbfq::boundaryMotions(merged, xdm);

    // Merged points are sorted lexicographically
    for (int i = 1; i < merged.size(); ++i)
    {
        EXPECT_TRUE(merged.points()(i - 1, 0) <= merged.points()(i, 0));
    }

    for (int p = 0; p < 3; ++p)
    {
        for (std::size_t i = 0; i < globalIds[p].size(); ++i)
        {
            const int g = globalIds[p][i];
            const int k = map[p][i];
            EXPECT_EQ(merged.points().row(k), box.points.row(g));
            EXPECT_EQ(xdm.row(k), xd.row(g));
            EXPECT_NEAR((m0.row(k) - n0.row(g)).norm(), 0, 1e-14);
            EXPECT_NEAR((m1.row(k) - n1.row(g)).norm(), 0, 1e-14);
            EXPECT_NEAR(rotationDistance(mm[k].rotation, m[g].rotation), 0, 1e-13);
            EXPECT_NEAR((mm[k].translation - m[g].translation).norm(), 0, 1e-12);
        }
    }

    // The result does not depend on the order of the pieces
    std::vector<rbfq::PointArray> rp(pieces.rbegin(), pieces.rend());
    std::vector<FaceList> rf(pieceFaces.rbegin(), pieceFaces.rend());
    std::vector<std::vector<int>> rmap;
    const rbfq::BoundarySurface again =
        rbfq::BoundarySurface::merged(rp, rf, 1e-9, rmap);
    EXPECT_EQ(again.points(), merged.points());
    EXPECT_TRUE(again.faces() == merged.faces());
    EXPECT_TRUE(rmap[0] == map[2]);
}


namespace
{

//- The faces of two pieces of one triangle each: (0 1 2) in both
std::vector<FaceList> twoTriangleFaces()
{
    const int tri[3] = {0, 1, 2};
    return std::vector<FaceList>(2, FaceList(1, Face(tri, tri + 3)));
}

} // End anonymous namespace


TEST(BoundarySurface, MergeTolerance)
{
    // Two triangles sharing an edge, given as separate pieces whose copies
    // of the shared points differ by 1e-10
    std::vector<rbfq::PointArray> pieces(2, rbfq::PointArray(3, 3));
    pieces[0] << 0, 0, 0,  1, 0, 0,  0, 1, 0;
    pieces[1] << 1 + 1e-10, 0, 0,  1, 1, 0,  0, 1 - 1e-10, 0;
    const std::vector<FaceList> faces(twoTriangleFaces());

    std::vector<std::vector<int>> map;
    const rbfq::BoundarySurface s =
        rbfq::BoundarySurface::merged(pieces, faces, 1e-8, map);
    EXPECT_EQ(s.size(), 4);
    EXPECT_EQ(map[0][1], map[1][0]);
    EXPECT_EQ(map[0][2], map[1][2]);
    // Representative: the lexicographically smallest copy
    EXPECT_EQ(s.points().row(map[0][1]), pieces[0].row(1));
    EXPECT_EQ(s.points().row(map[0][2]), pieces[1].row(2));

    // Tolerance too small: nothing merges
    EXPECT_EQ(rbfq::BoundarySurface::merged(pieces, faces, 1e-12, map).size(), 6);

    // Tolerance so large that a face collapses
    EXPECT_THROW
    (
        rbfq::BoundarySurface::merged(pieces, faces, 2, map),
        rbfq::InputError
    );
    EXPECT_THROW
    (
        rbfq::BoundarySurface::merged(pieces, faces, -1, map),
        rbfq::InputError
    );
}


TEST(BoundarySurface, MergedPositionsTakeTheSmallestOfDisagreeingCopies)
{
    // Two triangles sharing an edge, given as separate pieces.  Their
    // deformed copies of the shared points disagree (round-off of two
    // processors): the merged position is the lexicographically smallest
    // copy, whichever piece it comes from and in whatever order the pieces
    // are given
    std::vector<rbfq::PointArray> pieces(2, rbfq::PointArray(3, 3));
    pieces[0] << 0, 0, 0,  1, 0, 0,  0, 1, 0;
    pieces[1] << 1, 0, 0,  1, 1, 0,  0, 1, 0;
    const std::vector<FaceList> faces(twoTriangleFaces());
    std::vector<std::vector<int>> map;
    const rbfq::BoundarySurface s =
        rbfq::BoundarySurface::merged(pieces, faces, 1e-12, map);
    ASSERT_EQ(s.size(), 4);

    std::vector<rbfq::PointArray> deformed(pieces);
    deformed[0].row(1) << 2 + 1e-12, 0.5, 0;   // (1, 0, 0): piece 1 smaller
    deformed[1].row(0) << 2, 0.5 + 1e-12, 0;
    deformed[0].row(2) << 0.25, 3, 1e-12;      // (0, 1, 0): piece 0 smaller
    deformed[1].row(2) << 0.25, 3, 2e-12;
    const rbfq::PointArray xd =
        rbfq::BoundarySurface::mergedPositions(deformed, map, s.size());
    EXPECT_EQ(xd.row(map[0][1]), deformed[1].row(0));
    EXPECT_EQ(xd.row(map[0][2]), deformed[0].row(2));
    EXPECT_EQ(xd.row(map[0][0]), deformed[0].row(0));
    EXPECT_EQ(xd.row(map[1][1]), deformed[1].row(1));

    const std::vector<rbfq::PointArray> rd(deformed.rbegin(), deformed.rend());
    const std::vector<std::vector<int>> rmap(map.rbegin(), map.rend());
    EXPECT_EQ(rbfq::BoundarySurface::mergedPositions(rd, rmap, s.size()), xd);
}


// * * * * * * * * * * * * * * * Rigid motion * * * * * * * * * * * * * * * //

TEST(BoundaryMotions, RigidBodyIn3DGivesItsRotationEverywhere)
{
    const rbfq::Vec3 axes[3] =
    {
        rbfq::Vec3(1, 2, -0.5).normalized(),
        rbfq::Vec3(1, 0, 0),
        rbfq::Vec3(0, 0.6, 0.8)
    };
    const double angles[5] = {0.3, 1.1, 2.9, pi, -2.0};
    const rbfq::Vec3 t(0.3, -2, 5);

    for (int shape = 0; shape < 3; ++shape)
    {
        // unit cube of quads; a perturbed, subdivided box of (warped)
        // quads; the same box in triangles
        Box box
        (
            shape ? rbfq::Vec3(1, 2, 0.7) : rbfq::Vec3(1, 1, 1),
            shape ? 3 : 1,
            shape == 2
        );
        if (shape)
        {
            perturb(box.points, 0.04, 20 + shape);
        }
        const rbfq::BoundarySurface s(box.points, box.faces);

        for (int a = 0; a < 3; ++a)
        {
            for (int k = 0; k < 5; ++k)
            {
                const Eigen::Matrix3d R =
                    Eigen::AngleAxisd(angles[k], axes[a]).toRotationMatrix();
                const rbfq::PointArray xd = moved(box.points, R, t);
                SCOPED_TRACE
                (
                    "shape " + std::to_string(shape) + " axis "
                  + std::to_string(a) + " angle " + std::to_string(angles[k])
                );
                expectRigid(rbfq::boundaryMotions(s, xd), box.points, xd, R, t);
            }
        }
    }
}


TEST(BoundaryMotions, TranslationAndIdentity)
{
    const Box box(rbfq::Vec3(1, 1, 1), 2, true);
    const rbfq::BoundarySurface s(box.points, box.faces);

    const std::vector<rbfq::RigidMotion> still = rbfq::boundaryMotions(s, box.points);
    for (std::size_t i = 0; i < still.size(); ++i)
    {
        EXPECT_NEAR(rotationDistance(still[i].rotation, Eigen::Quaterniond::Identity()), 0, 1e-15);
        EXPECT_NEAR(still[i].translation.norm(), 0, 1e-15);
    }

    const rbfq::Vec3 t(-1, 0.5, 2);
    const rbfq::PointArray xd = moved(box.points, Eigen::Matrix3d::Identity(), t);
    expectRigid(rbfq::boundaryMotions(s, xd), box.points, xd, Eigen::Matrix3d::Identity(), t);
}


TEST(BoundaryMotions, TwistAboutTheNormalIsFound)
{
    // A flat square patch turned about its own normal: the normals do not
    // change (Q1 = identity), so only Q2 can find the rotation
    rbfq::PointArray p(9, 3);
    for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
    {
        p.row(3*i + j) << i, j, 0;
    }
    FaceList faces;
    for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
    {
        Face f(4);
        f[0] = 3*i + j; f[1] = 3*(i + 1) + j; f[2] = 3*(i + 1) + j + 1; f[3] = 3*i + j + 1;
        faces.push_back(f);
    }
    const rbfq::BoundarySurface s(p, faces);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, rbfq::Vec3(0, 0, 1)).toRotationMatrix();
    const rbfq::Vec3 t(0.1, 0.2, 0.3);
    const rbfq::PointArray xd = moved(p, R, t);
    expectRigid(rbfq::boundaryMotions(s, xd), p, xd, R, t);
}


TEST(BoundaryMotions, RigidStripIn2DTurnsAboutThePlaneNormal)
{
    const Strip strip(17, 0.1);
    const rbfq::BoundarySurface s(strip.points, strip.faces);
    const rbfq::Vec3 k(0, 0, 1);
    const double angles[5] = {0.2, 1.3, -2.5, 3.0, pi};

    for (int a = 0; a < 5; ++a)
    {
        // Rotation about z through (0.7, -0.3), then an in-plane shift
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(angles[a], k).toRotationMatrix();
        const rbfq::Vec3 c(0.7, -0.3, 0);
        const rbfq::Vec3 t = c - R*c + rbfq::Vec3(0.25, -1.5, 0);
        rbfq::PointArray xd = moved(strip.points, R, t);
        for (int i = 0; i < xd.rows(); ++i)
        {
            xd(i, 2) = strip.points(i, 2);        // as OpenFOAM keeps them
        }

        SCOPED_TRACE("angle " + std::to_string(angles[a]));
        const std::vector<rbfq::RigidMotion> m = rbfq::boundaryMotions(s, xd, &k);
        expectRigid(m, strip.points, xd, R, t);

        for (int i = 0; i < s.size(); ++i)
        {
            EXPECT_EQ(m[i].rotation.x(), 0.0);
            EXPECT_EQ(m[i].rotation.y(), 0.0);
            EXPECT_EQ(m[i].translation.z(), 0.0);
        }
        // Front and back points of a column: identical motions
        for (int i = 0; i < strip.n; ++i)
        {
            const rbfq::RigidMotion& f = m[i];
            const rbfq::RigidMotion& b = m[strip.n + i];
            EXPECT_EQ(f.rotation.coeffs(), b.rotation.coeffs());
            EXPECT_EQ(f.translation, b.translation);
        }
    }
}


TEST(BoundaryMotions, ErrorsAreThrown)
{
    const Strip strip(8, 0.1);
    const rbfq::BoundarySurface s(strip.points, strip.faces);
    EXPECT_THROW(rbfq::boundaryMotions(s, rbfq::PointArray(3, 3)), rbfq::InputError);
    const rbfq::Vec3 zero(0, 0, 0);
    EXPECT_THROW(rbfq::boundaryMotions(s, strip.points, &zero), rbfq::InputError);
}
