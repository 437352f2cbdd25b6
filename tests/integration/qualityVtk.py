#!/usr/bin/env python3
"""The core's shape metric against VTK's vtkMeshQuality shape measure.

Usage: qualityVtk.py path/to/qualityVtkCli

Random cells, from nearly ideal to badly distorted and inverted:
  - triangles and tetrahedra: f_shape must equal VTK's shape measure (the
    same formula, Knupp's): |difference| < 1e-9;
  - quadrilaterals and hexahedra: VTK (Verdict) takes the minimum of the
    corner shapes, the core their harmonic mean (Knupp's definition, see
    src/core/quality/MeshQuality.H).  They must agree on parallelograms and
    parallelepipeds (all corners alike), and VTK's value may never be above
    the core's.
Prints SKIP and exits 0 when the vtk module is not importable.
"""

import random
import subprocess
import sys

try:
    import vtk
except ImportError:
    print("SKIP: no python vtk module (Debian: apt-get install python3-vtk9)")
    sys.exit(0)

TOL = 1e-9
rng = random.Random(20240501)


def vtk_shapes(cell_type, cells):
    """VTK's shape measure of each cell (lists of (x, y, z))"""
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    n = 0
    ids_per_cell = []
    for c in cells:
        ids = []
        for p in c:
            points.InsertNextPoint(*p)
            ids.append(n)
            n += 1
        ids_per_cell.append(ids)
    grid.SetPoints(points)
    for ids in ids_per_cell:
        idl = vtk.vtkIdList()
        for i in ids:
            idl.InsertNextId(i)
        grid.InsertNextCell(cell_type, idl)

    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    q.SetTriangleQualityMeasureToShape()
    q.SetQuadQualityMeasureToShape()
    q.SetTetQualityMeasureToShape()
    q.SetHexQualityMeasureToShape()
    q.Update()
    arr = q.GetOutput().GetCellData().GetArray("Quality")
    return [arr.GetValue(i) for i in range(arr.GetNumberOfTuples())]


def core_shapes(cli, kind, cells):
    text = "".join(
        kind + " " + " ".join("%.17g %.17g %.17g" % p for p in c) + "\n"
        for c in cells
    )
    out = subprocess.run(
        [cli], input=text, capture_output=True, text=True, check=True
    ).stdout.split()
    return [float(v) for v in out]


def jitter(cell, h):
    return [tuple(x + rng.uniform(-h, h) for x in p) for p in cell]


def affine(cell):
    """A random affine map (any orientation-preserving linear part)"""
    while True:
        m = [[rng.uniform(-2, 2) for _ in range(3)] for _ in range(3)]
        det = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
               - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
               + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
        if abs(det) > 0.1:
            break
    if det < 0:
        m[0] = [-v for v in m[0]]
    t = [rng.uniform(-5, 5) for _ in range(3)]
    return [tuple(sum(m[i][j] * p[j] for j in range(3)) + t[i]
                  for i in range(3)) for p in cell]


def rotate_plane(cell):
    """A random rigid rotation (keeps planar cells planar)"""
    import math
    a, b, c = (rng.uniform(0, 2 * math.pi) for _ in range(3))
    ca, sa, cb, sb, cc, sc = (math.cos(a), math.sin(a), math.cos(b),
                              math.sin(b), math.cos(c), math.sin(c))
    rz = [[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]]
    ry = [[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]]
    rx = [[1, 0, 0], [0, cc, -sc], [0, sc, cc]]

    def mul(m, p):
        return tuple(sum(m[i][j] * p[j] for j in range(3)) for i in range(3))
    return [mul(rx, mul(ry, mul(rz, p))) for p in cell]


def compare_equal(name, ours, theirs, failures):
    worst = max(abs(a - b) for a, b in zip(ours, theirs))
    print("  %-34s %5d cells, max |core - vtk| = %.2e"
          % (name, len(ours), worst))
    if len(ours) != len(theirs) or worst > TOL:
        failures.append(name)


