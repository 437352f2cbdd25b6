#!/usr/bin/python3
"""A four-element high-lift airfoil (slat, main element, two flaps) for gmsh.

Writes a gmsh .geo file: the four elements inside a fixed circle, meshed with
triangles graded to the walls and extruded one cell thick in z, the way
tutorials/sycamoreLeaf/leaf.geo is (see that file for the extrusion and the
physical groups).  Used by tutorials/fourElementAirfoil (the whole airfoil
turns) and tutorials/slatsAndFlaps (slat and flaps deflect about their hinges).

The sections are standard published NACA sections (NACA Report 460 for the
4-digit thickness and mean lines, Report 537 for the 230 5-digit mean line),
each with its trailing edge thickened linearly to TRAILING_EDGE (0.003, a
blunt face one cell across; see below):

    slat   NACA 6412, chord 0.15
    main   NACA 23012, chord 0.57
    flap1  NACA 4412, chord 0.20
    flap2  NACA 4410, chord 0.13

All chord lines are parallel to x (no deflection: the reference position of
slatsAndFlaps).  The slat's trailing edge overlaps the main element's leading
edge by 2 % of the total chord, each flap's leading edge the trailing edge of
the element ahead of it by 1.5 % and 1 %; each element is placed vertically so
that its gap (the smallest distance to the element ahead of or behind it) is
1.5 % of the total chord.  The total chord, from the slat's leading edge to
flap2's trailing edge, is 1, from x = -0.5 to x = 0.5.

The hinges of slatsAndFlaps (HINGE below; printed with -info, with the
smallest gaps on the way to the deflections, up and down, and where the
parts would touch if they went on):

    slat   below the main element's nose, 0.04 behind and 0.08 below the
           slat's trailing edge (the centre of its track)
    flap1  below flap1, 0.02 behind and 0.06 below the main element's
           trailing edge
    flap2  midway between flap1's hinge and the slot under flap1's trailing
           edge: turning twice as fast as flap1, it moves at the slot as
           flap1 does (to first order), as if it were hinged on flap1

and of its carried variant (slatsAndFlaps' Allrun -carried), where flap2
is carried by flap1 and turns about a hinge of its own on flap1:

    flap2  (carried) 0.02 behind and 0.06 below flap1's trailing edge, as
           flap1's hinge is placed against the main element's, in the
           reference position (it moves with flap1)

Usage
    airfoil.py [-o FILE.geo] [-info]

    -o FILE   write the .geo to FILE (default: airfoil.geo)
    -info     print the geometry (elements, gaps, hinges, the gaps on the
              way to the slatsAndFlaps deflections) instead of writing the
              .geo (about a minute)

    The .geo takes gmsh -setnumber meshScale S (default 1: about 25k
    cells; Allrun -coarse uses 3) and the other sizes at its top.
"""

import math
import sys

import numpy as np

# The elements: name, NACA designation, chord; the placement follows ----------

CHORD = {"slat": 0.15, "main": 0.57, "flap1": 0.20, "flap2": 0.13}
SECTION = {"slat": "6412", "main": "23012", "flap1": "4412", "flap2": "4410"}
ORDER = ["slat", "main", "flap1", "flap2"]    # front to back

SLAT_OVERLAP = 0.02     # slat TE aft of the main LE
FLAP1_OVERLAP = 0.015   # flap1 LE ahead of the main TE
FLAP2_OVERLAP = 0.01    # flap2 LE ahead of flap1's TE
GAP = 0.015             # smallest distance between neighbours

# slatsAndFlaps: the deflections (degrees, down: slat nose down, flaps
# trailing edge down), their sense of rotation about +z (down), the hinges
# relative to the trailing edge ahead of them (the slat's own)
SETTING = {"slat": 25.0, "flap1": 20.0, "flap2": 40.0}
DOWN = {"slat": 1, "flap1": -1, "flap2": -1}
HINGE = {"slat": (0.04, -0.08), "flap1": (0.02, -0.06),
         "flap2Carried": (0.02, -0.06)}
# The carried variant: flap1 at its rate, flap2 turning against flap1 at the
# same rate (its deflection is the sum of the two)
CARRIED = {"flap1": 20.0, "flap2Carried": 20.0}

N_SIDE = 120            # points per surface (cosine spaced)

# Thickness of every blunt trailing edge (one cell across).  The RBF system's
# conditioning is set by the closest two boundary points: with the thesis's
# supportRadius 10, the standard NACA trailing edges (0.0003 thick on flap2)
# make it numerically singular (condition estimate 2e14); 0.003, about the
# wall cell size, keeps it near 1e11.
TRAILING_EDGE = 0.003

