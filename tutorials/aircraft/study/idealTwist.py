#!/usr/bin/env python3
"""How far can any motion that turns the mesh with the aircraft go on its mesh?

Run by tutorials/aircraft/Allideal (the OpenFOAM environment set up).  No
motion solver is involved: every point x0 of the mesh is turned about the
pitch axis (y, through the origin) by theta f(r), r = |x0| its distance from
the origin, with f = 1 up to the aircraft's farthest point r_b (so the
aircraft turns rigidly, exactly) and f = 0 on the sphere r = R.  For any f
and any theta this map is one-to-one with a Jacobian determinant of 1
everywhere (r is kept, and the turn's direction is normal to the gradient of
f): the continuous map never inverts.  What inverts are the mesh's
tetrahedra, whose straight edges do not follow the shear r theta df/dr.
Each profile's critical pitch (the largest whole number of degrees whose
mesh checkMesh finds valid: no non-positive cell volume, no wrongly oriented
face pyramid) is found by bisection, with checkMesh on the written points.

That is the ceiling, on this mesh, of a method that turns the cells with the
aircraft and whose turn falls off with the distance from it, as
rigidMotionRbf's does here (at a given distance from the origin its
interpolated turn varies by about 0.04 of the aircraft's about its mean);
it is set by the cells, not by an interpolation.

Profiles (s = (r - r_b)/(R - r_b)):
  linear     f = 1 - s
  quadratic  f = (1 - s)^2 (the shape of a Wendland C0 kernel)
  log        f = ln(R/r)/ln(R/r_b): the same shear r df/dr at every radius
             (the least largest shear of all profiles), a kink at r_b
  logC1      df/dr proportional to -h((r - r_b)/W)/r, h a smoothstep over
             W = 4: the log profile without the kink
  sqrtC1     df/dr proportional to -h((r - r_b)/W)/sqrt(r)

Output: study/idealCases/ (the mesh, the last points checked),
study/results/idealTwist.md, and doc/aircraftIdealTwist.md on the tutorial's
mesh.  Options: --mesh-scale S (default 1, the tutorial's mesh; -coarse is
3), --profiles NAME,...
"""

import argparse
import os
import shutil
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import aircraftStudy as ac                               # noqa: E402

af = ac.af
ls = ac.ls
W = 4.0
PROFILES = ("linear", "quadratic", "log", "logC1", "sqrtC1")
FORMULA = {
    "linear": "1 - s",
    "quadratic": "(1 - s)^2",
    "log": "ln(R/r) / ln(R/r_b)",
    "logC1": "df/dr ~ -h((r - r_b)/4) / r",
    "sqrtC1": "df/dr ~ -h((r - r_b)/4) / sqrt(r)",
}
TIME = "90000"          # the time directory the checked points go to


# --------------------------------------------------------------------------
# The mesh (ascii, read with the leaf study's readers)

def body_radius(mesh, points):
    """The largest distance from the origin of the aircraft patch's points."""
    poly = os.path.join(mesh, "constant", "polyMesh")
    patches = ls.read_boundary(os.path.join(poly, "boundary"))
    if "aircraft" not in patches:
        sys.exit("idealTwist: no aircraft patch in %s/boundary" % poly)
    start, nfaces = patches["aircraft"]
    faces = ls.read_faces(os.path.join(poly, "faces"))[start:start + nfaces]
    ids = np.unique(np.concatenate([np.array(f) for f in faces]))
    return float(np.linalg.norm(points[ids], axis=1).max())


# --------------------------------------------------------------------------
# The profiles

def smooth_profile(rb, R, power):
    """f with df/dr proportional to -h((r - rb)/W)/r^power, tabulated."""
    r = np.linspace(rb, R, 20001)
    u = np.clip((r - rb) / W, 0, 1)
    slope = u * u * (3 - 2 * u) / r ** power
    integral = np.concatenate(([0], np.cumsum(0.5 * (slope[1:] + slope[:-1])
                                              * np.diff(r))))
    return lambda x: 1 - np.interp(x, r, integral) / integral[-1]


def profile(name, rb, R):
    """f(r) for r in [rb, R] (1 below, 0 above)."""
    if name == "linear":
        g = lambda x: 1 - (x - rb) / (R - rb)                # noqa: E731
    elif name == "quadratic":
        g = lambda x: (1 - (x - rb) / (R - rb)) ** 2         # noqa: E731
    elif name == "log":
        g = lambda x: np.log(R / x) / np.log(R / rb)         # noqa: E731
    elif name == "logC1":
        g = smooth_profile(rb, R, 1)
    elif name == "sqrtC1":
        g = smooth_profile(rb, R, 0.5)
    else:
        sys.exit("idealTwist: unknown profile %s (valid: %s)"
                 % (name, ", ".join(PROFILES)))

    def f(r):
        x = np.clip(r, rb, R)
        return np.where(r <= rb, 1.0, np.where(r >= R, 0.0, g(x)))
    return f


