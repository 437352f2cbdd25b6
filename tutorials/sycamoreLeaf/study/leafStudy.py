#!/usr/bin/env python3
"""The leaf study's table and pictures, from its runs (Allstudy runs them).

Reads STUDY/cases/runs.tsv (one line per run, written by Allstudy), each
run's log.moveDynamicMesh and the meshQualityMetrics table of its case
(postProcessing/quality/0/meshQualityMetrics.dat), the fSizeShape fields at
the written times and the OpenFOAM ascii mesh, and the thesis's figures
(STUDY/thesisFigures).  Writes into STUDY/results/:

    table.md               the table: mean / std / min f_ss at each angle and
                           the critical angle of every setting, the thesis's
                           figures beneath each of its settings, notes
    quality_vs_angle.png   mean and minimum f_ss against the angle, every run
    fss_rbf_vs_hybrid.png  the mesh near the leaf coloured by f_ss, plain RBF
                           and hybrid side by side at two angles, colour
                           scale 0 to 1

Usage:
    leafStudy.py STUDY --angles 15,30,45,60 --cap 360 \
        --picture-runs rbf-wc2-11,hyb-g1 --picture-angles 30,60
"""

import argparse
import glob
import math
import os
import re
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                          # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

TABLE = os.path.join("postProcessing", "quality", "0", "meshQualityMetrics.dat")
LOG = "log.moveDynamicMesh"


# --------------------------------------------------------------------------
# OpenFOAM ascii files

def _body(path):
    """The text of an OpenFOAM file without its FoamFile header and comments."""
    with open(path) as f:
        text = f.read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    m = re.search(r"\bFoamFile\s*\{[^}]*\}", text)
    if m:
        header = m.group(0)
        if re.search(r"\bformat\s+binary\s*;", header):
            sys.exit("leafStudy: %s is binary: the study needs writeFormat ascii" % path)
        text = text[m.end():]
    return text


def _list_start(text, path):
    """Position just after the '(' of the first counted list, and the count."""
    m = re.search(r"(?m)^\s*(\d+)\s*\(", text)
    if not m:
        sys.exit("leafStudy: no list found in %s" % path)
    return m.end(), int(m.group(1))


def read_points(path):
    text = _body(path)
    start, n = _list_start(text, path)
    nums = re.findall(r"\(([^()]*)\)", text[start:])[:n]
    pts = np.array([[float(v) for v in s.split()] for s in nums])
    if pts.shape != (n, 3):
        sys.exit("leafStudy: cannot read %d points from %s" % (n, path))
    return pts


def read_faces(path):
    text = _body(path)
    start, n = _list_start(text, path)
    faces = [[int(v) for v in s.split()]
             for s in re.findall(r"\d+\s*\(([^()]*)\)", text[start:])[:n]]
    if len(faces) != n:
        sys.exit("leafStudy: cannot read %d faces from %s" % (n, path))
    return faces


def read_labels(path):
    text = _body(path)
    start, n = _list_start(text, path)
    end = text.index(")", start)
    vals = np.array(text[start:end].split(), dtype=int)
    if len(vals) != n:
        sys.exit("leafStudy: cannot read %d labels from %s" % (n, path))
    return vals


def read_boundary(path):
    text = _body(path)
    patches = {}
    for name, body in re.findall(r"(\w+)\s*\{([^}]*)\}", text):
        nf = re.search(r"\bnFaces\s+(\d+)", body)
        sf = re.search(r"\bstartFace\s+(\d+)", body)
        if nf and sf:
            patches[name] = (int(sf.group(1)), int(nf.group(1)))
    return patches


