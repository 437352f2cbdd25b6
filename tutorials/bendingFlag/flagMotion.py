#!/usr/bin/python3
"""The flag's prescribed bending, as boundary data for pointDisplacement.

The flag of flag.geo bends as a cantilever under a tip load: the static
Euler-Bernoulli deflection of its centreline,

    w(s) = delta s^2 (3 L - s) / (2 L^3),    s in [0, L] from the root,

L the flag's length from the root (where its faces meet the cylinder) to its
tip face, delta the tip deflection of the load (step * deflection per step).
The centreline keeps its length: the point at distance s from the root goes
to the point at distance s along the bent centreline, whose direction there
is turned by phi(s) = atan(w'(s)) from the x axis,

    c(s) = root + integral from 0 to s of (cos phi, sin phi),

and each section turns with it: a boundary point at (root + s, centreline
offset eta) goes to c(s) + eta (-sin phi, cos phi).  The tip face's points
turn with the tip section (s = L); the points at the root (s = 0, on the
cylinder) do not move.  The integral is a 4-point Gauss-Legendre rule on
256 equal cells (exact to round-off for this smooth integrand).  With this
inextensible centreline the tip centre rises a little less than delta
(-info prints by how much).

The frame is read from the flag's own points: the root is their smallest x,
the tip their largest, the centreline halfway between their smallest and
largest y.

Written, for OpenFOAM's timeVaryingMappedFixedValue condition (mapMethod
nearest):
    constant/boundaryData/<patch>/points
        the patch's points, in the patch's point order (the order in which
        its faces first visit them)
    constant/boundaryData/<patch>/<step>/pointDisplacement
        their displacements at time <step>, for the steps 0 to -steps

Usage: flagMotion.py [-case .] [-patch flag] [-steps 80] [-deflection 0.005]
                     [-info]
    -deflection: the tip deflection delta added per step
    -info: print the frame and, per step, delta, the tip centre's
           displacement and the largest y of the flag's points; write
           nothing
"""
import argparse
import math
import os
import re

# 4-point Gauss-Legendre rule on [-1, 1]
GAUSS = ((-0.8611363115940526, 0.3478548451374538),
         (-0.3399810435848563, 0.6521451548625461),
         (0.3399810435848563, 0.6521451548625461),
         (0.8611363115940526, 0.3478548451374538))
CELLS = 256


class Bending:
    """The bent flag for one tip deflection delta, flag length L."""

    def __init__(self, length, delta):
        self.length = length
        self.delta = delta
        self.h = length / CELLS
        # offsets of the centreline from its straight position, at the
        # cell ends: integral of (cos phi - 1, sin phi)
        self.table = [(0.0, 0.0)]
        for i in range(CELLS):
            dx, dy = self._integral(i * self.h, (i + 1) * self.h)
            x0, y0 = self.table[-1]
            self.table.append((x0 + dx, y0 + dy))

    def slope(self, s):
        """w'(s)"""
        L = self.length
        return 3 * self.delta * s * (2 * L - s) / (2 * L**3)

    def deflection(self, s):
        """w(s)"""
        L = self.length
        return self.delta * s * s * (3 * L - s) / (2 * L**3)

    def _integral(self, a, b):
        half, mid = 0.5 * (b - a), 0.5 * (a + b)
        dx = dy = 0.0
        for x, wt in GAUSS:
            u = self.slope(mid + half * x)
            r = math.sqrt(1 + u * u)
            # cos(atan u) - 1 = -u^2 / (r (1 + r)): no cancellation
            dx -= wt * u * u / (r * (1 + r))
            dy += wt * u / r
        return half * dx, half * dy

    def displacement(self, s, eta):
        """The displacement (dx, dy) of the point at distance s from the
        root (clipped to [0, L]) and offset eta from the centreline."""
        s = min(max(s, 0.0), self.length)
        i = min(int(s / self.h), CELLS - 1)
        dx, dy = self._integral(i * self.h, s)
        dx += self.table[i][0]
        dy += self.table[i][1]
        u = self.slope(s)
        r = math.sqrt(1 + u * u)
        sinPhi = u / r
        cosPhiMinus1 = -u * u / (r * (1 + r))
        return dx - eta * sinPhi, dy + eta * cosPhiMinus1


