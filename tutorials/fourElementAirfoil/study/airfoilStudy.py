#!/usr/bin/env python3
"""The airfoil studies: the thesis's settings on the four-element airfoil.

    airfoilStudy.py fourElementAirfoil   the whole airfoil turning about the
                                         origin, 1 degree per step: critical
                                         angle, f_ss at 15, 30, 45, 60 degrees
    airfoilStudy.py slatsAndFlaps        the slat and flaps deflected about
                                         their hinges at the tutorial's rates
                                         (flap2 1 degree per step), on past
                                         the setting (step 40) to the first
                                         invalid mesh: the limit deflection of
                                         each part, f_ss at the setting; then
                                         every setting again deflecting up by
                                         the same amounts (the omegas negated,
                                         the tutorial's Allrun -up)

Run by the tutorials' Allstudy (the OpenFOAM environment and the libraries
set up).  Each setting is one moveDynamicMesh on its own copy of one mesh
(made once with the tutorial's airfoilFunctions), with the meshQualityMetrics
function object ending the run at the first invalid cell (checkMesh's
criterion: a non-positive volume or a wrongly oriented face pyramid).  Where
the first invalid cells are: the run is restarted from its last written time
to the first invalid step, without stopAtInverted, and the cells the function
object gives f_ss = 0 at that step are located.

The tables and pictures use the leaf study's machinery
(../../sycamoreLeaf/study/leafStudy.py: the OpenFOAM readers, the function
object's table, the f_ss pictures).  Output: study/cases/<setting>/ (the
runs; the up runs of slatsAndFlaps in study/cases/up/<setting>/),
study/results/table.md and the picture, and for the full study copies in
doc/ (<case>Study.md, <case>Study.png).

Options: --mesh-scale S (default 3: the tutorials' -coarse mesh), --quick
(four settings, a short cap; doc/ is not written), --cap N, --direction
down|up|both (slatsAndFlaps: the deflections run, default both; doc/ is
written for both only).

slatsAndFlaps --carried runs only the rows of the carried variant (flap2
carried by flap1, the tutorial's Allrun -carried, constant/flap2Carried):
each method of --methods (default "rbf hybrid rigidMotionRbf"; any name the
library knows) with Wendland C2 at supportRadius 10 and 2, rbf and
rigidMotionRbf at supportRadius 2 with the tutorial's shapeRepair, and
displacementLaplacian with the three diffusivities, down and up.  Its runs
go to study/carried/, and its own generated section of
doc/slatsAndFlapsStudy.md (between the markers CARRIED_BEGIN and
CARRIED_END) is replaced; the full study keeps that section when it
rewrites the rest of the file, so either can be rerun alone.
"""

import argparse
import copy
import math
import os
import shutil
import subprocess
import sys
import textwrap
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
AIRFOIL = os.path.dirname(HERE)                        # tutorials/fourElementAirfoil
TUTORIALS = os.path.dirname(AIRFOIL)
sys.path.insert(0, os.path.join(TUTORIALS, "sycamoreLeaf", "study"))
import leafStudy as ls                                   # noqa: E402

WALLS = ("slat", "main", "flap1", "flap2")
DEG = math.pi / 180

