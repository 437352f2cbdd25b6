#!/usr/bin/env python3
"""The aircraft study: the thesis's settings on the pitching aircraft.

Run by tutorials/aircraft/Allstudy (the OpenFOAM environment and the
libraries set up).  The aircraft (../aircraft.geo) pitches nose up about the
lateral axis y, 1 degree per step, inside its fixed sphere of radius 40; each
setting is one moveDynamicMesh on its own copy of one mesh (made once: gmsh,
gmshToFoam, changeDictionary, checkMesh, the tutorial's steps), with the
meshQualityMetrics function object ending the run at the first invalid mesh
(checkMesh's criterion: a non-positive cell volume or a wrongly oriented face
pyramid), at the cap (90 degrees, the tutorial's -limit) at the latest.

Settings: plain RBF, Wendland C0 (Rs 40) and Wendland C2 (Rs 21, 40); the
thesis's hybrid (hybridBlend thesis) and the gapAware hybrid, Wendland C2
(Rs 40), the default Gaussian weight; rigidMotionRbf, Wendland C2 (Rs 40), the
tutorial's setting, and Wendland C0 (Rs 40); OpenFOAM's displacementLaplacian
with seven diffusivities.  Everything else as the tutorial's constant/dynamicMeshDict
has it (the library's defaults: the data reduction on this mesh's boundary,
maxConditionNumber 1e12).

The runs, their steps and the table's statistics use the airfoil and leaf
studies' machinery (../../fourElementAirfoil/study/airfoilStudy.py and
../../sycamoreLeaf/study/leafStudy.py).  Output: study/cases/<setting>/ (the
runs), study/results/table.md and quality_vs_angle.png (mean and minimum
f_ss against the pitch), and for the full study copies in doc/
(aircraftStudy.md, aircraftStudy.png).

Options: --mesh-scale S (default 1, the tutorial's mesh; 3 is its -coarse),
--quick (the coarse mesh, four settings, cap 15; doc/ is not written),
--cap N, --only ID,... (those settings; doc/ is not written).
"""

import argparse
import math
import os
import re
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
AIRCRAFT = os.path.dirname(HERE)                       # tutorials/aircraft
TUTORIALS = os.path.dirname(AIRCRAFT)
sys.path.insert(0, os.path.join(TUTORIALS, "fourElementAirfoil", "study"))
import airfoilStudy as af                                # noqa: E402

ls = af.ls                                               # leafStudy
DEG = math.pi / 180
CAP = 90
ANGLES = (5, 10, 15, 30, 60, 90)
NEAR = 0.5              # near-wall cells: centre within this of the aircraft


def settings():
    """(id, group, label, coeffs or "laplacian:<diffusivity>", thesis
    critical pitch or None)."""
    s = []
    for k, rs, thesis in (("WendlandC0", "40", 5), ("WendlandC2", "21", 12),
                          ("WendlandC2", "40", 16)):
        s.append(("rbf-%s-%s" % (k[-2:].lower(), rs), "rbf",
                  "RBF, Wendland %s, Rs %s" % (k[-2:], rs),
                  ["method", "rbf", "kernel", k, "supportRadius", rs], thesis))
    c2 = ["kernel", "WendlandC2", "supportRadius", "40"]
    # The weight as measured (the default was 1 then; it is now 2 over the
    # moving patches' extent, 0.12 here)
    w1 = ["weightShapeParameter", "1"]
    s.append(("hyb-thesis", "hybrid",
              "Hybrid (hybridBlend thesis), Wendland C2 Rs 40, Gaussian weight",
              ["method", "hybrid", "hybridBlend", "thesis"] + c2 + w1, 4))
    s.append(("hyb-ga", "new",
              "Hybrid (hybridBlend gapAware), Wendland C2 Rs 40, Gaussian weight",
              ["method", "hybrid", "hybridBlend", "gapAware"] + c2 + w1, None))
    s.append(("rmr-c2-40", "new", "rigidMotionRbf, Wendland C2 Rs 40 (the tutorial's)",
              ["method", "rigidMotionRbf"] + c2, None))
    s.append(("rmr-c0-40", "new", "rigidMotionRbf, Wendland C0 Rs 40",
              ["method", "rigidMotionRbf", "kernel", "WendlandC0",
               "supportRadius", "40"], None))
    # The first is the tutorial's; inversePointDistance stops with a
    # floating-point exception in v1912 on this mesh
    for i, d in enumerate(("quadratic inverseDistance (aircraft)",
                           "inverseDistance (aircraft)", "uniform",
                           "quadratic inverseVolume (aircraft)",
                           "quadratic quadratic inverseDistance (aircraft)",
                           "quadratic inverseFaceDistance (aircraft)",
                           "exponential 5 inverseDistance (aircraft)")):
        s.append(("laplacian-%d" % (i + 1), "baseline",
                  "OpenFOAM displacementLaplacian, diffusivity %s" % d,
                  "laplacian:" + d, None))
    return s


