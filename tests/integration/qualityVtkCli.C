// qualityVtkCli: the core's shape metric of single cells, one per input line,
// for tests/integration/qualityVtk.py to compare with VTK's vtkMeshQuality.
//
// Input lines (stdin): a kind, then the cell's points x y z, in VTK's order:
//     tri  3 points     (measured in its own plane: never inverted)
//     quad 4 points     (planar, counter-clockwise about its own normal)
//     tet  4 points     (VTK_TETRA: positive when (p1-p0)x(p2-p0).(p3-p0) > 0)
//     hex  8 points     (VTK_HEXAHEDRON = OpenFOAM's hex point order)
// Output: f_shape of each line, one per line, %.17g.
//
// The quadrilateral and the hexahedron go through rbfq::MeshQuality (a
// one-cell mesh: the 2D cell extruded along the quadrilateral's normal), the
// triangle and the tetrahedron through rbfq::KnuppMetrics and MeshQuality.

#include "KnuppMetrics.H"
#include "MeshConnectivity.H"
#include "MeshQuality.H"

#include <Eigen/Geometry>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

//- One cell given by its outward faces, as a connectivity
rbfq::MeshConnectivity oneCell
(
    const int nPoints,
    const std::vector<std::vector<int>>& faces
)
{
    std::vector<int> start(1, 0), pts, own;
    for (const std::vector<int>& f : faces)
    {
        pts.insert(pts.end(), f.begin(), f.end());
        start.push_back(static_cast<int>(pts.size()));
        own.push_back(0);
    }
    return rbfq::MeshConnectivity(nPoints, 1, start, pts, own, {});
}


//- f_shape of one cell of the mesh, for its own points as reference
double shapeOf(rbfq::MeshConnectivity conn, const rbfq::PointArray& p)
{
    const rbfq::MeshQuality q(conn, p);
    rbfq::MeshQuality::Values v;
    q.evaluate(p, v);
    return v.shape[0];
}

} // End anonymous namespace


int main()
{
    std::string line;
    while (std::getline(std::cin, line))
    {
        std::istringstream is(line);
        std::string kind;
        if (!(is >> kind))
        {
            continue;
        }
        std::vector<rbfq::Vec3> x;
        double a, b, c;
        while (is >> a >> b >> c)
        {
            x.push_back(rbfq::Vec3(a, b, c));
        }

        double f = -1;
        if (kind == "tri" && x.size() == 3)
        {
            const rbfq::Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]);
            f = rbfq::KnuppMetrics::triangleShape(x[0], x[1], x[2], n);
        }
        else if (kind == "tet" && x.size() == 4)
        {
            rbfq::PointArray p(4, 3);
            for (int i = 0; i < 4; ++i)
            {
                p.row(i) = x[i].transpose();
            }
            const double direct =
                rbfq::KnuppMetrics::tetShape(x[0], x[1], x[2], x[3]);
            // Faces outward for the positive orientation; a negative tet
            // is then inverted for MeshQuality as well
            const double viaMesh = shapeOf
            (
                oneCell(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}), p
            );
            f = (std::abs(direct - viaMesh) < 1e-12) ? direct : -2;
        }
        else if (kind == "quad" && x.size() == 4)
        {
            // Extrude along the normal into a one-cell-thick 2D cell
            const rbfq::Vec3 n =
                ((x[2] - x[0]).cross(x[3] - x[1])).normalized();
            rbfq::PointArray p(8, 3);
            for (int i = 0; i < 4; ++i)
            {
                p.row(i) = x[i].transpose();
                p.row(i + 4) = (x[i] - n).transpose();
            }
            rbfq::MeshConnectivity conn = oneCell
            (
                8,
                {
                    {0, 1, 2, 3}, {4, 7, 6, 5},
                    {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}
                }
            );
            conn.setPlaneFaces({0});
            f = shapeOf(conn, p);
        }
        else if (kind == "hex" && x.size() == 8)
        {
            rbfq::PointArray p(8, 3);
            for (int i = 0; i < 8; ++i)
            {
                p.row(i) = x[i].transpose();
            }
            f = shapeOf
            (
                oneCell
                (
                    8,
                    {
                        {0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                        {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}
                    }
                ),
                p
            );
        }
        else
        {
            std::cerr << "qualityVtkCli: bad line: " << line << std::endl;
            return 1;
        }
        std::printf("%.17g\n", f);
    }
    return 0;
}