# Thesis-named settings: (id, group, label, coeffs); "laplacian:<diffusivity>"
# for OpenFOAM's displacementLaplacian
def settings(case):
    eps = ("0.1", "1", "2") if case == "slatsAndFlaps" else ("0.1", "1")
    s = [("rbf-exp-%s" % e, "rbf", "RBF, exponential, eps %s" % e,
          ["method", "rbf", "kernel", "exponential", "shapeParameter", e])
         for e in eps]
    for k, rss in (("WendlandC0", ("5", "19")), ("WendlandC2", ("2", "10"))):
        for rs in rss:
            s.append(("rbf-%s-%s" % (k[-2:].lower(), rs), "rbf",
                      "RBF, Wendland %s, Rs %s" % (k[-2:], rs),
                      ["method", "rbf", "kernel", k, "supportRadius", rs]))
    hyb = ["method", "hybrid", "kernel", "WendlandC2", "supportRadius", "2"]
    for wid, wlabel, w in (("g05", "Gaussian weight eps 0.5",
                            ["weight", "Gaussian", "weightShapeParameter", "0.5"]),
                           ("g2", "Gaussian weight eps 2",
                            ["weight", "Gaussian", "weightShapeParameter", "2"]),
                           ("wc0", "Wendland C0 weight", ["weight", "WendlandC0"])):
        s.append(("hyb-%s" % wid, "hybrid",
                  "Hybrid (hybridBlend thesis), Wendland C2 Rs 2, %s" % wlabel,
                  hyb + ["hybridBlend", "thesis"] + w))
    g2 = ["weight", "Gaussian", "weightShapeParameter", "2"]
    s.append(("hyb-ga-g2", "new",
              "Hybrid (hybridBlend gapAware), Wendland C2 Rs 2, Gaussian weight eps 2",
              hyb + ["hybridBlend", "gapAware"] + g2))
    s.append(("hyb-ga-10-g2", "new",
              "Hybrid (hybridBlend gapAware), Wendland C2 Rs 10, Gaussian weight eps 2",
              ["method", "hybrid", "kernel", "WendlandC2", "supportRadius", "10",
               "hybridBlend", "gapAware"] + g2))
    # rigidMotionRbf (polynomial true, its default; rotationTaper its
    # default, a quarter of the moving patches' extent)
    for k, rs in (("WendlandC2", "10"), ("WendlandC2", "2"), ("WendlandC0", "19")):
        s.append(("rmr-%s-%s" % (k[-2:].lower(), rs), "new",
                  "rigidMotionRbf, Wendland %s Rs %s" % (k[-2:], rs),
                  ["method", "rigidMotionRbf", "kernel", k, "supportRadius", rs]))
    if case == "fourElementAirfoil":
        # CTPSC0, (1 - xi)^5: a cusp at the centres like Wendland C0's
        s.append(("rmr-ctps0-19", "new", "rigidMotionRbf, CTPSC0 Rs 19",
                  ["method", "rigidMotionRbf", "kernel", "CTPSC0",
                   "supportRadius", "19"]))
    if case == "slatsAndFlaps":
        # the tutorial's setting: the shape repair after the interpolation
        s.append(("rmr-c2-2-sr", "new",
                  "rigidMotionRbf, Wendland C2 Rs 2, shapeRepair (minQuality 0.2, layers 3)",
                  ["method", "rigidMotionRbf", "kernel", "WendlandC2",
                   "supportRadius", "2",
                   "shapeRepair", "{ minQuality 0.2; layers 3; }"]))
        s.append(("rmr-c2-10-nt", "new",
                  "rigidMotionRbf, Wendland C2 Rs 10, rotationTaper 0 (no taper)",
                  ["method", "rigidMotionRbf", "kernel", "WendlandC2",
                   "supportRadius", "10", "rotationTaper", "0"]))
    walls = "(%s)" % " ".join(WALLS)
    for i, d in enumerate(("quadratic inverseDistance", "inverseDistance",
                           "inverseVolume")):
        s.append(("laplacian-%d" % (i + 1), "baseline",
                  "OpenFOAM displacementLaplacian, diffusivity %s%s" % (
                      d, " %s" % walls if "Distance" in d else ""),
                  "laplacian:" + d + (" " + walls if "Distance" in d else "")))
    return s


def carried_settings(methods):
    """The carried variant's rows: each method at Wendland C2 Rs 10 and 2
    (the library's defaults for everything else), the shape repair for rbf
    and rigidMotionRbf, displacementLaplacian's three diffusivities."""
    s = []
    for m in methods:
        for rs in ("10", "2"):
            s.append(("%s-c2-%s" % (m, rs), "carried",
                      "%s, Wendland C2 Rs %s" % (m, rs),
                      ["method", m, "kernel", "WendlandC2", "supportRadius", rs]))
    for m in ("rbf", "rigidMotionRbf"):
        s.append(("%s-c2-2-sr" % m, "carried",
                  "%s, Wendland C2 Rs 2, shapeRepair (minQuality 0.2, layers 3)" % m,
                  ["method", m, "kernel", "WendlandC2", "supportRadius", "2",
                   "shapeRepair", "{ minQuality 0.2; layers 3; }"]))
    return s + [x for x in settings("slatsAndFlaps") if x[1] == "baseline"]


CARRIED_METHODS = "rbf hybrid rigidMotionRbf"
CARRIED_BEGIN = "<!-- CARRIED_BEGIN: generated by tutorials/slatsAndFlaps/Allstudy -carried -->"
CARRIED_END = "<!-- CARRIED_END -->"

QUICK = ("rbf-c2-10", "hyb-g2", "rmr-c2-2")

CASES = {
    "fourElementAirfoil": dict(
        cap=360, angles=(15, 30, 45, 60), picture=("rbf-c2-10", "rmr-c0-19"),
        picture_angles=(60, 90), write=15, window=0.75, centre=(0.0, 0.0),
        angle_entry="omega constant %.17g;" % DEG, distance=0.05,
        thesis={"rbf-c2-10": "no inverted cell at 90°, mean f_ss 0.966 at 60°"}),
    "slatsAndFlaps": dict(
        cap=160, angles=(20, 40), picture=("rbf-c2-10", "hyb-ga-10-g2", "rmr-c2-2", "rmr-c2-2-sr"),
        picture_angles=(20, 40), write=20, window=0.55, centre=(0.0, -0.05),
        angle_entry="angle polynomial ((1 1));", distance=0.05,
        thesis={"rbf": "plain RBF: mean f_ss 0.90 to 0.93 at the setting",
                "hybrid": "the thesis's hybrid: inverted cells (failed)"}),
}
RATES = (("slat", 0.625), ("flap1", 0.5), ("flap2", 1.0))   # degrees per step
DIRECTIONS = ("down", "up")


def sh(cmd, cwd, log=None):
    """Run a shell command in cwd; its output to log (or discarded)."""
    with open(os.path.join(cwd, log) if log else os.devnull, "w") as out:
        return subprocess.call(["bash", "-c", cmd], cwd=cwd, stdout=out,
                               stderr=subprocess.STDOUT)