OUTER_RADIUS = 20.0
THICKNESS = 0.02        # z extent (one cell)


# NACA sections ----------------------------------------------------------------

def thickness(x, t, te=None):
    """NACA 4-digit half thickness at x (0..1); with te, the trailing edge
    thickened (or thinned) linearly to a total thickness te."""
    def yt(x):
        return 5*t*(0.2969*math.sqrt(x) - 0.1260*x - 0.3516*x**2
                    + 0.2843*x**3 - 0.1015*x**4)
    return yt(x) if te is None else yt(x) + x*(0.5*te - yt(1.0))


def camber(x, designation):
    """Mean line height and slope at x for a 4-digit or a 230 5-digit."""
    if len(designation) == 4:
        m = int(designation[0])/100
        p = int(designation[1])/10
        if m == 0:
            return 0.0, 0.0
        if x < p:
            return m/p**2*(2*p*x - x*x), 2*m/p**2*(p - x)
        return (m/(1 - p)**2*(1 - 2*p + 2*p*x - x*x),
                2*m/(1 - p)**2*(p - x))
    if designation[:3] == "230":
        r, k1 = 0.2025, 15.957          # Report 537: p = 0.15
        if x < r:
            return (k1/6*(x**3 - 3*r*x*x + r*r*(3 - r)*x),
                    k1/6*(3*x*x - 6*r*x + r*r*(3 - r)))
        return k1*r**3/6*(1 - x), -k1*r**3/6
    raise ValueError("unknown section NACA " + designation)


def section(designation, chord, n=N_SIDE):
    """Outline in unit chord: upper TE -> LE -> lower TE (n + 1 + n points),
    trailing edge TRAILING_EDGE/chord thick."""
    t = int(designation[-2:])/100
    xs = [0.5*(1 - math.cos(math.pi*i/n)) for i in range(n + 1)]
    upper, lower = [], []
    for x in xs:
        yc, dyc = camber(x, designation)
        yt = thickness(x, t, TRAILING_EDGE/chord)
        th = math.atan(dyc)
        upper.append((x - yt*math.sin(th), yc + yt*math.cos(th)))
        lower.append((x + yt*math.sin(th), yc - yt*math.cos(th)))
    return upper[::-1] + lower[1:]


# Geometry helpers ---------------------------------------------------------------

def place(outline, chord, x0, y0):
    return [(x0 + chord*x, y0 + chord*y) for x, y in outline]