QUICK = ("rbf-c2-21", "hyb-thesis", "rmr-c2-40", "laplacian-1")


# --------------------------------------------------------------------------
# The runs

def make_mesh(mesh, scale):
    """The tutorial's mesh steps (its Allrun) in a copy of the case; the
    mesh's size from checkMesh (points, cells, the aircraft's points)."""
    os.makedirs(mesh)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(AIRCRAFT, d), os.path.join(mesh, d))
    shutil.copy(os.path.join(AIRCRAFT, "aircraft.geo"), mesh)
    steps = ("gmsh -3 -format msh22 -setnumber meshScale %g aircraft.geo "
             "-o aircraft.msh" % scale, "gmshToFoam aircraft.msh",
             "changeDictionary", "checkMesh")
    for cmd in steps:
        log = "log." + cmd.split()[0]
        if af.sh(cmd, mesh, log) != 0:
            sys.exit("aircraftStudy: %s failed: see %s/%s" % (cmd, mesh, log))
    os.remove(os.path.join(mesh, "aircraft.msh"))
    text = open(os.path.join(mesh, "log.checkMesh")).read()
    if "\nMesh OK." not in text:
        sys.exit("aircraftStudy: the initial mesh fails checkMesh: see %s/log.checkMesh"
                 % mesh)
    size = {k: int(re.search(r"^\s*%s:\s+(\d+)" % k, text, re.M).group(1))
            for k in ("points", "cells")}
    for patch in ("aircraft", "outer"):
        size[patch] = int(re.search(r"^\s*%s\s+(\d+)\s+(\d+)" % patch, text,
                                    re.M).group(2))
    size["boundary"] = size["aircraft"] + size["outer"]
    return size


def new_case(mesh, d, cap, conf):
    """The airfoil study's case (controlDict, the function object), its
    near-wall statistics about the aircraft."""
    af.new_case(mesh, d, cap, cap, conf)
    af.foam(d, "system/controlDict", "functions/quality/patches", "(aircraft)")


def from_log(run, pattern):
    """The first group of a pattern in a run's log, or "—"."""
    path = os.path.join(run.case, ls.LOG)
    text = open(path).read() if os.path.exists(path) else ""
    m = re.search(pattern, text)
    return m.group(1).strip() if m else "—"


# --------------------------------------------------------------------------
# The table

def mesh_text(scale, size):
    name = {1: "the tutorial's default mesh (", 3: "the **coarse mesh** (`-coarse`, "}
    return "%smeshScale %g): %d points, %d tetrahedra, %d points on the aircraft" % (
        name.get(scale, "("), scale, size["points"],
        size["cells"], size["aircraft"])