def foam(cwd, path, entry, value=None, remove=False):
    """Set (or remove) an entry; without value and remove: its value."""
    args = ["foamDictionary", "-precision", "17", "-entry", entry]
    args += ["-remove"] if remove else ["-value"] if value is None else ["-set", value]
    # PWD the cwd: OpenFOAM warns (on stdout) if not
    r = subprocess.run(args + [path], cwd=cwd, capture_output=True, text=True,
                       env=dict(os.environ, PWD=os.path.abspath(cwd)))
    if r.returncode != 0 and not remove:
        sys.exit("airfoilStudy: foamDictionary %s %s: %s" % (entry, path, r.stderr))
    return (r.stdout.strip().splitlines() or [""])[-1].strip()


def omega_entries(d, patch):
    """The omega entries of a moving patch's motion: its own, or those of
    the parts of a multiMotion (the carried flap2)."""
    dm = os.path.join(d, "constant/dynamicMeshDict")
    entry = "rbfQuaternionCoeffs/movingPatches/%s" % patch

    def found(e):
        return subprocess.run(["foamDictionary", "-entry", e, dm],
                              capture_output=True).returncode == 0
    if found(entry + "/omega"):
        return [entry + "/omega"]
    r = subprocess.run(["foamDictionary", "-entry", entry, "-keywords", dm],
                       capture_output=True, text=True)
    return [entry + "/" + k + "/omega" for k in r.stdout.split()
            if found(entry + "/" + k + "/omega")]


def deflect_up(d, moving):
    """Every omega of each moving patch's motion in constant/dynamicMeshDict
    negated, as the tutorial's Allrun -up does (the sign of its text turned:
    exact)."""
    for patch in moving:
        entries = omega_entries(d, patch)
        if not entries:
            sys.exit("airfoilStudy: no omega for %s in %s" % (patch, d))
        for entry in entries:
            omega = foam(d, "constant/dynamicMeshDict", entry)
            if not omega or " " in omega:
                sys.exit("airfoilStudy: %s in %s: not a number: '%s'" % (entry, d, omega))
            foam(d, "constant/dynamicMeshDict", entry,
                 omega[1:] if omega[0] == "-" else "-" + omega.lstrip("+"))


def carry_flap2(d):
    """flap2's motion replaced by the carried one of constant/flap2Carried
    (the tutorial's Allrun -carried)."""
    r = subprocess.run(["foamDictionary", "-precision", "17", "-entry", "flap2",
                        "-value", "constant/flap2Carried"], cwd=d,
                       capture_output=True, text=True,
                       env=dict(os.environ, PWD=os.path.abspath(d)))
    if r.returncode != 0 or "multiMotion" not in r.stdout:
        sys.exit("airfoilStudy: no flap2 multiMotion in %s/constant/flap2Carried" % d)
    foam(d, "constant/dynamicMeshDict", "rbfQuaternionCoeffs/movingPatches/flap2",
         r.stdout.strip())


# --------------------------------------------------------------------------
# The runs

def make_mesh(case_dir, mesh, scale):
    os.makedirs(mesh)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(case_dir, d), os.path.join(mesh, d))
        # slatsAndFlaps includes fourElementAirfoil's files by relative path
        for root, _, files in os.walk(os.path.join(mesh, d)):
            for f in files:
                path = os.path.join(root, f)
                text = open(path).read()
                if '"../../fourElementAirfoil/' in text:
                    with open(path, "w") as out:
                        out.write(text.replace('"../../fourElementAirfoil/',
                                               '"%s/' % AIRFOIL))
    funcs = os.path.join(AIRFOIL, "airfoilFunctions")
    rc = sh('. "$WM_PROJECT_DIR/bin/tools/RunFunctions" && . "%s" && '
            'airfoilMesh "%s" %s' % (funcs, os.path.join(AIRFOIL, "airfoil.py"),
                                     scale), mesh, "log.mesh")
    if rc != 0:
        sys.exit("airfoilStudy: the mesh failed: see %s/log.mesh" % mesh)


def new_case(mesh, d, cap, write, conf):
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for x in ("constant", "system"):
        shutil.copytree(os.path.join(mesh, x), os.path.join(d, x))
    shutil.copytree(os.path.join(mesh, "0.orig"), os.path.join(d, "0"))
    cd = "system/controlDict"
    foam(d, cd, "endTime", str(cap))
    foam(d, cd, "writeInterval", str(write))
    foam(d, cd, "functions", """{
        quality
        {
            type            meshQualityMetrics;
            libs            ("librbfQuaternionFunctionObjects.so");
            stopAtInverted  true;
            %s
            patches         (%s);
            distance        %g;
        }
    }""" % (conf["angle_entry"], " ".join(WALLS), conf["distance"]))