def rotate(points, origin, degrees):
    """Turn points about origin, positive counter-clockwise (about +z)."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    ox, oy = origin
    return [(ox + c*(x - ox) - s*(y - oy), oy + s*(x - ox) + c*(y - oy))
            for x, y in points]


def inside(points, poly):
    """Which of points lie inside the closed polygon poly (ray casting)."""
    x, y = points[:, 0:1], points[:, 1:2]
    x1, y1 = poly[:, 0], poly[:, 1]
    x2, y2 = np.roll(x1, -1), np.roll(y1, -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = ((y1 > y) != (y2 > y)) & (x < x1 + (y - y1)*(x2 - x1)/(y2 - y1))
    return cross.sum(axis=1) % 2 == 1


def distance(a, b):
    """Smallest distance between two closed outlines (vertices of each to
    the edges of the other), negative if they overlap."""
    a, b = np.asarray(a), np.asarray(b)
    if inside(a, b).any() or inside(b, a).any():
        return -1.0
    d = math.inf
    for p, q in ((a, b), (b, a)):
        q0 = q
        e = np.roll(q, -1, axis=0) - q0
        v = p[:, None, :] - q0[None, :, :]
        f = np.clip((v*e).sum(-1)/(e*e).sum(-1), 0, 1)
        d = min(d, np.sqrt(((v - f[..., None]*e)**2).sum(-1)).min())
    return float(d)


def solve_height(fixed, make, y_lo, y_hi, gap):
    """The height y with distance(fixed, make(y)) == gap (bisection; the
    distance grows with y - y_lo)."""
    for _ in range(40):
        y = 0.5*(y_lo + y_hi)
        if distance(fixed, make(y)) < gap:
            y_lo = y
        else:
            y_hi = y
    return 0.5*(y_lo + y_hi)


def build():
    """The four outlines, their trailing-edge and leading-edge points, the
    hinges."""
    unit = {k: section(SECTION[k], CHORD[k]) for k in ORDER}
    c = CHORD

    # Along x: total chord 1 from x = -0.5
    x_main = -0.5 + c["slat"] - SLAT_OVERLAP
    x_slat = x_main + SLAT_OVERLAP - c["slat"]
    x_flap1 = x_main + c["main"] - FLAP1_OVERLAP
    x_flap2 = x_flap1 + c["flap1"] - FLAP2_OVERLAP

    main = place(unit["main"], c["main"], x_main, 0.0)
    # The slat above the main element's nose, the flaps below the trailing
    # edge ahead of them
    y_slat = solve_height(
        main, lambda y: place(unit["slat"], c["slat"], x_slat, y),
        0.0, 0.2, GAP)
    slat = place(unit["slat"], c["slat"], x_slat, y_slat)
    y_flap1 = -solve_height(
        main, lambda y: place(unit["flap1"], c["flap1"], x_flap1, -y),
        -0.05, 0.2, GAP)
    flap1 = place(unit["flap1"], c["flap1"], x_flap1, y_flap1)
    y_flap2 = -solve_height(
        flap1, lambda y: place(unit["flap2"], c["flap2"], x_flap2, -y),
        -y_flap1 - 0.05, -y_flap1 + 0.2, GAP)
    flap2 = place(unit["flap2"], c["flap2"], x_flap2, y_flap2)

    shapes = {"slat": slat, "main": main, "flap1": flap1, "flap2": flap2}

    # Hinges: below and behind the trailing edge ahead (for the slat, its
    # own), where the gaps stay open both up and down (airfoil.py -info)
    def te(shape):
        return (0.5*(shape[0][0] + shape[-1][0]),
                0.5*(shape[0][1] + shape[-1][1]))

    hinge = {}
    for k, ahead in (("slat", slat), ("flap1", main)):
        hinge[k] = (te(ahead)[0] + HINGE[k][0], te(ahead)[1] + HINGE[k][1])
    # flap2 turns twice as fast as flap1: about the midpoint between flap1's
    # hinge and the slot (half a gap below flap1's trailing edge), the two
    # sides of the slot move alike (to first order in the angle), as if
    # flap2 were hinged on flap1
    slot = (te(flap1)[0], te(flap1)[1] - 0.5*GAP)
    hinge["flap2"] = (0.5*(hinge["flap1"][0] + slot[0]),
                      0.5*(hinge["flap1"][1] + slot[1]))
    # The carried variant's own hinge of flap2, on flap1
    hinge["flap2Carried"] = (te(flap1)[0] + HINGE["flap2Carried"][0],
                             te(flap1)[1] + HINGE["flap2Carried"][1])
    return shapes, hinge


def deflected(shapes, hinge, angles):
    """The outlines with the parts deflected by angles (degrees, down)."""
    out = dict(shapes)
    for k, a in angles.items():
        out[k] = rotate(shapes[k], hinge[k], DOWN[k]*a)
    return out


def info():
    shapes, hinge = build()
    print("Elements (section, chord, leading edge, trailing edge):")
    for k in ORDER:
        s = shapes[k]
        le = min(s)
        te = (0.5*(s[0][0] + s[-1][0]), 0.5*(s[0][1] + s[-1][1]))
        print("  %-6s NACA %-5s chord %.3f  LE (%.4f %.4f)  TE (%.4f %.4f)"
              "  TE thickness %.5f"
              % (k, SECTION[k], CHORD[k], le[0], le[1], te[0], te[1],
                 math.dist(s[0], s[-1])))
    print("Gaps: slat-main %.4f  main-flap1 %.4f  flap1-flap2 %.4f"
          % (distance(shapes["slat"], shapes["main"]),
             distance(shapes["main"], shapes["flap1"]),
             distance(shapes["flap1"], shapes["flap2"])))
    print("Hinges:")
    for k in SETTING:
        print("  %-6s (%.6f %.6f 0)" % (k, hinge[k][0], hinge[k][1]))
    print("  flap2, carried by flap1 (Allrun -carried): its own hinge"
          " (%.6f %.6f 0)" % hinge["flap2Carried"])
    # As slatsAndFlaps moves them: all together, the largest setting at
    # 1 degree per step, the others in proportion
    steps = int(max(SETTING.values()))
    pairs = (("slat", "main"), ("main", "flap1"), ("flap1", "flap2"))
    for sign, name in ((1, "down"), (-1, "up")):
        smallest = {p: math.inf for p in pairs}
        touch = None
        i = 0
        while touch is None and i < 4*steps:
            i += 1
            d = deflected(shapes, hinge, {k: sign*a*i/steps
                                          for k, a in SETTING.items()})
            for p in pairs:
                g = distance(d[p[0]], d[p[1]])
                if i <= steps:
                    smallest[p] = min(smallest[p], g)
                if g <= 0:
                    touch = (i, p)
        print("Smallest gaps on the way %s: %s" % (name, "  ".join(
            "%s-%s %.4f" % (p + (smallest[p],)) for p in pairs)))
        if touch:
            print("  going on: %s-%s touch at step %d (%s)"
                  % (touch[1] + (touch[0], ", ".join(
                      "%s %.1f" % (k, a*touch[0]/steps)
                      for k, a in SETTING.items()))))
    # The carried variant: flap2 turned about its own hinge, then carried
    # by flap1's turn about flap1's hinge; the slot between the two flaps
    for sign, name in ((1, "down"), (-1, "up")):
        gaps = []
        while len(gaps) < 4*steps and (not gaps or gaps[-1] > 0):
            i = len(gaps) + 1
            a1 = DOWN["flap1"]*sign*CARRIED["flap1"]*i/steps
            a2 = DOWN["flap2"]*sign*CARRIED["flap2Carried"]*i/steps
            f1 = rotate(shapes["flap1"], hinge["flap1"], a1)
            f2 = rotate(rotate(shapes["flap2"], hinge["flap2Carried"], a2),
                        hinge["flap1"], a1)
            gaps.append(distance(f1, f2))
        print("Carried flap2, the flap1-flap2 slot on the way %s: smallest"
              " %.4f to the setting; %s" % (name, min(gaps[:steps]),
              "going on: touch at step %d" % len(gaps) if gaps[-1] <= 0
              else "%.4f to step %d" % (min(gaps), len(gaps))))


# The .geo ---------------------------------------------------------------------

GEO_HEAD = """\
// ---------------------------------------------------------------------------
// %(name)s: a four-element airfoil inside a fixed circle, one cell thick
//
// Written by airfoil.py (tutorials/fourElementAirfoil): edit that, not this.
// Sections: slat NACA 6412, main NACA 23012, flap1 NACA 4412, flap2
// NACA 4410; total chord 1 from x = -0.5 to 0.5, gaps %(gap)g.
// Hinges of slatsAndFlaps:%(hinges)s
//
// Triangles graded from wallSize at the walls (finer at the blunt trailing
// edges, which get one cell across) to outerSize at the circle
// of radius outerRadius, extruded to one layer of prisms in z.
//
// Physical groups (the OpenFOAM patches and the cell zone):
//     slat, main, flap1, flap2   the walls of the elements
//     outer                      the side surface of the circle
//     frontAndBack               both z faces
//     domain                     the volume
//
// Usage
//     gmsh -3 -format msh22 [-setnumber meshScale S] %(name)s -o airfoil.msh
//
//     meshScale (default 1) multiplies every mesh size; 3 gives the coarse
//     variant (Allrun -coarse).
// ---------------------------------------------------------------------------