class Frame:
    """The flag's root, tip and centreline, from its points."""

    def __init__(self, points):
        xs = [p[0] for p in points]
        ys = [p[1] for p in points]
        self.xRoot = min(xs)
        self.xTip = max(xs)
        self.yCentre = 0.5 * (min(ys) + max(ys))
        self.length = self.xTip - self.xRoot

    def coordinates(self, p):
        """(s, eta) of a point of the flag"""
        return p[0] - self.xRoot, p[1] - self.yCentre


def readList(path, pattern):
    """The entries of the first ascii list in an OpenFOAM file, each the
    groups of pattern."""
    text = open(path).read()
    start = re.search(r'^(\d+)\s*\(', text, re.M)
    if start is None:
        raise SystemExit(f"flagMotion.py: no list in {path}")
    items = re.findall(pattern, text[start.end() - 1:])
    n = int(start.group(1))
    if len(items) < n:
        raise SystemExit(f"flagMotion.py: {path}: {len(items)} of {n} entries")
    return items[:n]


def patchPoints(case, patch):
    """The points (x, y, z) of a patch, in the patch's point order."""
    mesh = os.path.join(case, "constant", "polyMesh")
    boundary = open(os.path.join(mesh, "boundary")).read()
    m = re.search(r'\n\s*' + re.escape(patch) + r'\s*\{([^}]*)\}', boundary)
    if m is None:
        raise SystemExit(f"flagMotion.py: no patch '{patch}' in {mesh}/boundary")
    nFaces = int(re.search(r'nFaces\s+(\d+)', m.group(1)).group(1))
    startFace = int(re.search(r'startFace\s+(\d+)', m.group(1)).group(1))

    number = r'([-+0-9.eE]+)'
    points = readList(os.path.join(mesh, "points"),
                      r'\(' + r'\s+'.join([number] * 3) + r'\)')
    faces = readList(os.path.join(mesh, "faces"), r'\d+\(([\d ]+)\)')

    order, seen = [], set()
    for face in faces[startFace:startFace + nFaces]:
        for label in map(int, face.split()):
            if label not in seen:
                seen.add(label)
                order.append(label)
    return [tuple(float(c) for c in points[i]) for i in order]


def writeVectors(path, vectors):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(f"{len(vectors)}\n(\n")
        for v in vectors:
            f.write("({:.17g} {:.17g} {:.17g})\n".format(*v))
        f.write(")\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-case", default=".")
    ap.add_argument("-patch", default="flag")
    ap.add_argument("-steps", type=int, default=80)
    ap.add_argument("-deflection", type=float, default=0.005)
    ap.add_argument("-info", action="store_true")
    a = ap.parse_args()
    if a.steps < 1:
        ap.error("-steps: at least 1")

    points = patchPoints(a.case, a.patch)
    frame = Frame(points)

    if a.info:
        print(f"root x {frame.xRoot:.9g}, tip x {frame.xTip:.9g}, centreline"
              f" y {frame.yCentre:.9g}, length {frame.length:.9g},"
              f" {len(points)} points")
        print("step delta tipCentreDx tipCentreDy top")
        coordinates = [frame.coordinates(p) for p in points]
        for step in range(a.steps + 1):
            bending = Bending(frame.length, step * a.deflection)
            dx, dy = bending.displacement(frame.length, 0.0)
            top = max(p[1] + bending.displacement(s, eta)[1]
                      for p, (s, eta) in zip(points, coordinates))
            print(f"{step} {bending.delta:.6g} {dx:.6g} {dy:.6g} {top:.6g}")
        return

    data = os.path.join(a.case, "constant", "boundaryData", a.patch)
    writeVectors(os.path.join(data, "points"), points)
    coordinates = [frame.coordinates(p) for p in points]
    for step in range(a.steps + 1):
        bending = Bending(frame.length, step * a.deflection)
        values = [bending.displacement(s, eta) + (0.0,)
                  for s, eta in coordinates]
        writeVectors(os.path.join(data, str(step), "pointDisplacement"),
                     values)
    print(f"{a.patch}: {len(points)} points, steps 0 to {a.steps}, tip"
          f" deflection {a.deflection:g} per step -> {data}")


if __name__ == "__main__":
    main()