def set_coeffs(d, coeffs):
    dm = "constant/dynamicMeshDict"
    for k in ("method", "kernel", "supportRadius", "shapeParameter", "weight",
              "weightShapeParameter", "regularization", "hybridBlend",
              "rotationTaper", "shapeRepair"):
        foam(d, dm, "rbfQuaternionCoeffs/" + k, remove=True)
    # Every setting with the same (raised) limit: the thesis's Rs 10 gives
    # a condition estimate of 2.8e12 on this mesh
    foam(d, dm, "rbfQuaternionCoeffs/maxConditionNumber", "1e13")
    for k, v in zip(coeffs[::2], coeffs[1::2]):
        foam(d, dm, "rbfQuaternionCoeffs/" + k, v)


def set_laplacian(d, diffusivity, moving):
    """airfoilFunctions' laplacianMotion (the tutorials' Allrun -laplacian),
    kept (its originals not put back), then the diffusivity."""
    rc = sh('. "%s" && laplacianMotion %s && rm -f constant/*.allrunSave '
            'system/*.allrunSave' % (os.path.join(AIRFOIL, "airfoilFunctions"),
                                     " ".join(moving)), d)
    if rc != 0:
        sys.exit("airfoilStudy: laplacianMotion failed in %s" % d)
    foam(d, "constant/dynamicMeshDict", "displacementLaplacianCoeffs/diffusivity",
         diffusivity)


def run_case(d):
    t0 = time.time()
    rc = sh("moveDynamicMesh", d, ls.LOG)
    log = open(os.path.join(d, ls.LOG)).read()
    if rc == 0 and "\nEnd" in log:
        status = "ok"
    elif "RBF system cannot be trusted" in log:
        status = "rejected"
    else:
        status = "failed"
    return status, time.time() - t0


def written_times(d):
    out = []
    for x in os.listdir(d):
        try:
            out.append((float(x), x))
        except ValueError:
            pass
    return sorted(out)


def locate_invalid(d, run, mesh):
    """Restart the run from its last written time before its first invalid
    step to that step (no stopAtInverted); the cells with f_ss = 0 there.
    Returns a dict (step, cells, nearest patch and distance, position) or
    None."""
    crit, first, inverted = run.critical()
    if not inverted:
        return None
    step = int(round(first))
    cd = "system/controlDict"
    foam(d, cd, "startFrom", "latestTime")
    foam(d, cd, "endTime", str(step))
    foam(d, cd, "writeInterval", "1")
    foam(d, cd, "functions/quality/stopAtInverted", "false")
    sh("moveDynamicMesh", d, "log.moveDynamicMesh.invalid")
    name = ls.fmt_angle(step)
    field = os.path.join(d, name, "fSizeShape")
    if not os.path.exists(field):
        return {"step": step, "cells": None}
    fss = ls.read_cell_field(field, mesh.n_cells)
    xy = mesh.points(d, name)[:, :2]
    bad = [k for k, c in enumerate(mesh.tri_cells) if fss[c] <= 0]
    if not bad:
        return {"step": step, "cells": 0}
    centres = np.array([xy[mesh.tri_faces[k]].mean(axis=0) for k in bad])
    best = None
    for patch, edges in mesh.patch_edges.items():
        pts = xy[sorted({p for e in edges for p in e})]
        dist = np.sqrt(((centres[:, None, :] - pts[None, :, :]) ** 2).sum(axis=2)).min(axis=1)
        for i, v in enumerate(dist):
            if best is None or v < best[0]:
                best = (v, patch, centres[i])
        if patch == WALLS[0]:
            far = dist.copy()
        else:
            far = np.minimum(far, dist)
    return {"step": step, "cells": len(bad), "patch": best[1], "distance": best[0],
            "at": best[2], "farthest": float(far.max())}


# --------------------------------------------------------------------------
# The table

def deflections(step):
    return ", ".join("%s %g°" % (p, round(r * step, 3)) for p, r in RATES)


def where_text(loc):
    if not loc:
        return "—"
    if not loc.get("cells"):
        return "step %d (cells not located)" % loc["step"]
    return ("%d cell%s; nearest %.3f from %s at (%.3f, %.3f); farthest %.2f "
            "from the airfoil" % (loc["cells"], "s" if loc["cells"] > 1 else "",
                                   loc["distance"], loc["patch"],
                                   loc["at"][0], loc["at"][1], loc["farthest"]))


