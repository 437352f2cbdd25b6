#!/usr/bin/python3
"""The flappingWing mesh for gmsh: one NACA section in a circle of inlet and
outlet, one cell thick.

The section comes from the four-element airfoil's geometry code
(tutorials/fourElementAirfoil/airfoil.py: its NACA thickness and mean lines
and its blunt trailing edge), loaded from there, not copied.  The wing:

    NACA 0012 (-naca), chord 1, blunt trailing edge 0.01 thick (-te; one
    cell across it), pitch axis (the elastic axis of the springs) at 0.35
    chord behind the leading edge, placed at the origin: the leading edge
    at x = -0.35, the trailing edge at x = 0.65 when the incidence is 0;
    turned nose up by the incidence (-incidence, default 8 degrees) about
    the origin.  The flow comes from -x.

The circle (radius 15, -radius) is split at x = 0: its upstream half is the
patch inlet, its downstream half outlet.  Triangles graded from wallSize at
the wing to outerSize at the circle, extruded to one layer of prisms in z
from -0.5 to 0.5 (unit span: the forces are per unit span).

Usage
    wing.py [-o FILE.geo] [-naca 0012] [-incidence DEG] [-te T] [-radius R]

    The .geo takes gmsh -setnumber meshScale S (every size times S;
    Allrun -coarse uses 2) and the other sizes at its top.
"""

import argparse
import importlib.util
import os
import sys