def main():
    cli = sys.argv[1]
    failures = []
    s3 = 3 ** 0.5

    # Triangles: equilateral, jittered, random, in any plane
    tri0 = [(0, 0, 0), (1, 0, 0), (0.5, s3 / 2, 0)]
    tris = [rotate_plane(jitter(tri0, h))
            for h in (0, 0.05, 0.2, 0.5, 1.0) for _ in range(200)]
    tris += [[tuple(rng.uniform(-1, 1) for _ in range(3)) for _ in range(3)]
             for _ in range(500)]
    compare_equal("triangles", core_shapes(cli, "tri", tris),
                  vtk_shapes(vtk.VTK_TRIANGLE, tris), failures)

    # Tetrahedra: equilateral, jittered, random (half of them inverted)
    tet0 = [(0, 0, 0), (1, 0, 0), (0.5, s3 / 2, 0),
            (0.5, s3 / 6, (2.0 / 3.0) ** 0.5)]
    tets = [jitter(tet0, h) for h in (0, 0.05, 0.2, 0.5, 1.0)
            for _ in range(200)]
    tets += [[tuple(rng.uniform(-1, 1) for _ in range(3)) for _ in range(4)]
             for _ in range(1000)]
    ours = core_shapes(cli, "tet", tets)
    if min(ours) < 0:
        print("  tetrahedra: KnuppMetrics and MeshQuality disagree")
        failures.append("tetrahedra (direct vs mesh)")
    compare_equal("tetrahedra", ours, vtk_shapes(vtk.VTK_TETRA, tets),
                  failures)
    print("  (%d of the tetrahedra inverted, shape 0 in both)"
          % sum(1 for v in ours if v == 0))

    # Parallelograms and parallelepipeds: all corners alike
    square = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    quads = []
    for _ in range(500):
        a = (rng.uniform(0.2, 2), 0, 0)
        b = (rng.uniform(-1, 1), rng.uniform(0.2, 2), 0)
        quads.append(rotate_plane(
            [(0, 0, 0), a, (a[0] + b[0], a[1] + b[1], 0), b]))
    compare_equal("parallelograms", core_shapes(cli, "quad", quads),
                  vtk_shapes(vtk.VTK_QUAD, quads), failures)

    cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
            (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    hexes = [affine(cube) for _ in range(500)]
    compare_equal("parallelepipeds", core_shapes(cli, "hex", hexes),
                  vtk_shapes(vtk.VTK_HEXAHEDRON, hexes), failures)

    # General ones: VTK's minimum never above the core's harmonic mean
    quads = [rotate_plane([(x + rng.uniform(-h, h), y + rng.uniform(-h, h),
                            0) for (x, y, _) in square])
             for h in (0.1, 0.3, 0.6) for _ in range(300)]
    hexes = [jitter(cube, h) for h in (0.1, 0.3, 0.6) for _ in range(300)]
    for name, kind, ctype, cells in (
            ("quadrilaterals", "quad", vtk.VTK_QUAD, quads),
            ("hexahedra", "hex", vtk.VTK_HEXAHEDRON, hexes)):
        ours = core_shapes(cli, kind, cells)
        theirs = vtk_shapes(ctype, cells)
        bad = sum(1 for a, b in zip(ours, theirs) if b > a + TOL)
        # VTK's minimum over the corners is 0 for a cell with a flat or
        # concave corner; ours is then the tetrahedral decomposition's,
        # positive while the cell is valid: zero in ours implies zero in VTK
        zero = sum(1 for a, b in zip(ours, theirs) if a == 0 and b != 0)
        print("  %-34s %5d cells, vtk > core: %d, zero in core only: %d"
              % (name + " (vtk min <= core)", len(ours), bad, zero))
        if bad or zero:
            failures.append(name)

    if failures:
        print("FAIL: " + ", ".join(failures))
        return 1
    print("all shape comparisons with VTK passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