def main_table(w, runs, locs, conf, cap, slats, thesis=True):
    """The table of one direction's runs (or of the airfoil's rotation); the
    thesis's figures as rows marked ↳ if thesis."""
    angles = conf["angles"]
    if slats:
        cols = ["step %s (%s)" % (ls.fmt_angle(a), "the setting" if a == 40
                                  else deflections(a)) for a in angles]
        head = (["setting"] + ["%s, all cells" % c for c in cols]
                + ["%s, near" % c for c in cols[-1:]]
                + ["last valid step", "limit deflections", "first invalid cells"])
    else:
        head = (["setting"] + ["%s°" % ls.fmt_angle(a) for a in angles]
                + ["critical angle [°]", "first invalid cells"])
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for run in runs:
        label = ls.status_label(run)
        ok = run.status == "ok"
        cells = [ls.fmt_cell(run.at(a)) if ok else "—" for a in angles]
        crit = ls.critical_text(run, cap)
        loc = locs.get(run.id)
        if slats:
            cells += [ls.fmt_cell(run.at(angles[-1], "near:")) if ok else "—"]
            c, reached, inverted = run.critical() if ok and run.rows else (None, None, False)
            crit_step = (c if inverted else reached) if ok and run.rows else None
            if ok and run.rows and inverted and (c or 0) < 40:
                label += " — **fails before the setting**"
            limit = deflections(crit_step) + (" (cap)" if not inverted else "") \
                if crit_step is not None else "—"
            cells += [crit, limit]
        else:
            cells += [crit]
        where = where_text(loc)
        if loc:
            where = ("step %d (%s): " % (loc["step"], deflections(loc["step"]))
                     if slats else "%d°: " % loc["step"]) + where
        w("| %s | %s | %s |" % (label, " | ".join(cells), where))
        fig = conf["thesis"].get(run.id) or (
            conf["thesis"].get(run.group) if slats and run.group in ("rbf", "hybrid")
            and run is [r for r in runs if r.group == run.group][-1] else None)
        if fig and thesis:
            w("| ↳ *thesis: %s* |%s" % (fig, " |" * (len(head) - 1)))
    w("")


HEADINGS = {"down": "Down: slat nose down, flaps trailing edge down",
            "up": "Up: slat nose up, flaps trailing edge up (the omegas negated)"}


def write_table(path, case, runs, locs, conf, cap, mesh, scale, quick, seconds):
    """runs, locs: by direction ("down" only for the airfoil's rotation)."""
    out = []
    w = out.append
    slats = case == "slatsAndFlaps"
    angles = conf["angles"]
    dirs = [d for d in DIRECTIONS if d in runs]
    first = runs[dirs[0]]
    w("# %s: the thesis's settings on this mesh" % (
        "Slats and flaps" if slats else "Four-element airfoil"))
    w("")
    w("Generated by `tutorials/%s/Allstudy%s` from its runs: do not edit." % (
        case, " -quick" if quick else ""))
    meshtext = ("the **coarse mesh** (airfoil.py's sizes × %g, the tutorials' "
                "`-coarse`), %d points per z plane, %d cells" % (
                    scale, mesh.n_plane_points, mesh.n_cells)) if scale == 3 else (
        "meshScale %g: %d points per z plane, %d cells" % (
            scale, mesh.n_plane_points, mesh.n_cells))
    if slats and dirs == ["down"]:
        w("The main element fixed; the slat (nose down), flap1 and flap2 "
          "(trailing edge down) turning about their hinges at the tutorial's "
          "rates, %s per step, past the high-lift setting (step 40) until the "
          "first invalid mesh (at most %d steps). Mesh: %s." % (
              deflections(1), cap, meshtext))
    elif slats:
        w("The main element fixed; the slat, flap1 and flap2 turning about "
          "their hinges at the tutorial's rates, %s per step, %s, past the "
          "high-lift setting (step 40) until the first invalid mesh (at most "
          "%d steps). Mesh: %s." % (
              deflections(1),
              "down (the slat nose down, the flaps trailing edge down) and, "
              "in a second run of every setting, up by the same amounts (the "
              "tutorial's `Allrun -up`)" if len(dirs) == 2 else
              "up (the slat nose up, the flaps trailing edge up: the "
              "tutorial's `Allrun -up`)", cap, meshtext))
    else:
        w("The whole airfoil turning about the origin, 1° per step, until the "
          "first invalid mesh (at most %d°). Mesh: %s." % (cap, meshtext))
    w("Each cell: mean / standard deviation / minimum of the size-shape quality "
      "f_ss (doc/method.md section 5); *inverted*: the mesh was invalid by then "
      "(checkMesh's criterion: a non-positive volume or a wrongly oriented face "
      "pyramid). Near: the cells within %g of the airfoil's walls. Rows marked ↳ "
      "are the thesis's figures (doc/method.md section 6%s)." % (
          conf["distance"], "; in the down table: they are for the "
          "high-lift setting" if slats and len(dirs) == 2 else ""))
    w("")
    if slats and len(dirs) == 2:
        w("## The last valid step, down and up")
        w("")
        w("The setting is step 40 (slat 25°, flap1 20°, flap2 40°); the limit "
          "deflections are the step times the rates (the tables below).")
        w("")
        w("| setting | down | up |")
        w("|---|---|---|")
        up = {r.id: r for r in runs["up"]}
        for run in runs["down"]:
            w("| %s | %s | %s |" % (run.label, ls.critical_text(run, cap),
                                    ls.critical_text(up[run.id], cap)
                                    if run.id in up else "—"))
        w("")
    for d in dirs:
        if slats and "up" in dirs:
            w("## " + HEADINGS[d])
            w("")
        main_table(w, runs[d], locs[d], conf, cap, slats, thesis=d == "down")
    if not slats:
        w("## Near the airfoil")
        w("")
        w("The same statistics for the %d cells whose centre is within %g of "
          "the airfoil's walls." % (first[0].rows[0]["near:cells"] if first[0].rows
                                    else 0, conf["distance"]))
        w("")
        w("| setting | " + " | ".join("%s°" % ls.fmt_angle(a) for a in angles)
          + " | critical angle [°] |")
        w("|---|" + "---|" * len(angles) + "---|")
        for run in first:
            if run.status == "ok" and run.rows:
                w("| %s | %s | %s |" % (
                    run.label, " | ".join(ls.fmt_cell(run.at(a, "near:"))
                                          for a in angles), ls.critical_text(run, cap)))
        w("")
    w("## Notes")
    w("")
    w("- Each run: `moveDynamicMesh` on its own copy of the mesh (made once by "
      "the tutorials' `airfoilFunctions`: airfoil.py, gmsh, gmshToFoam, "
      "changeDictionary, checkMesh), with the `meshQualityMetrics` function "
      "object measuring every step against the initial mesh and ending the "
      "run at the first invalid cell (`stopAtInverted`). `maxConditionNumber "
      "1e13` for every setting (the thesis's Rs 10 gives 2.8e12 on this mesh).")
    if "up" in dirs:
        w("- Up: the run's `constant/dynamicMeshDict` with the omegas of "
          "`rbfQuaternionCoeffs/movingPatches` (slat, flap1, flap2) negated, "
          "to the last digit, as the tutorial's `Allrun -up` does, before "
          "anything else is set; displacementLaplacian's motions are made "
          "from those entries (below), so it deflects up too.")
    w("- First invalid cells: each stopped run restarted from its last written "
      "time to its first invalid step without `stopAtInverted`; the cells the "
      "function object gives f_ss = 0 there (valid cells never get 0) are "
      "located: how many, the one nearest a wall (its centre, the wall, the "
      "distance) and the largest distance of one from the airfoil.")
    w("- The hybrid rows marked *hybridBlend thesis* use the thesis's blend, set "
      "explicitly (the library's default is now `gapAware`, the repaired "
      "blend); rigidMotionRbf (polynomial true and `rotationTaper` a quarter "
      "of the moving patches' extent, its defaults; the row marked "
      "*rotationTaper 0* without the taper) and the gapAware hybrid are not "
      "in the thesis.")
    w("- displacementLaplacian: OpenFOAM's own solver with three diffusivities "
      "(the tutorial's `dynamicMeshDict.laplacian` has the first), the "
      "elements' motion as `solidBodyMotionDisplacement` (the tutorials' "
      "`Allrun -laplacian`).")
    w("- The thesis's mesh is not available: its figures compare rankings, "
      "not values. This mesh's initial minimum f_ss: %s." % ls.initial_min(first))
    pictured = " and ".join(r.label for r in first if r.id in conf["picture"])
    if len(dirs) == 2:
        w("- Picture (`doc/%sStudy.png`): the mesh around the airfoil coloured "
          "by f_ss, at steps %s down (the left two) and up (the right two), "
          "%s." % (case, " and ".join(ls.fmt_angle(a) for a in
                                     conf["picture_angles"]), pictured))
    else:
        w("- Picture (`doc/%sStudy.png`): the mesh around the airfoil coloured by "
          "f_ss, %s." % (case, pictured))
    n = sum(len(runs[d]) for d in dirs)
    w("- The study took %d s (%d runs%s)." % (
        seconds, n, ": %d settings, down and up" % len(first)
        if len(dirs) == 2 else ""))
    w("")
    with open(path, "w") as f:
        f.write("\n".join(out))