def read_cell_field(path, n_cells):
    text = _body(path)
    m = re.search(r"\binternalField\s+uniform\s+([-+0-9.eE]+)", text)
    if m:
        return np.full(n_cells, float(m.group(1)))
    m = re.search(r"\binternalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if not m:
        sys.exit("leafStudy: no internalField in %s" % path)
    n = int(m.group(1))
    end = text.index(")", m.end())
    vals = np.array(text[m.end():end].split(), dtype=float)
    if n != n_cells or len(vals) != n:
        sys.exit("leafStudy: %s has %d values for %d cells" % (path, len(vals), n_cells))
    return vals


class Mesh2D:
    """The one-cell-thick mesh of a case seen from its lower z plane; bodies:
    the wall patches (the leaf, or the airfoil's elements), outer: the far
    boundary."""

    def __init__(self, case, bodies=("leaf",), outer="outer"):
        poly = os.path.join(case, "constant", "polyMesh")
        self.case = case
        self.points0 = read_points(os.path.join(poly, "points"))
        faces = read_faces(os.path.join(poly, "faces"))
        owner = read_labels(os.path.join(poly, "owner"))
        neighbour = read_labels(os.path.join(poly, "neighbour"))
        self.n_cells = int(max(owner.max(), neighbour.max() if len(neighbour) else 0)) + 1
        self.patches = read_boundary(os.path.join(poly, "boundary"))
        z = self.points0[:, 2]
        z_mid = 0.5 * (z.min() + z.max())

        start, n = self.patches["frontAndBack"]
        self.tri_faces, self.tri_cells = [], []
        for i in range(start, start + n):
            f = faces[i]
            if z[f].mean() < z_mid:
                self.tri_faces.append(f)
                self.tri_cells.append(owner[i])
        self.tri_cells = np.array(self.tri_cells)

        # the walls' edges in the lower plane: all (leaf_edges), by patch
        self.leaf_edges = []
        self.patch_edges = {}
        for patch in bodies:
            start, n = self.patches[patch]
            self.patch_edges[patch] = []
            for i in range(start, start + n):
                low = [p for p in faces[i] if z[p] < z_mid]
                if len(low) == 2:
                    self.patch_edges[patch].append(low)
            self.leaf_edges += self.patch_edges[patch]

        leaf_pts = sorted({p for e in self.leaf_edges for p in e})
        self.leaf_xy0 = self.points0[leaf_pts, :2]
        start, n = self.patches[outer]
        outer_pts = sorted({p for i in range(start, start + n) for p in faces[i]})
        self.outer_radius = float(np.hypot(*self.points0[outer_pts, :2].T).max())
        self.n_plane_points = int(np.sum(z < z_mid))
        e = np.array([self.points0[a, :2] - self.points0[b, :2]
                      for a, b in self.leaf_edges])
        self.leaf_size = float(np.median(np.hypot(e[:, 0], e[:, 1])))

    def leaf_span(self):
        """Largest distance between two leaf points, and the bounding box."""
        xy = self.leaf_xy0
        d = np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(axis=2))
        return float(d.max()), xy.max(axis=0) - xy.min(axis=0)

    def points(self, case, time):
        """The points of another case of this mesh at a time."""
        path = os.path.join(case, time, "polyMesh", "points")
        return read_points(path) if os.path.exists(path) else self.points0


# --------------------------------------------------------------------------
# Runs

class Run:
    def __init__(self, study, fields):
        (self.id, self.group, self.label, self.thesis_key, self.status,
         case, self.note) = (fields + [""] * 7)[:7]
        self.case = os.path.join(study, "cases", case)
        self.rows = []          # dicts: angle, mean, std, min, inverted, near:...
        self.setup = ""
        self.message = []
        self.rejected = []      # (value, condition estimate text)
        self.seconds = None
        self._read()

    def _read(self):
        log = os.path.join(self.case, LOG)
        text = open(log).read() if os.path.exists(log) else ""
        m = re.search(r"condition estimate ([0-9.e+-]+)", text)
        self.setup = m.group(1) if m else ""
        if self.status != "ok":
            self.message = library_message(text)
        m = re.findall(r"ClockTime = ([0-9.]+) s", text)
        self.seconds = float(m[-1]) if m else None
        paths = glob.glob(os.path.join(self.case, "log.rejected.*"))
        for path in sorted(paths, key=lambda p: float(p.split("log.rejected.", 1)[1])):
            value = path.split("log.rejected.", 1)[1]
            msg = library_message(open(path).read())
            est = [l for l in msg if l.startswith("estimated condition number")]
            nums = re.findall(r"\d[0-9.]*e[+-]?\d+", est[0]) if est else []
            if len(nums) >= 2:
                est = "condition estimate %s > %s" % (nums[-2], nums[-1])
            else:
                est = " ".join(msg)
            self.rejected.append((value, est))
        table = os.path.join(self.case, TABLE)
        if self.status == "ok" and os.path.exists(table):
            self.rows = read_quality_table(table)

    def critical(self):
        """(critical angle or None, largest angle run, inverted seen)."""
        last = None
        for row in self.rows:
            if row["inverted"] > 0:
                return last, row["angle"], True
            last = row["angle"]
        return last, last, False

    def valid_rows(self):
        return [row for row in self.rows if row["inverted"] == 0]

    def at(self, angle, prefix=""):
        """(mean, std, min) of f_ss at an angle (prefix "near:": near the
        leaf), "inverted" if the run had inverted cells by then, else None."""
        for row in self.rows:
            if abs(row["angle"] - angle) < 1e-6:
                if row["inverted"] > 0:
                    return "inverted"
                if prefix + "mean" not in row:
                    return None
                return tuple(row[prefix + k] for k in ("mean", "std", "min"))
        crit, reached, inverted = self.critical()
        if inverted and crit is not None and angle > crit:
            return "inverted"
        return None