If (!Exists(meshScale))   meshScale = 1;      EndIf
If (!Exists(wallSize))    wallSize = 0.005;   EndIf  // at the walls
If (!Exists(outerSize))   outerSize = 1.6;    EndIf  // at the circle
If (!Exists(wallLayer))   wallLayer = 0.004;  EndIf  // wallSize up to here
If (!Exists(edgeGrowth))  edgeGrowth = 0.15;  EndIf  // size growth off the trailing edges

hWall  = wallSize*meshScale;
hOuter = outerSize*meshScale;
outerRadius = %(radius)g;
thickness = %(thickness)g;
z0 = -0.5*thickness;
"""


def geo(name):
    shapes, hinge = build()
    lines = [GEO_HEAD % {
        "name": name, "gap": GAP, "radius": OUTER_RADIUS,
        "thickness": THICKNESS,
        "hinges": "".join("\n//     %-6s (%.6f %.6f 0)" % (k, *hinge[k])
                          for k in SETTING)}]
    out = lines.append

    # The circle
    out("// The circle\n")
    out("pc = newp; Point(pc) = {0, 0, z0, hOuter};")
    out("For j In {0:3}")
    out("    po[j] = newp;")
    out("    Point(po[j]) = {outerRadius*Cos(j*Pi/2), "
        "outerRadius*Sin(j*Pi/2), z0, hOuter};")
    out("EndFor")
    out("For j In {0:3}")
    out("    co[j] = newl; Circle(co[j]) = {po[j], pc, po[(j + 1) % 4]};")
    out("EndFor")
    out("loops[] = {newll};")
    out("Curve Loop(loops[0]) = {co[0], co[1], co[2], co[3]};\n")

    # The elements: a spline from the upper trailing edge round the leading
    # edge to the lower one, and a straight trailing-edge face
    for k in ORDER:
        s = shapes[k]
        t_te = math.dist(s[0], s[-1])
        out("// %s: NACA %s, chord %g" % (k, SECTION[k], CHORD[k]))
        out("%s[] = {};" % k)
        for x, y in s:
            out("p = newp; Point(p) = {%.8f, %.8f, z0}; %s[] += p;"
                % (x, y, k))
        out("%sWall = newl; Spline(%sWall) = {%s[]};" % (k, k, k))
        out("%sTE = newl; Line(%sTE) = {%s[%d], %s[0]};"
            % (k, k, k, len(s) - 1, k))
        out("loops[] += newll; Curve Loop(loops[#loops[] - 1]) = "
            "{%sWall, %sTE};" % (k, k))
        # one cell across the blunt trailing edge, whatever meshScale
        out("%sSizeTE = Min(hWall, %.6f);\n" % (k, t_te))

    out("plane = news; Plane Surface(plane) = {loops[]};\n")

    # Mesh size fields
    walls = ", ".join("%sWall, %sTE" % (k, k) for k in ORDER)
    out("// Mesh size: graded from the walls, finer at the edges\n")
    out("Field[1] = Distance;")
    out("Field[1].CurvesList = {%s};" % walls)
    out("Field[1].NumPointsPerCurve = 500;")
    out("Field[2] = Threshold;")
    out("Field[2].InField = 1;")
    out("Field[2].SizeMin = hWall;")
    out("Field[2].SizeMax = hOuter;")
    out("Field[2].DistMin = wallLayer*meshScale;")
    out("Field[2].DistMax = outerRadius - 0.5;")
    f = 3
    fields = [2]
    for k in ORDER:
        for edge, pts in (("TE", "%s[0], %s[#%s[] - 1]" % (k, k, k)),):
            out("Field[%d] = Distance; Field[%d].PointsList = {%s};"
                % (f, f, pts))
            out("Field[%d] = Threshold; Field[%d].InField = %d;"
                % (f + 1, f + 1, f))
            out("Field[%d].SizeMin = %sSize%s; Field[%d].SizeMax = hWall;"
                % (f + 1, k, edge, f + 1))
            out("Field[%d].DistMin = 0; Field[%d].DistMax = "
                "(hWall - %sSize%s)/edgeGrowth;"
                % (f + 1, f + 1, k, edge))
            out("Field[%d].StopAtDistMax = 1;" % (f + 1))
            fields.append(f + 1)
            f += 2
    out("Field[%d] = Min; Field[%d].FieldsList = {%s};"
        % (f, f, ", ".join(map(str, fields))))
    out("Background Field = %d;\n" % f)
    out("Mesh.MeshSizeFromPoints = 0;")
    out("Mesh.MeshSizeFromCurvature = 0;")
    out("Mesh.MeshSizeExtendFromBoundary = 0;")
    out("Mesh.Algorithm = 6;  // Frontal-Delaunay\n")

    # Extrusion and physical groups
    out("// One layer of prisms in z: ext[0] the top, ext[1] the volume,")
    out("// ext[2..] the sides in loop order (circle, then each element's")
    out("// wall and trailing edge)")
    out("ext[] = Extrude {0, 0, thickness} "
        "{ Surface{plane}; Layers{1}; Recombine; };")
    out('Physical Surface("outer") = {ext[{2:5}]};')
    for i, k in enumerate(ORDER):
        out('Physical Surface("%s") = {ext[%d], ext[%d]};'
            % (k, 6 + 2*i, 7 + 2*i))
    out('Physical Surface("frontAndBack") = {plane, ext[0]};')
    out('Physical Volume("domain") = {ext[1]};')
    return "\n".join(lines) + "\n"


def main(argv):
    out = "airfoil.geo"
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "-o" and args:
            out = args.pop(0)
        elif a == "-info":
            info()
            return 0
        elif a in ("-h", "-help", "--help"):
            print(__doc__)
            return 0
        else:
            sys.stderr.write("airfoil.py: unknown option '%s'\n" % a)
            return 1
    text = geo(out.rsplit("/", 1)[-1])
    with open(out, "w") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