def write_carried(path, runs, locs, cap, mesh, scale, quick, seconds, methods):
    """The carried variant's section of doc/slatsAndFlapsStudy.md, between
    its markers."""
    out = []
    w = out.append
    dirs = [d for d in DIRECTIONS if d in runs]
    w(CARRIED_BEGIN)
    w("")
    w("## Carried flap2: flap2 carried by flap1 (`Allrun -carried`)")
    w("")
    w("Generated by `tutorials/slatsAndFlaps/Allstudy -carried%s%s` from its "
      "runs: do not edit (`Allstudy` without `-carried` rewrites the rest "
      "of this file and keeps this section as it is)." % (
          " -quick" if quick else "",
          "" if methods == CARRIED_METHODS.split() else
          " -methods \"%s\"" % " ".join(methods)))
    w("flap2 carried by flap1 (`constant/flap2Carried`, OpenFOAM's "
      "`multiMotion`): flap1's turn about its hinge (0.22, -0.06), 0.5° per "
      "step, composed with flap2's own turn about a hinge on flap1, 0.02 "
      "behind and 0.06 below flap1's trailing edge ((0.405, -0.088975) in "
      "the reference position, carried by flap1), 0.5° per step: flap2 "
      "turns 1° per step in all, the slat as above, so step 40 is the same "
      "setting (slat 25°, flap1 20°, flap2 40°) reached another way: flap2 "
      "is not turned about a fixed point. The slot between the flaps, 0.015 "
      "wide, stays 0.0138 to 0.0153 to the setting both ways, then opens "
      "down and closes up (touching at step 119; `airfoil.py -info`). %s, "
      "until the first invalid mesh (at most %d steps). Mesh: %s." % (
          "Down and up" if len(dirs) == 2 else dirs[0].capitalize(), cap,
          "the coarse mesh (sizes × 3), %d cells" % mesh.n_cells if scale == 3
          else "meshScale %g, %d cells" % (scale, mesh.n_cells)))
    w("")
    head = ["setting"]
    for d in dirs:
        head += ["last valid step, %s" % d]
    for d in dirs:
        head += ["step 40, %s: f_ss all cells" % d]
    for d in dirs:
        head += ["first invalid cells, %s" % d]
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    by = {d: {r.id: r for r in runs[d]} for d in dirs}
    for run in runs[dirs[0]]:
        cells = [ls.status_label(run)]
        rs = [by[d].get(run.id) for d in dirs]
        cells += [ls.critical_text(r, cap) if r else "—" for r in rs]
        cells += [ls.fmt_cell(r.at(40)) if r and r.status == "ok" and r.rows
                  else "—" for r in rs]
        for d in dirs:
            loc = locs[d].get(run.id)
            cells.append("step %d: %s" % (loc["step"], where_text(loc))
                         if loc else "—")
        w("| " + " | ".join(cells) + " |")
    w("")
    w("- The settings: `method`, `kernel WendlandC2` and `supportRadius`, "
      "everything else the library's defaults (hybrid: the `gapAware` blend "
      "and its default Gaussian weight; rigidMotionRbf: its rotation "
      "taper); the shapeRepair rows the tutorial's repair; "
      "displacementLaplacian as above. `maxConditionNumber 1e13`, the "
      "function object and the location of the first invalid cells as "
      "above; up: every omega negated, flap2's two included. Methods: %s "
      "(`Allstudy -carried -methods \"a b\"` for others)." % ", ".join(methods))
    w("- These runs took %d s (%d runs)." % (
        seconds, sum(len(runs[d]) for d in dirs)))
    w("")
    w(CARRIED_END)
    w("")
    with open(path, "w") as f:
        f.write("\n".join(out))