# --------------------------------------------------------------------------
# The check

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       vectorField;
    location    "%s/polyMesh";
    object      points;
}
"""


def write_points(mesh, points, turn):
    """The points turned about y by turn (radians, one per point)."""
    c, s = np.cos(turn), np.sin(turn)
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    moved = np.column_stack((c * x + s * z, y, -s * x + c * z))
    d = os.path.join(mesh, TIME, "polyMesh")
    shutil.rmtree(os.path.join(mesh, TIME), ignore_errors=True)
    os.makedirs(d)
    with open(os.path.join(d, "points"), "w") as out:
        out.write(HEADER % TIME + "\n%d\n(\n" % len(moved))
        np.savetxt(out, moved, fmt="(%.15g %.15g %.15g)")
        out.write(")\n")


def valid(mesh, points, f, theta):
    """checkMesh's verdict on the points turned by theta f(r) degrees."""
    write_points(mesh, points, np.radians(theta) * f)
    log = "log.checkMesh.ideal"
    af.sh("checkMesh -time %s" % TIME, mesh, log)
    text = open(os.path.join(mesh, log)).read()
    if "Checking geometry" not in text:
        sys.exit("idealTwist: checkMesh failed: see %s/%s" % (mesh, log))
    return ("negative cell volume" not in text
            and "incorrectly oriented" not in text)


def critical(mesh, points, f, cap=360):
    """The largest valid whole pitch up to cap, by bisection (valid at 0)."""
    if valid(mesh, points, f, cap):
        return cap
    lo, hi = 0, cap
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if valid(mesh, points, f, mid):
            lo = mid
        else:
            hi = mid
    return lo


# --------------------------------------------------------------------------

def write_table(path, scale, size, rb, R, rows, seconds):
    with open(path, "w") as out:
        w = lambda s="": out.write(s + "\n")                 # noqa: E731
        w("# The aircraft: the ceiling of a turn that falls off radially")
        w()
        w("Written by `tutorials/aircraft/Allideal%s` (study/idealTwist.py) in "
          "%.0f s." % ("" if scale == 1 else " -meshScale %g" % scale,
                       seconds))
        w()
        w("Mesh: %s." % ac.mesh_text(scale, size))
        w()
        w("No motion solver: every point x0 turns about the pitch axis (y, "
          "through the origin) by theta f(r), r = |x0|, f = 1 up to the "
          "aircraft's farthest point (r_b = %.3f, so the aircraft turns "
          "rigidly) and 0 on the sphere (R = %.3f); s = (r - r_b)/(R - r_b), "
          "h a smoothstep. The continuous map is one-to-one with Jacobian 1 "
          "for every f and every theta; only the cells invert. The critical "
          "pitch is the largest whole number of degrees (at most 360) whose "
          "mesh checkMesh finds valid (no non-positive cell volume, no "
          "wrongly oriented face pyramid), found by bisection." % (rb, R))
        w()
        w("| profile f(r) | formula | critical pitch (degrees) | largest shear -r theta df/dr at it |")
        w("|---|---|---|---|")
        for name, crit, shear in rows:
            w("| %s | %s | %d | %.2f |" % (name, FORMULA[name], crit, shear))
        w()
        w("Compare the critical pitch of the motion solvers on the same mesh "
          "(`doc/aircraftBenchmark.md`, `doc/aircraftStudy.md`).")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mesh-scale", type=float, default=1)
    p.add_argument("--coarse", "-coarse", action="store_true",
                   help="the coarse mesh, --mesh-scale 3")
    p.add_argument("--profiles", default=",".join(PROFILES))
    args = p.parse_args()
    t_start = time.time()
    scale = 3 if args.coarse else args.mesh_scale
    names = args.profiles.split(",")
    for name in names:
        profile(name, 1, 2)                      # unknown names stop here

    cases = os.path.join(HERE, "idealCases")
    results = os.path.join(HERE, "results")
    shutil.rmtree(cases, ignore_errors=True)
    os.makedirs(cases)
    os.makedirs(results, exist_ok=True)
    mesh = os.path.join(cases, "mesh")
    print("Mesh: meshScale %g in %s" % (scale, mesh), flush=True)
    size = ac.make_mesh(mesh, scale)
    af.foam(mesh, "system/controlDict", "writeFormat", "ascii")
    if af.sh("foamFormatConvert -constant -noZero", mesh,
             "log.foamFormatConvert") != 0:
        sys.exit("idealTwist: foamFormatConvert failed: see %s" % mesh)
    points = ls.read_points(os.path.join(mesh, "constant/polyMesh/points"))
    r = np.linalg.norm(points, axis=1)
    rb, R = body_radius(mesh, points), float(r.max())
    print("  %s; r_b %.3f, R %.3f (%.0f s)"
          % (ac.mesh_text(scale, size), rb, R, time.time() - t_start),
          flush=True)

    rows = []
    for name in names:
        t0 = time.time()
        f = profile(name, rb, R)
        fr = f(r)
        crit = critical(mesh, points, fr)
        rr = np.linspace(rb, R, 2001)
        shear = float(np.max(rr * np.radians(crit)
                             * np.abs(np.gradient(f(rr), rr))))
        rows.append((name, crit, shear))
        print("  %-10s critical pitch %3d, largest shear %.2f (%.0f s)"
              % (name, crit, shear, time.time() - t0), flush=True)

    seconds = time.time() - t_start
    table = os.path.join(results, "idealTwist.md")
    write_table(table, scale, size, rb, R, rows, seconds)
    print("Table: %s" % table)
    if scale == 1 and names == list(PROFILES):
        doc = os.path.join(HERE, "..", "..", "..", "doc", "aircraftIdealTwist.md")
        shutil.copy(table, doc)
        print("Copied to doc/aircraftIdealTwist.md")


if __name__ == "__main__":
    main()