def write_table(path, runs, todo, cap, scale, size, quick, seconds):
    thesis = {s[0]: s[4] for s in todo}
    angles = [a for a in ANGLES if a <= cap]
    out = []
    w = out.append
    w("# Aircraft: the thesis's settings on the pitching aircraft")
    w("")
    w("Generated by `tutorials/aircraft/Allstudy%s%s` from its runs: do not edit." % (
        " -quick" if quick else " -coarse" if scale == 3 else
        "" if scale == 1 else " -meshScale %g" % scale,
        " -cap %d" % cap if cap != CAP and not quick else ""))
    w("")
    w("The aircraft pitching nose up about the lateral axis y through the origin, "
      "1° per step, inside its fixed sphere of radius 40, until the first invalid "
      "mesh (at most %d°). Mesh: %s." % (cap, mesh_text(scale, size)))
    if scale != 1:
        w("Not the tutorial's default mesh (meshScale 1: 77,295 points, 462,729 "
          "tetrahedra): on this shared 2-core machine it took about 24 s of wall "
          "time a step (16 s CPU; the motion itself 0.6 s, the rest the function "
          "object's quality measure and moveDynamicMesh's own mesh check), too "
          "slow for up to %d steps of %d settings; `Allstudy` without `-coarse` "
          "runs it. The critical pitch on the default mesh, to 360°, is in "
          "[aircraftBenchmark.md](aircraftBenchmark.md) (its `-critical`)."
          % (cap, len(runs)))
    w("Each cell: mean / standard deviation / minimum of the size-shape quality "
      "f_ss over all cells at that pitch; *inverted*: the mesh was invalid by "
      "then. Critical pitch: the last valid step (checkMesh's criterion: a "
      "non-positive cell volume or a wrongly oriented face pyramid, as the "
      "`meshQualityMetrics` function object counts them). The thesis's column: "
      "its critical pitch for its own aircraft mesh (87,965 points, 5,836 on the "
      "boundary, 511,888 tetrahedra).")
    w("")
    head = (["setting"] + ["%d°" % a for a in angles]
            + ["critical pitch [°]", "thesis [°]", "first invalid mesh", "centres",
               "run [s]"])
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for run in runs:
        ok = run.status == "ok"
        cells = [ls.fmt_cell(run.at(a)) if ok else "—" for a in angles]
        fig = thesis.get(run.id)
        w("| %s | %s | %s | %s | %s | %s | %.0f |" % (
            ls.status_label(run), " | ".join(cells), ls.critical_text(run, cap),
            fig if fig is not None else "—",
            from_log(run, r"invalid for OpenFOAM: (.*)"),
            from_log(run, r"rbfQuaternion: set-up: (\d+) centres"), run.wall))
    w("")
    near = [r for r in runs if r.rows and "near:cells" in r.rows[0]]
    if near:
        w("## Near the aircraft")
        w("")
        w("The same statistics for the %d cells whose centre is within %g of the "
          "aircraft (patch `aircraft`)." % (near[0].rows[0]["near:cells"], NEAR))
        w("")
        w("| setting | " + " | ".join("%d°" % a for a in angles)
          + " | critical pitch [°] |")
        w("|---|" + "---|" * len(angles) + "---|")
        for run in near:
            w("| %s | %s | %s |" % (
                run.label, " | ".join(ls.fmt_cell(run.at(a, "near:")) for a in angles),
                ls.critical_text(run, cap)))
        w("")
    w("## Notes")
    w("")
    lap = [r for r in runs if r.group == "baseline" and r.status == "ok" and r.rows]
    if lap:
        best = max(lap, key=ls.critical_value)
        w("- The best displacementLaplacian: %s, critical pitch %s." % (
            best.label.split("diffusivity ", 1)[1], ls.critical_text(best, cap)))
    for run in runs:
        low = [(a, run.at(a)[2]) for a in angles
               if isinstance(run.at(a), tuple) and run.at(a)[2] < 5e-4]
        if low:
            w("- %s: minimum f_ss %s, below 0.0005 but valid (a nearly degenerate "
              "cell)." % (run.label, ", ".join("%.2g at %d°" % (v, a) for a, v in low)))
    w("- Each run: `moveDynamicMesh` on its own copy of the mesh (made once with "
      "the tutorial's steps: gmsh `aircraft.geo`, gmshToFoam, changeDictionary, "
      "checkMesh), the `meshQualityMetrics` function object measuring every step "
      "against the initial mesh and ending the run at the first invalid mesh "
      "(`stopAtInverted`; *first invalid mesh* is its report). This mesh's "
      "initial minimum f_ss: %s." % ls.initial_min(runs))
    w("- The rbfQuaternion settings are the tutorial's `constant/dynamicMeshDict` "
      "with the method, kernel and support radius of the row: the library's "
      "defaults otherwise, among them the data reduction (`reduction auto`) and "
      "`maxConditionNumber 1e12`. *centres*: the RBF centres of its set-up, of "
      "the mesh's %d boundary points (fewer: the reduction chose them). The hybrid "
      "rows use the Gaussian weight with weightShapeParameter 1 (the default "
      "when measured); "
      "*hybridBlend thesis* is the thesis's blend, set explicitly (the "
      "library's default is `gapAware`). rigidMotionRbf and the gapAware hybrid "
      "are not in the thesis." % size["boundary"])
    w("- displacementLaplacian: OpenFOAM's own solver, the tutorial's "
      "`constant/dynamicMeshDict.laplacian` with the diffusivity of the row (the "
      "first is the tutorial's) and its `system/fvSolution` (GAMG to 1e-10: one "
      "V-cycle a step, see `doc/aircraftBenchmark.md`), the aircraft's motion as "
      "a `solidBodyMotionDisplacement` (the tutorial's `Allrun -laplacian`).")
    w("- The thesis's aircraft mesh is not available: its critical pitches "
      "compare rankings, not values.")
    w("- Picture (`doc/aircraftStudy.png`): mean and minimum f_ss (all cells) "
      "against the pitch, every setting, up to its last valid step.")
    w("- The study took %d s of wall time (%d runs) on a shared 2-core machine; "
      "*run [s]*: each moveDynamicMesh." % (seconds, len(runs)))
    w("")
    with open(path, "w") as f:
        f.write("\n".join(out))