def carried_section(text):
    """The carried section of a study file's text ("" if none)."""
    if CARRIED_BEGIN not in text:
        return ""
    begin = text.index(CARRIED_BEGIN)
    end = text.find(CARRIED_END, begin)
    end = len(text) if end < 0 else end + len(CARRIED_END)
    return text[begin:end].strip("\n") + "\n"


def splice_carried(doc, section):
    """doc with its carried section replaced by section (appended if it
    had none)."""
    text = open(doc).read() if os.path.exists(doc) else ""
    old = carried_section(text)
    text = text.replace(old, "") if old else text
    text = text.rstrip("\n") + "\n\n" + section.strip("\n") + "\n"
    with open(doc, "w") as f:
        f.write(text)


def run_settings(todo, dirs, study, mesh_case, mesh, conf, cap, moving,
                 carried=False):
    """Every setting of todo in every direction: runs and first invalid
    cells by direction."""
    cases = os.path.join(study, "cases")
    runs = {x: [] for x in dirs}
    locs = {x: {} for x in dirs}
    for direction in dirs:
        if len(dirs) > 1:
            print("Deflecting %s:" % direction, flush=True)
        for sid, group, label, coeffs in todo:
            rel = sid if direction == "down" else os.path.join("up", sid)
            d = os.path.join(cases, rel)
            new_case(mesh_case, d, cap, conf["write"], conf)
            if carried:
                carry_flap2(d)
            if direction == "up":
                deflect_up(d, moving)      # before laplacianMotion reads them
            if isinstance(coeffs, str):
                set_laplacian(d, coeffs.split(":", 1)[1], moving)
            else:
                set_coeffs(d, coeffs)
            status, secs = run_case(d)
            run = ls.Run(study, [sid, group, label, sid, status, rel, ""])
            note = ls.critical_text(run, cap)
            if status == "ok" and run.rows:
                loc = locate_invalid(d, run, mesh)
                if loc:
                    locs[direction][sid] = loc
                    note += "; first invalid at %d: %s" % (loc["step"], where_text(loc))
            # keep the pictures' times and the first invalid step only
            keep = {ls.fmt_angle(a) for a in conf["picture_angles"]} \
                if sid in conf["picture"] and not carried else set()
            if sid in locs[direction]:
                keep.add(ls.fmt_angle(locs[direction][sid]["step"]))
            for t, name in written_times(d):
                if t > 0 and name not in keep:
                    shutil.rmtree(os.path.join(d, name))
            print("  %-72s %s (%.1f s)" % (label, note, secs), flush=True)
            runs[direction].append(run)
    return runs, locs


# --------------------------------------------------------------------------

