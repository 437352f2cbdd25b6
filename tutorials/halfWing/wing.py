#!/usr/bin/env python3
"""Write the half-wing of tutorials/halfWing as an ASCII STL surface on stdout.

A NACA 0012 section (open trailing edge, 0.25 % thick), chord 1 at the root
tapering to 0.5 at the tip, span 1.5 along y, the leading edge swept back
0.3 over the span; the chord line at z = 0.35 (0.35 root chords above the
floor), the quarter chord of the root at x = 0.25.  The surface starts at
y = -0.1, beyond the symmetry plane y = 0, so that snappyHexMesh cuts the
root there; it is closed by flat caps at both ends.  The trailing edge's
two corners are joined by a strip of two triangles per section.

Usage: wing.py > constant/triSurface/wing.stl
"""
import math

SECTION_POINTS = 60     # per side, leading edge to trailing edge
SECTIONS = 33           # from y = -0.1 to the tip


def naca0012():
    """Upper side from the trailing edge to the leading edge, then the
    lower side back to the trailing edge: (x, z) for a unit chord."""
    def half_thickness(x):
        return 0.6*(0.2969*math.sqrt(x) - 0.126*x - 0.3516*x**2
                    + 0.2843*x**3 - 0.1015*x**4)
    xs = [0.5*(1 - math.cos(math.pi*i/(SECTION_POINTS - 1)))
          for i in range(SECTION_POINTS)]
    upper = [(x, half_thickness(x)) for x in reversed(xs)]
    lower = [(x, -half_thickness(x)) for x in xs[1:]]
    return upper + lower


def section(y, profile):
    """The section's points at span position y (the root's below y = 0)."""
    s = max(y, 0.0)/1.5
    chord = 1.0 - 0.5*s
    leading = 0.3*s
    return [(leading + chord*x, y, 0.35 + chord*z) for x, z in profile]


def main():
    profile = naca0012()
    n = len(profile)
    ys = [-0.1 + 1.6*k/(SECTIONS - 1) for k in range(SECTIONS)]
    rings = [section(y, profile) for y in ys]
    tris = []
    for a, b in zip(rings, rings[1:]):
        for i in range(n):
            j = (i + 1) % n     # the last pair closes the trailing edge
            tris.append((a[i], a[j], b[j]))
            tris.append((a[i], b[j], b[i]))
    for ring, outward_is_minus_y in ((rings[0], True), (rings[-1], False)):
        c = tuple(sum(p[k] for p in ring)/n for k in range(3))
        for i in range(n):
            j = (i + 1) % n
            tris.append((c, ring[j], ring[i]) if outward_is_minus_y
                        else (c, ring[i], ring[j]))

    out = ["solid wing"]
    for a, b, c in tris:
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        nrm = (u[1]*v[2] - u[2]*v[1], u[2]*v[0] - u[0]*v[2],
               u[0]*v[1] - u[1]*v[0])
        length = math.sqrt(sum(x*x for x in nrm)) or 1.0
        out.append(" facet normal %.6g %.6g %.6g" % tuple(x/length for x in nrm))
        out.append("  outer loop")
        for p in (a, b, c):
            out.append("   vertex %.9g %.9g %.9g" % p)
        out.append("  endloop")
        out.append(" endfacet")
    out.append("endsolid wing")
    print("\n".join(out))


if __name__ == "__main__":
    main()