def library_message(text):
    """The library's error in a log: its first lines, the condition estimate."""
    m = re.search(r"FOAM FATAL (IO )?ERROR:?\s*\n(.*?)(\n\s*From |\nFOAM exiting|$)",
                  text, flags=re.S)
    if not m:
        return []
    lines = [l.strip() for l in m.group(2).splitlines() if l.strip()]
    keep = [l for l in lines[:2]]
    keep += [l for l in lines[2:] if l.startswith("estimated condition number")]
    return keep


def read_quality_table(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = None
    rows = []
    for line in lines:
        if line.startswith("#"):
            cols = line.lstrip("#").split()
            if cols and cols[0] == "Time":
                header = cols
            continue
        if not line.strip() or header is None:
            continue
        v = line.split()
        col = {name: v[i] for i, name in enumerate(header) if i < len(v)}
        # "inverted" here: invalid for OpenFOAM (a non-positive volume or a
        # wrong face pyramid), the table's "invalid" column; tables from
        # before it have only "inverted" (non-positive volumes)
        row = {"angle": float(col.get("angle", col["Time"])),
               "inverted": int(float(col.get("invalid", col["inverted"])))}
        for prefix in ("", "near:"):
            if prefix + "mean(fSizeShape)" in col:
                row[prefix + "mean"] = float(col[prefix + "mean(fSizeShape)"])
                row[prefix + "std"] = float(col[prefix + "stdDev(fSizeShape)"])
                row[prefix + "min"] = float(col[prefix + "min(fSizeShape)"])
                row[prefix + "cells"] = int(float(col[prefix + "cells"]))
        rows.append(row)
    rows.sort(key=lambda r: r["angle"])
    return rows


def near_distance(path):
    """The near-wall distance in a table's header (None without one)."""
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = re.search(r"near: the cells within ([0-9.eE+-]+) of the patches (.*)", line)
            if m:
                names = re.sub(r"^\d*\s*\(|\)\s*$", "", m.group(2).strip()).split()
                return float(m.group(1)), " ".join(names)
    return None


def read_thesis(path):
    figures = {}
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        key, source, crit, values = [s.strip() for s in line.split("|")]
        vals = {}
        for item in values.split():
            a, v = item.split("=")
            vals[float(a)] = tuple(float(x) for x in v.split("/"))
        figures[key] = {"source": source, "critical": int(crit), "values": vals}
    return figures


# --------------------------------------------------------------------------
# The table

def fmt_angle(a):
    return "%d" % round(a) if abs(a - round(a)) < 1e-6 else "%.2f" % a


def fmt_cell(v):
    if v is None:
        return "—"
    if v == "inverted":
        return "inverted"
    return "%.3f / %.3f / %.3f" % v


def thesis_cell(fig, angle):
    if angle in fig["values"]:
        return "%.3f / %.3f / %.3f" % fig["values"][angle]
    if angle > fig["critical"]:
        return "inverted"
    return "—"


def critical_text(run, cap):
    if run.status == "rejected":
        return "not solved"
    if run.status != "ok" or not run.rows:
        return "run failed"
    crit, reached, inverted = run.critical()
    if inverted:
        return fmt_angle(crit) if crit is not None else "0"
    return "> %s (cap)" % fmt_angle(reached)


def critical_value(run):
    crit, reached, inverted = run.critical()
    if not run.rows:
        return None
    return crit if inverted else reached + 0.5


def spearman(x, y):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        i = 0
        while i < len(v):
            j = i
            while j + 1 < len(v) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = 0.5 * (i + j) + 1
            i = j + 1
        return r
    rx, ry = ranks(x), ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


def status_label(run):
    """A run's label, with the library's refusal or a failed run said."""
    label = run.label
    if run.status == "rejected" and run.message:
        label += " — **not solvable as stated**; the library: “%s”" % \
            " ".join(run.message).replace("|", "/")
    elif run.status == "failed":
        label += " — **the run failed** (see its log)"
    return label


def write_table(path, runs, thesis, angles, cap, mesh, quick, picture_runs):
    span, box = mesh.leaf_span()
    out = []
    w = out.append
    w("# Sycamore leaf: the thesis's settings on this leaf mesh")
    w("")
    w("Generated by `tutorials/sycamoreLeaf/Allstudy%s` from its runs: do not edit."
      % (" -quick" if quick else ""))
    w("Each cell: mean / standard deviation / minimum of the size-shape quality "
      "f_ss (doc/method.md section 5) at that rotation angle; *inverted*: the run had "
      "inverted cells by then. Critical angle: the last angle, in one-degree "
      "steps, before the first inverted cell. Rows marked ↳ are the thesis's "
      "figures for the setting above them.")
    w("")
    w("| setting | " + " | ".join("%s°" % fmt_angle(a) for a in angles)
      + " | critical angle [°] |")
    w("|---|" + "---|" * len(angles) + "---|")
    for run in runs:
        label = status_label(run)
        if run.group == "fallback" and run.status == "ok":
            extra = []
            if run.setup:
                extra.append("condition estimate %s" % run.setup)
            if run.rejected:
                v, e = run.rejected[-1]
                extra.append("%d smaller value%s refused by the library, the "
                             "largest %s: %s" % (
                                 len(run.rejected),
                                 "s" if len(run.rejected) > 1 else "", v, e))
            if extra:
                label += " <br><sub>" + "; ".join(extra) + "</sub>"
        cells = [fmt_cell(run.at(a)) if run.status == "ok" else "—" for a in angles]
        w("| %s | %s | %s |" % (label, " | ".join(cells), critical_text(run, cap)))
        fig = thesis.get(run.thesis_key) if run.group != "fallback" else None
        if fig:
            w("| ↳ *thesis, %s* | %s | %d |" % (
                fig["source"], " | ".join(thesis_cell(fig, a) for a in angles),
                fig["critical"]))
    w("")

    # Near the leaf: the function object's near-wall statistics
    near = None
    for run in runs:
        table = os.path.join(run.case, TABLE)
        if run.rows and os.path.exists(table) and "near:mean" in run.rows[0]:
            near = near_distance(table)
            near_cells = run.rows[0]["near:cells"]
            break
    if near:
        w("## Near the leaf")
        w("")
        w("The same statistics for the %d cells whose centre is within %g of the "
          "leaf (patch %s; about %d cell sizes at the leaf), where the thesis expects "
          "the hybrid to keep the initial quality (its section 5.3; it gives "
          "pictures, not numbers, for this)."
          % (near_cells, near[0], near[1], round(near[0] / mesh.leaf_size)))
        w("")
        w("| setting | " + " | ".join("%s°" % fmt_angle(a) for a in angles)
          + " | critical angle [°] |")
        w("|---|" + "---|" * len(angles) + "---|")
        for run in runs:
            if run.status == "ok" and run.rows:
                w("| %s | %s | %s |" % (
                    run.label, " | ".join(fmt_cell(run.at(a, "near:")) for a in angles),
                    critical_text(run, cap)))
        w("")

    # Rankings: the thesis's settings as run, and the same ones in the thesis
    both = [r for r in runs if r.group != "fallback" and r.thesis_key in thesis
            and r.status == "ok" and r.rows]
    if both:
        w("## Ranking against the thesis")
        w("")
        ours = sorted(both, key=lambda r: -critical_value(r))
        w("- Critical angle, this mesh: " + " > ".join(
            "%s (%s)" % (short(r), critical_text(r, cap).replace(" (cap)", ""))
            for r in ours) + ".")
        theirs = sorted(both, key=lambda r: -thesis[r.thesis_key]["critical"])
        w("- Critical angle, thesis: " + " > ".join(
            "%s (%d)" % (short(r), thesis[r.thesis_key]["critical"]) for r in theirs) + ".")
        if len(both) >= 3:
            rho = spearman([critical_value(r) for r in both],
                           [thesis[r.thesis_key]["critical"] for r in both])
            w("- Rank correlation (Spearman) of the critical angles over these "
              "%d settings: %.2f." % (len(both), rho))
        # with the nearest settings in place of those the library refused
        for suffix, what in (("-eps", "the nearest shape parameter"),
                             ("-reg", "the smallest regularization")):
            subs = [r for r in runs if r.group == "fallback" and r.id.endswith(suffix)
                    and r.status == "ok" and r.rows and r.thesis_key in thesis]
            if not subs:
                continue
            full = both + subs
            ours = sorted(full, key=lambda r: -critical_value(r))
            w("- With %s that solves in place of the settings refused as stated: "
              % what + " > ".join(
                  "%s (%s; thesis %d)" % (
                      short(r), critical_text(r, cap).replace(" (cap)", ""),
                      thesis[r.thesis_key]["critical"]) for r in ours)
              + "; Spearman %.2f over %d settings." % (
                  spearman([critical_value(r) for r in full],
                           [thesis[r.thesis_key]["critical"] for r in full]),
                  len(full)))
        a30 = 30.0 if 30.0 in angles else angles[-1]
        valid = [r for r in both if isinstance(r.at(a30), tuple)]
        if valid:
            valid.sort(key=lambda r: -r.at(a30)[0])
            w("- Mean f_ss at %s°, this mesh: " % fmt_angle(a30) + " > ".join(
                "%s (%.3f)" % (short(r), r.at(a30)[0]) for r in valid) + ".")
            tv = [r for r in both if a30 in thesis[r.thesis_key]["values"]]
            tv.sort(key=lambda r: -thesis[r.thesis_key]["values"][a30][0])
            if tv:
                w("- Mean f_ss at %s°, thesis: " % fmt_angle(a30) + " > ".join(
                    "%s (%.3f)" % (short(r), thesis[r.thesis_key]["values"][a30][0])
                    for r in tv) + ".")
        w("")

    w("## Notes")
    w("")
    w("- The mesh, made once by the tutorial's `Allrun%s` (gmsh, `leaf.geo`) and "
      "copied for every run: %d points per z plane, %d cells (triangular prisms, "
      "one layer). Leaf, measured on the mesh: largest distance between two of "
      "its points %.3f, bounding box %.3f × %.3f; outer circle radius %.3f. "
      "The thesis's leaf also spans about 2 inside a circle of radius 12 "
      "(doc/method.md section 6), so its support radii and shape "
      "parameters are used as they are, unscaled."
      % (" -coarse" if quick else "", mesh.n_plane_points, mesh.n_cells,
         span, box[0], box[1], mesh.outer_radius))
    w("- Each run: `moveDynamicMesh`, the leaf turning 1° per time step about "
      "the z axis; the `meshQualityMetrics` function object measures every step "
      "against the initial mesh and ends the run at the first inverted cell "
      "(`stopAtInverted`), at %s° at the latest (the cap)." % fmt_angle(cap))
    w("- The thesis's Table 9.1 gives inverse quadratic at 30° although its "
      "Figure 5.2 has inverted cells beyond 22°: both are shown as the thesis "
      "has them.")
    w("- The thesis's critical angles are those of its figure captions (inverted "
      "cells for angles greater than N); its mesh is not available, so its "
      "numbers compare rankings, not values. Its minimum f_ss at small angles "
      "(0.359) is that of its initial mesh; this mesh's initial minimum is "
      "%s." % initial_min(runs))
    for run in runs:
        if run.group == "fallback" and run.note:
            w("- %s: %s" % (run.label, run.note))
    for run in runs:
        if run.group == "new":
            w("- %s: a method the thesis does not have (no thesis figures); "
              "the hybrid rows above it set `hybridBlend thesis`, the "
              "thesis's blend, explicitly (the library's default is now "
              "`gapAware`)." % run.label)
    base = [r for r in runs if r.group == "baseline"]
    for run in base:
        w("- %s: OpenFOAM's own Laplacian solver, the baseline a user would "
          "otherwise choose, with the diffusivity found best for this case "
          "(constant/dynamicMeshDict.laplacian); the leaf's motion as a "
          "solidBodyMotionDisplacement condition." % run.label)
    if picture_runs:
        w("- Pictures, in `tutorials/sycamoreLeaf/study/results/`: "
          "`quality_vs_angle.png` (mean and minimum f_ss against the angle, every "
          "run) and `fss_rbf_vs_hybrid.png` (the mesh around the leaf coloured by "
          "f_ss: %s; `doc/leafStudy.png` is a copy)." % " and ".join(picture_runs))
    w("")
    with open(path, "w") as f:
        f.write("\n".join(out))


def short(run):
    s = re.sub(r" \(nearest.*\)$", "", run.label)
    s = s.replace("RBF, ", "").replace(
        "Hybrid (hybridBlend thesis), Wendland C2 Rs 11, ", "hybrid ")
    return s


def initial_min(runs):
    for run in runs:
        if run.rows:
            return "%.3f" % run.rows[0]["min"]
    return "—"


# --------------------------------------------------------------------------
# Pictures

def plot_quality(path, runs, cap):
    solved = [r for r in runs if r.status == "ok" and r.rows]
    if not solved:
        return
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2), sharex=True)
    tab20 = plt.get_cmap("tab20")

    def colours(i):                 # the strong colours first, then the light
        return tab20((2 * i) % 20 + (2 * i) // 20)
    styles = {"rbf": "-", "hybrid": "--", "baseline": ":", "fallback": "-."}
    for i, run in enumerate(solved):
        rows = run.valid_rows()
        a = [r["angle"] for r in rows]
        kw = dict(color=colours(i % 20), ls=styles.get(run.group, "-"), lw=1.6,
                  label="%s (%s)" % (run.label, critical_text(run, cap)))
        axes[0].plot(a, [r["mean"] for r in rows], **kw)
        axes[1].plot(a, [r["min"] for r in rows], **kw)
        if run.critical()[2]:
            axes[0].plot(a[-1:], [rows[-1]["mean"]], "x", color=kw["color"])
            axes[1].plot(a[-1:], [rows[-1]["min"]], "x", color=kw["color"])
    axes[0].set_ylabel("mean $f_{ss}$")
    axes[1].set_ylabel("minimum $f_{ss}$")
    for ax in axes:
        ax.set_xlabel("rotation angle [deg]")
        ax.set_ylim(0, 1)
        ax.set_xlim(left=0)
        ax.grid(alpha=0.3)
    axes[0].set_title("mean size-shape quality")
    axes[1].set_title("minimum size-shape quality (x: last angle before inverted cells)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=7.5,
               title="setting (critical angle [deg])", title_fontsize=8)
    fig.tight_layout(rect=(0, 0.05 + 0.028 * ((len(solved) + 1) // 2), 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_fields(path, runs_by_id, picture_runs, angles, mesh, window,
                centre=None, subject="the leaf", angle_text=None, panels=None):
    """The mesh within +-window of the leaf's centre (or of centre) coloured
    by f_ss: one row per run, one column per angle, one colour scale from 0
    to 1.  angle_text(angle): a column's title (default "N°").  panels: the
    rows of (run, angle) pairs in place of runs_by_id, picture_runs and
    angles (other runs side by side in a row)."""
    angle_text = angle_text or (lambda a: "%s°" % fmt_angle(a))
    if panels is None:
        panels = [[(runs_by_id[i], a) for a in angles]
                  for i in picture_runs if i in runs_by_id]
    ncols = max((len(row) for row in panels), default=len(angles))
    fig, axes = plt.subplots(len(panels), ncols,
                             figsize=(4.8 * ncols + 1.0, 4.9 * len(panels)),
                             squeeze=False)
    cmap = plt.get_cmap("viridis", 20)     # 20 levels of 0.05: flat colours
    norm = matplotlib.colors.Normalize(0, 1)
    if centre is None:
        centre = 0.5 * (mesh.leaf_xy0.min(axis=0) + mesh.leaf_xy0.max(axis=0))
    centre = np.asarray(centre, dtype=float)
    for r, row in enumerate(panels):
        for c in range(len(row), ncols):
            axes[r][c].axis("off")
        for c, (run, angle) in enumerate(row):
            ax = axes[r][c]
            ax.set_aspect("equal")
            ax.set_xlim(centre[0] - window, centre[0] + window)
            ax.set_ylim(centre[1] - window, centre[1] + window)
            ax.set_xticks([])
            ax.set_yticks([])
            time = fmt_angle(angle)
            field = os.path.join(run.case, time, "fSizeShape")
            value = run.at(angle)
            title = "%s, %s" % (run.label, angle_text(angle))
            if not isinstance(value, tuple) or not os.path.exists(field):
                ax.set_title(title, fontsize=8.5)
                if value == "inverted":
                    why = "invalid cells from %s" % angle_text(run.critical()[1])
                else:
                    why = "not reached"
                ax.text(centre[0], centre[1], why, ha="center", va="center",
                        fontsize=11)
                continue
            fss = read_cell_field(field, mesh.n_cells)
            xy = mesh.points(run.case, time)[:, :2]
            polys = [xy[f] for f in mesh.tri_faces]
            colours = fss[mesh.tri_cells]
            lo = centre - 1.05 * window
            hi = centre + 1.05 * window
            view = [i for i, p in enumerate(polys)
                    if (p.max(axis=0) > lo).all() and (p.min(axis=0) < hi).all()]
            ax.add_collection(PolyCollection(
                [polys[i] for i in view], array=colours[view], cmap=cmap,
                norm=norm, edgecolors=(0, 0, 0, 0.12), linewidths=0.1,
                antialiased=False))
            leaf = [xy[e] for e in mesh.leaf_edges]
            ax.add_collection(LineCollection(leaf, colors="k", linewidths=0.8))
            # the worst cell of the whole mesh, and its distance from the leaf
            worst = int(np.argmin(colours))
            w = polys[worst].mean(axis=0)
            leaf_pts = np.concatenate(leaf)
            d = float(np.sqrt(((leaf_pts - w) ** 2).sum(axis=1)).min())
            ax.plot([w[0]], [w[1]], "o", mfc="none", mec="red", ms=13, mew=1.6)
            ax.set_title("%s\nmean %.3f, min %.3f; red circle: the worst cell,\n"
                         "%.2f from %s" % (title, value[0], value[2], d, subject),
                         fontsize=8.5)
    fig.subplots_adjust(left=0.02, right=0.86, bottom=0.02, top=0.88,
                        wspace=0.05, hspace=0.2)
    cax = fig.add_axes([0.885, 0.15, 0.025, 0.68])
    fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax,
                 label="size-shape quality $f_{ss}$")
    fig.suptitle("The mesh around %s coloured by $f_{ss}$ (0: degenerate, "
                 "1: the reference size and an ideal shape)" % subject, fontsize=10)
    fig.savefig(path, dpi=105)
    plt.close(fig)


# --------------------------------------------------------------------------

def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("study")
    p.add_argument("--angles", default="15,30,45,60")
    p.add_argument("--cap", type=float, default=360)
    p.add_argument("--picture-runs", default="rbf-wc2-11,hyb-g1")
    p.add_argument("--picture-angles", default="30,60")
    p.add_argument("--window", type=float, default=3.0,
                   help="half width of the pictures' view about the leaf")
    p.add_argument("--quick", action="store_true")
    args = p.parse_args()

    study = args.study
    angles = [float(a) for a in args.angles.split(",")]
    pic_angles = [float(a) for a in args.picture_angles.split(",")]
    picture_runs = [s for s in args.picture_runs.split(",") if s]
    results = os.path.join(study, "results")
    os.makedirs(results, exist_ok=True)

    runs = []
    with open(os.path.join(study, "cases", "runs.tsv")) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                runs.append(Run(study, line.rstrip("\n").split("\t")))
    thesis = read_thesis(os.path.join(study, "thesisFigures"))
    mesh = Mesh2D(os.path.join(study, "cases", "mesh"))
    by_id = {r.id: r for r in runs}
    picture_labels = [by_id[i].label for i in picture_runs if i in by_id]

    write_table(os.path.join(results, "table.md"), runs, thesis, angles,
                args.cap, mesh, args.quick, picture_labels)
    plot_quality(os.path.join(results, "quality_vs_angle.png"), runs, args.cap)
    # the pictures need each run's own mesh files (points at its times)
    if picture_runs:
        plot_fields(os.path.join(results, "fss_rbf_vs_hybrid.png"), by_id,
                    picture_runs, pic_angles, mesh, args.window)


if __name__ == "__main__":
    main()