def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("--mesh-scale", type=float, default=3)
    p.add_argument("--cap", type=int)
    p.add_argument("--quick", "-quick", action="store_true")
    p.add_argument("--only", default="", help="comma-separated setting ids")
    p.add_argument("--direction", "-direction", choices=("down", "up", "both"),
                   help="slatsAndFlaps: the deflections run (default both)")
    p.add_argument("--carried", "-carried", action="store_true",
                   help="slatsAndFlaps: only the carried variant's rows")
    p.add_argument("--methods", "-methods", default=CARRIED_METHODS,
                   help="the carried rows' methods (default \"%s\")"
                   % CARRIED_METHODS)
    args = p.parse_args()
    t_start = time.time()

    case, conf = args.case, CASES[args.case]
    if case != "slatsAndFlaps" and args.direction not in (None, "down"):
        p.error("--direction: slatsAndFlaps only")
    dirs = ["down"] if case != "slatsAndFlaps" else \
        list(DIRECTIONS) if args.direction in (None, "both") else [args.direction]
    if args.carried and case != "slatsAndFlaps":
        p.error("--carried: slatsAndFlaps only")
    case_dir = os.path.join(TUTORIALS, case)
    study = os.path.join(case_dir, "study")
    if args.carried:                    # its own runs: the others' kept
        study = os.path.join(study, "carried")
    cases = os.path.join(study, "cases")
    results = os.path.join(study, "results")
    cap = args.cap or (40 if args.quick and case == "slatsAndFlaps" else
                       30 if args.quick else conf["cap"])
    for d in (cases, results):
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)

    mesh_case = os.path.join(cases, "mesh")
    print("Mesh: airfoilMesh, meshScale %g, in %s" % (args.mesh_scale, mesh_case))
    make_mesh(case_dir, mesh_case, args.mesh_scale)
    mesh = ls.Mesh2D(mesh_case, bodies=WALLS)
    moving = WALLS if case == "fourElementAirfoil" else ("slat", "flap1", "flap2")

    methods = args.methods.split()
    todo = carried_settings(methods) if args.carried else settings(case)
    if args.quick:
        todo = [s for s in todo if s[0] in QUICK or s[0] == "laplacian-1"
                or args.carried and s[0] in ("rbf-c2-10", "rigidMotionRbf-c2-2")]
    if args.only:
        todo = [s for s in todo if s[0] in args.only.split(",")]
    runs, locs = run_settings(todo, dirs, study, mesh_case, mesh, conf, cap,
                              moving, carried=args.carried)
    full = not args.quick and not args.only and args.mesh_scale == 3 \
        and len(dirs) == (2 if case == "slatsAndFlaps" else 1) \
        and os.path.isdir(os.path.join(TUTORIALS, "..", "src"))
    doc = os.path.join(TUTORIALS, "..", "doc")

    if args.carried:
        table = os.path.join(results, "carried.md")
        write_carried(table, runs, locs, cap, mesh, args.mesh_scale,
                      args.quick, time.time() - t_start, methods)
        for direction in dirs:
            ls.plot_quality(os.path.join(results, "quality_vs_angle%s.png" % (
                "" if direction == "down" else "_up")), runs[direction], cap)
        if full:
            splice_carried(os.path.join(doc, "slatsAndFlapsStudy.md"),
                           open(table).read())
            print("Its section of doc/slatsAndFlapsStudy.md replaced")
        print(open(table).read())
        return

    table = os.path.join(results, "table.md")
    write_table(table, case, runs, locs, conf, cap, mesh, args.mesh_scale,
                args.quick, time.time() - t_start)
    picture = os.path.join(results, "fss.png")
    angle_text = (lambda a: "step %s" % ls.fmt_angle(a)) \
        if case == "slatsAndFlaps" else None
    angles = [a for a in conf["picture_angles"] if a <= cap]
    panels = []
    for sid in conf["picture"]:
        row = []
        for direction in dirs:
            for run in runs[direction]:
                if run.id == sid:
                    # the direction in the titles (if up is run), long
                    # labels on two lines (not across the next panel)
                    run = copy.copy(run)
                    if case == "slatsAndFlaps" and dirs != ["down"]:
                        run.label += ", " + direction
                    run.label = textwrap.fill(run.label, 60)
                    row += [(run, a) for a in angles]
        if row:
            panels.append(row)
    if panels and angles:
        ls.plot_fields(picture, None, None, angles, mesh, conf["window"],
                       centre=conf["centre"], subject="the airfoil",
                       angle_text=angle_text, panels=panels)
    else:                   # fourElementAirfoil -quick: its cap before 60°
        print("No picture: none of its steps or angles run (%s)" % ", ".join(
            ls.fmt_angle(a) for a in conf["picture_angles"]))
    for direction in dirs:
        ls.plot_quality(os.path.join(results, "quality_vs_angle%s.png" % (
            "" if direction == "down" else "_up")), runs[direction], cap)
    if full:
        # the carried variant's section (Allstudy -carried) kept
        target = os.path.join(doc, "%sStudy.md" % case)
        kept = carried_section(open(target).read()) \
            if os.path.exists(target) else ""
        shutil.copyfile(table, target)
        if kept:
            splice_carried(target, kept)
        shutil.copyfile(picture, os.path.join(doc, "%sStudy.png" % case))
        print("Copied to doc/%sStudy.md and doc/%sStudy.png" % (case, case))
    print(open(table).read())


if __name__ == "__main__":
    main()