def airfoil_module():
    """tutorials/fourElementAirfoil/airfoil.py as a module: next to this
    tutorial, or in the project named by RBFQ_PROJECT_DIR (a copy of this
    case elsewhere, as the integration tests make)."""
    here = os.path.dirname(os.path.abspath(__file__))
    places = [os.path.join(here, "..", "fourElementAirfoil")]
    if os.environ.get("RBFQ_PROJECT_DIR"):
        places.append(os.path.join(os.environ["RBFQ_PROJECT_DIR"],
                                   "tutorials", "fourElementAirfoil"))
    for place in places:
        path = os.path.join(place, "airfoil.py")
        if os.path.isfile(path):
            spec = importlib.util.spec_from_file_location("airfoil", path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            return module
    sys.exit("wing.py: cannot find tutorials/fourElementAirfoil/airfoil.py"
             " (set RBFQ_PROJECT_DIR to the project's top directory)")


PIVOT = 0.35            # pitch axis, chords behind the leading edge
THICKNESS = 1.0         # z extent (one cell): unit span


def outline(naca, te, incidence):
    """The wing's outline, upper trailing edge -> leading edge -> lower
    trailing edge, pitch axis at the origin, nose up by incidence."""
    airfoil = airfoil_module()
    # section() thickens the trailing edge to the module's TRAILING_EDGE
    airfoil.TRAILING_EDGE = te
    unit = airfoil.section(naca, 1.0)
    placed = airfoil.place(unit, 1.0, -PIVOT, 0.0)
    # nose up: clockwise about +z (the leading edge is upstream, at -x)
    return airfoil.rotate(placed, (0.0, 0.0), -incidence)


GEO_HEAD = """\
// ---------------------------------------------------------------------------
// %(name)s: a NACA %(naca)s wing in a circle of inlet and outlet, one cell
// thick.  Written by wing.py (tutorials/flappingWing): edit that, not this.
//
// Chord 1, pitch axis at the origin (%(pivot)g chord behind the leading
// edge), nose up by %(incidence)g degrees, blunt trailing edge %(te)g thick.
// Triangles graded from wallSize at the wing (the trailing edge one cell
// across) to outerSize at the circle of radius %(radius)g,
// extruded to one layer of prisms in z.
//
// Physical groups (the OpenFOAM patches and the cell zone):
//     wing           the wing's wall
//     inlet          the upstream half of the circle (x < 0)
//     outlet         the downstream half (x > 0)
//     frontAndBack   both z faces
//     domain         the volume
//
// Usage
//     gmsh -3 -format msh22 [-setnumber meshScale S] %(name)s -o airfoil.msh
// ---------------------------------------------------------------------------

If (!Exists(meshScale))   meshScale = 1;      EndIf
If (!Exists(wallSize))    wallSize = 0.01;    EndIf  // at the wing
If (!Exists(outerSize))   outerSize = 1.0;    EndIf  // at the circle
If (!Exists(wallLayer))   wallLayer = 0.02;   EndIf  // wallSize up to here
If (!Exists(growth))      growth = 0.08;      EndIf  // size growth per unit distance

hWall  = wallSize*meshScale;
hOuter = outerSize*meshScale;
thickness = %(thickness)g;
z0 = -0.5*thickness;
"""


def geo(name, naca, te, incidence, radius):
    shape = outline(naca, te, incidence)
    lines = [GEO_HEAD % {
        "name": name, "naca": naca, "pivot": PIVOT, "incidence": incidence,
        "te": te, "radius": radius, "thickness": THICKNESS}]
    out = lines.append

    # The far boundary: four quarter arcs (gmsh arcs are below half a
    # turn), named by the patch each becomes and where it lies
    arcs = (("outletUpper", 0), ("inletUpper", 1), ("inletLower", 2),
            ("outletLower", 3))
    out("// The far boundary, counter-clockwise from +x")
    out("centre = newp; Point(centre) = {0, 0, z0, hOuter};")
    for k, (x, y) in enumerate(((radius, 0), (0, radius), (-radius, 0),
                                (0, -radius))):
        out("q%d = newp; Point(q%d) = {%.12g, %.12g, z0, hOuter};"
            % (k, k, x, y))
    for name, k in arcs:
        out("%s = newl; Circle(%s) = {q%d, centre, q%d};"
            % (name, name, k, (k + 1) % 4))
    out("outerLoop = newll; Curve Loop(outerLoop) = {%s};\n"
        % ", ".join(name for name, _ in arcs))

    out("// The wing: a spline from the upper trailing edge round the leading")
    out("// edge to the lower one, and the blunt trailing-edge face")
    out("w[] = {};")
    for x, y in shape:
        out("p = newp; Point(p) = {%.10f, %.10f, z0}; w[] += p;" % (x, y))
    out("wingWall = newl; Spline(wingWall) = {w[]};")
    out("wingTE = newl; Line(wingTE) = {w[#w[] - 1], w[0]};")
    out("wingLoop = newll; Curve Loop(wingLoop) = {wingWall, wingTE};")
    out("")

    out("plane = news; Plane Surface(plane) = {outerLoop, wingLoop};\n")

    out("// Mesh size: hWall up to wallLayer from the wing, then growing")
    out("// linearly with the distance (growth) up to hOuter.  The blunt")
    out("// trailing edge is one cell across (no finer cells there: they")
    out("// would set the Courant number of the pitching wing)")
    out("Field[1] = Distance;")
    out("Field[1].CurvesList = {wingWall, wingTE};")
    out("Field[1].NumPointsPerCurve = 400;")
    out("Field[2] = MathEval;")
    out('Field[2].F = Sprintf("Min(%g, %g + %g*Max(F1 - %g, 0))", '
        "hOuter, hWall, growth*meshScale, wallLayer*meshScale);")
    out("Background Field = 2;\n")
    out("Mesh.MeshSizeFromPoints = 0;")
    out("Mesh.MeshSizeFromCurvature = 0;")
    out("Mesh.MeshSizeExtendFromBoundary = 0;")
    out("Mesh.Algorithm = 6;  // Frontal-Delaunay\n")

    out("// One layer of prisms in z: ext[0] the top, ext[1] the volume,")
    out("// ext[2..] the sides in loop order (outletUpper, inletUpper,")
    out("// inletLower, outletLower, then the wing's wall and trailing edge)")
    out("ext[] = Extrude {0, 0, thickness} "
        "{ Surface{plane}; Layers{1}; Recombine; };")
    out('Physical Surface("outlet") = {ext[2], ext[5]};')
    out('Physical Surface("inlet") = {ext[3], ext[4]};')
    out('Physical Surface("wing") = {ext[6], ext[7]};')
    out('Physical Surface("frontAndBack") = {plane, ext[0]};')
    out('Physical Volume("domain") = {ext[1]};')
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="\n".join(__doc__.splitlines()[1:]))
    ap.add_argument("-o", default="airfoil.geo", help="the .geo to write")
    ap.add_argument("-naca", default="0012", help="a 4-digit NACA section")
    ap.add_argument("-incidence", type=float, default=8.0,
                    help="nose up, degrees (default 8)")
    ap.add_argument("-te", type=float, default=0.01,
                    help="trailing-edge thickness (default 0.01)")
    ap.add_argument("-radius", type=float, default=15.0,
                    help="radius of the far boundary (default 15)")
    a = ap.parse_args()
    if len(a.naca) != 4 or not a.naca.isdigit():
        ap.error("-naca: four digits, e.g. 0012")
    if not 0 < a.te < 0.05:
        ap.error("-te: between 0 and 0.05")
    text = geo(os.path.basename(a.o), a.naca, a.te, a.incidence, a.radius)
    with open(a.o, "w") as f:
        f.write(text)
    print("NACA %s, incidence %g, trailing edge %g, radius %g -> %s"
          % (a.naca, a.incidence, a.te, a.radius, a.o))
    return 0


if __name__ == "__main__":
    sys.exit(main())