# --------------------------------------------------------------------------

def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mesh-scale", type=float, default=1)
    p.add_argument("--coarse", "-coarse", action="store_true",
                   help="the coarse mesh, --mesh-scale 3")
    p.add_argument("--cap", type=int)
    p.add_argument("--quick", "-quick", action="store_true")
    p.add_argument("--only", default="", help="comma-separated setting ids")
    args = p.parse_args()
    t_start = time.time()

    scale = 3 if args.coarse or args.quick else args.mesh_scale
    cap = args.cap or (15 if args.quick else CAP)
    cases = os.path.join(HERE, "cases")
    results = os.path.join(HERE, "results")
    for d in (cases, results):
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)

    mesh = os.path.join(cases, "mesh")
    print("Mesh: meshScale %g in %s" % (scale, mesh), flush=True)
    size = make_mesh(mesh, scale)
    print("  %s (%.0f s)" % (mesh_text(scale, size), time.time() - t_start),
          flush=True)
    conf = {"angle_entry": "omega constant %.17g;" % DEG, "distance": NEAR}

    todo = settings()
    if args.quick:
        todo = [s for s in todo if s[0] in QUICK]
    if args.only:
        todo = [s for s in todo if s[0] in args.only.split(",")]
    print("Runs: 1 degree per step up to %d degrees, or the first invalid mesh"
          % cap, flush=True)
    runs = []
    for sid, group, label, coeffs, _ in todo:
        d = os.path.join(cases, sid)
        new_case(mesh, d, cap, conf)
        if isinstance(coeffs, str):
            af.set_laplacian(d, coeffs.split(":", 1)[1], ("aircraft",))
        else:
            af.set_coeffs(d, coeffs)
        status, secs = af.run_case(d)
        run = ls.Run(HERE, [sid, group, label, sid, status, sid, ""])
        run.wall = secs
        for t, name in af.written_times(d):       # no fields are needed
            if t > 0:
                shutil.rmtree(os.path.join(d, name))
        print("  %-72s %s (%.0f s)" % (label, ls.critical_text(run, cap), secs),
              flush=True)
        runs.append(run)

    table = os.path.join(results, "table.md")
    write_table(table, runs, todo, cap, scale, size, args.quick,
                time.time() - t_start)
    picture = os.path.join(results, "quality_vs_angle.png")
    ls.plot_quality(picture, runs, cap)
    if not args.quick and not args.only \
            and os.path.isdir(os.path.join(TUTORIALS, "..", "src")):
        doc = os.path.join(TUTORIALS, "..", "doc")
        shutil.copyfile(table, os.path.join(doc, "aircraftStudy.md"))
        shutil.copyfile(picture, os.path.join(doc, "aircraftStudy.png"))
        print("Copied to doc/aircraftStudy.md and doc/aircraftStudy.png")
    print(open(table).read())


if __name__ == "__main__":
    main()
