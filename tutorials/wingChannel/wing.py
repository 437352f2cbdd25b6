#!/usr/bin/python3
"""The wing of the wingChannel tutorial as an STL surface.

A NACA 4-digit section (default 0012, closed trailing edge), chord 1, leading
edge at the origin, chord along x, extruded along z from -zHalf to zHalf well
beyond the one-cell-thick slab that snappyHexMesh meshes, and closed with flat
end caps (outside the slab) so that the surface is watertight.

Usage: wing.py [-naca 0012] [-n 120] [-zHalf 1] [-o slab/constant/triSurface/wing.stl]
    -n: points per side (cosine spacing, clustered at both edges)
"""
import argparse
import os

import numpy as np


def naca4(code, n):
    """Closed-contour points (x, y), counter-clockwise from the trailing edge
    over the upper side to the leading edge and back along the lower side,
    trailing edge once."""
    m = int(code[0]) / 100.0
    p = int(code[1]) / 10.0
    t = int(code[2:]) / 100.0
    beta = np.linspace(0.0, np.pi, n)
    x = 0.5 * (1.0 - np.cos(beta))              # 0 (LE) .. 1 (TE)
    # closed trailing edge: last coefficient -0.1036 instead of -0.1015
    yt = 5 * t * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x**2
                  + 0.2843 * x**3 - 0.1036 * x**4)
    if m > 0 and p > 0:
        yc = np.where(x < p, m / p**2 * (2 * p * x - x**2),
                      m / (1 - p)**2 * ((1 - 2 * p) + 2 * p * x - x**2))
        dyc = np.where(x < p, 2 * m / p**2 * (p - x),
                       2 * m / (1 - p)**2 * (p - x))
    else:
        yc = np.zeros_like(x)
        dyc = np.zeros_like(x)
    th = np.arctan(dyc)
    xu, yu = x - yt * np.sin(th), yc + yt * np.cos(th)
    xl, yl = x + yt * np.sin(th), yc - yt * np.cos(th)
    yu[-1] = yl[-1] = yc[-1]                    # one trailing-edge point
    upper = np.column_stack([xu, yu])[::-1]     # TE -> LE
    lower = np.column_stack([xl, yl])[1:-1]     # LE -> TE, both ends excluded
    return np.vstack([upper, lower])


def writeStl(path, contour, zHalf, solid="wing"):
    nP = len(contour)
    centre = contour.mean(axis=0)
    tris = []
    for i in range(nP):
        a, b = contour[i], contour[(i + 1) % nP]
        # side: outward normal for a counter-clockwise contour
        p = [(*a, -zHalf), (*b, -zHalf), (*b, zHalf), (*a, zHalf)]
        tris += [(p[0], p[1], p[2]), (p[0], p[2], p[3])]
        # caps (a fan about the centre: the section is convex)
        tris.append(((*centre, zHalf), (*a, zHalf), (*b, zHalf)))
        tris.append(((*centre, -zHalf), (*b, -zHalf), (*a, -zHalf)))
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write(f"solid {solid}\n")
        for t in tris:
            v = np.array(t)
            n = np.cross(v[1] - v[0], v[2] - v[0])
            n /= np.linalg.norm(n)
            f.write(f"  facet normal {n[0]:.9g} {n[1]:.9g} {n[2]:.9g}\n"
                    "    outer loop\n")
            for q in v:
                f.write(f"      vertex {q[0]:.9g} {q[1]:.9g} {q[2]:.9g}\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {solid}\n")
    return len(tris)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-naca", default="0012")
    ap.add_argument("-n", type=int, default=120)
    ap.add_argument("-zHalf", type=float, default=1.0)
    ap.add_argument("-o", default="slab/constant/triSurface/wing.stl")
    a = ap.parse_args()
    if len(a.naca) != 4 or not a.naca.isdigit():
        ap.error("-naca: four digits, e.g. 0012")
    contour = naca4(a.naca, a.n)
    nT = writeStl(a.o, contour, a.zHalf)
    print(f"NACA {a.naca}: {len(contour)} contour points, {nT} triangles -> {a.o}")


if __name__ == "__main__":
    main()
