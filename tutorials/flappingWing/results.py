#!/usr/bin/python3
"""The figures of a flappingWing run, from its logs and postProcessing/.

Usage
    results.py LOG...                 (in the case directory)
    results.py -compare [-o FILE.md] [-wall S] [-load TEXT] [-quick] CASE...

LOG: the run's pimpleFoam logs in time order (log.pimpleFoam, then the
restarts' log.pimpleFoam.from<time>).  Prints key value lines (Allrun
writes them to log.result):

    mode, solver, method     the wing's motion (log.settings) and the
                             motion solver (rbfQuaternion's set-up line)
    cells, deltaT, steps, endTime
    continuity               the largest of every step's last continuity
                             error ("sum local"), and of all correctors
    courant                  the largest Courant number
    motionTime               rbfQuaternion's own time for the motion, per
                             step ("total" of its log line: median, mean,
                             max over the steps after the first; seconds,
                             wall clock)
    updateTime               mesh.update() per step as motionTimer (the
                             LD_PRELOAD timer of Allcompare) measured it,
                             when the log has it: median wall and CPU
    stepTime                 the whole step (differences of
                             ExecutionTime, CPU): median
    quality                  the meshQualityMetrics table: the worst mean
                             f_ss, the smallest f_ss, the smallest near the
                             wing, the most invalid cells, over all steps
    heave, pitch             the largest |heave| [chord] and |pitch| [deg]
                             of the wing (postProcessing/body/0/state.dat,
                             sixDoF)

-compare: the tables of Allcompare (doc/flappingWingStudy.md) from the
cases' log.result, log.settings, log.status and quality tables; -wall
and -load are the study's wall time and the machine's load for its text.
"""

import glob
import math
import os
import re
import statistics
import sys


def read_pairs(path, separator):
    """key -> value of a file of key<separator>value lines ('#' lines are
    comments; none if the file is missing)."""
    out = {}
    if os.path.isfile(path):
        for line in open(path):
            line = line.strip()
            if line and not line.startswith("#"):
                key, _, value = line.partition(separator)
                out[key] = value
    return out


def read_settings(case="."):
    """Allrun's record of the run's settings (log.settings)."""
    return read_pairs(os.path.join(case, "log.settings"), "=")


def parse_logs(logs):
    """Per-step figures of the pimpleFoam logs (a later log's steps replace
    an earlier one's)."""
    steps = {}
    setup = None
    for log in logs:
        time = None
        last_exec = None
        pending_co = None
        for line in open(log):
            line = line.rstrip("\n")
            m = re.match(r"^Time = (\S+)$", line)
            if m:
                time = float(m.group(1))
                steps[time] = {"cont": [], "co": pending_co, "motion": None,
                               "update": None, "exec": None}
                pending_co = None
                continue
            if setup is None and line.startswith("rbfQuaternion: set-up:"):
                setup = line
            if line.startswith("Courant Number mean"):
                # printed before "Time = ": the flux the next step starts
                # from
                pending_co = float(line.split()[-1])
                continue
            if time is None:
                continue
            s = steps[time]
            m = re.search(r"time step continuity errors : sum local = "
                          r"([-+0-9.eE]+)", line)
            if m:
                s["cont"].append(float(m.group(1)))
            m = re.match(r"^rbfQuaternion: step \d+ time \S+: .*total "
                         r"([-+0-9.eE]+) s", line)
            if m:
                s["motion"] = float(m.group(1))
            m = re.match(r"^motionTimer: update wall ([-+0-9.eE]+) s cpu "
                         r"([-+0-9.eE]+) s", line)
            if m:
                s["update"] = (float(m.group(1)), float(m.group(2)))
            m = re.match(r"^ExecutionTime = ([-+0-9.eE]+) s", line)
            if m:
                e = float(m.group(1))
                if last_exec is not None:
                    s["exec"] = e - last_exec
                last_exec = e
    return steps, setup


def quality_rows(case="."):
    """The meshQualityMetrics rows of every start time, by time."""
    rows = {}
    for path in sorted(glob.glob(os.path.join(
            case, "postProcessing", "quality", "*", "meshQualityMetrics.dat"))):
        header = None
        for line in open(path):
            if line.startswith("# Time"):
                header = line[1:].split()
                continue
            if line.startswith("#") or not line.strip() or header is None:
                continue
            v = line.split()
            rows[float(v[0])] = dict(zip(header, [float(x) for x in v]))
    return rows


def body_extremes(case="."):
    path = os.path.join(case, "postProcessing", "body", "0", "state.dat")
    if not os.path.isfile(path):
        return None
    heave = pitch = 0.0
    for line in open(path):
        if line.startswith("#"):
            continue
        v = [float(x) for x in line.split()]
        heave = max(heave, abs(v[1]))
        pitch = max(pitch, abs(v[2]))
    return heave, pitch


def figures(logs, case="."):
    """The key -> value figures of a run."""
    settings = read_settings(case)
    steps, setup = parse_logs(logs)
    if not steps:
        raise SystemExit("results.py: no steps in " + " ".join(logs))
    times = sorted(steps)
    out = {"mode": settings.get("mode", "?"),
           "solver": settings.get("solver", "?")}
    if setup:
        m = re.search(r"method (\w+), kernel (\w+)( supportRadius \S+)?", setup)
        if m:
            out["method"] = "%s %s%s" % (m.group(1), m.group(2),
                                         (m.group(3) or "").rstrip(","))
    q = quality_rows(case)
    if q:
        out["cells"] = "%d" % next(iter(q.values()))["cells"]
    out["deltaT"] = settings.get("deltaT", "?")
    out["steps"] = "%d" % len(times)
    out["endTime"] = "%.10g" % times[-1]

    last = [steps[t]["cont"][-1] for t in times if steps[t]["cont"]]
    every = [c for t in times for c in steps[t]["cont"]]
    out["continuity"] = "last corrector %.3g, all correctors %.3g" % (
        max(last), max(every))
    co = [steps[t]["co"] for t in times if steps[t]["co"] is not None]
    if co:
        out["courant"] = "%.3g" % max(co)

    motion = [steps[t]["motion"] for t in times[1:]
              if steps[t]["motion"] is not None]
    if motion:
        out["motionTime"] = "median %.3g s, mean %.3g s, max %.3g s" % (
            statistics.median(motion), statistics.mean(motion), max(motion))
    update = [steps[t]["update"] for t in times[1:]
              if steps[t]["update"] is not None]
    if update:
        out["updateTime"] = "median wall %.3g s, cpu %.3g s" % (
            statistics.median(u[0] for u in update),
            statistics.median(u[1] for u in update))
    ex = [steps[t]["exec"] for t in times if steps[t]["exec"] is not None]
    if ex:
        out["stepTime"] = "median %.3g s" % statistics.median(ex)

    if q:
        rows = [q[t] for t in sorted(q)]
        worst_mean = min(rows, key=lambda r: r["mean(fSizeShape)"])
        out["quality"] = (
            "worst mean f_ss %.4g (time %.10g), min f_ss %.4g, min f_ss "
            "near the wing %.4g, invalid cells %d" % (
                worst_mean["mean(fSizeShape)"], worst_mean["Time"],
                min(r["min(fSizeShape)"] for r in rows),
                min(r["near:min(fSizeShape)"] for r in rows),
                max(r["invalid"] for r in rows)))
    b = body_extremes(case)
    if b and out["mode"] == "sixDoF":
        out["heave"] = "%.4g" % b[0]
        out["pitch"] = "%.4g" % b[1]
    return out


# -compare: the study's table ------------------------------------------------

def read_result(case):
    """The figures Allrun wrote (log.result)."""
    return read_pairs(os.path.join(case, "log.result"), " ")


def number(text, key):
    """The number after key in text (nan if none)."""
    m = re.search(re.escape(key) + r" ([-+0-9.eE]+)", text or "")
    return float(m.group(1)) if m else math.nan


def fmt(x, spec="%.3g", unit=""):
    return "-" if math.isnan(x) else (spec % x) + unit


HEAD = """# flappingWing: rbfQuaternion against displacementLaplacian

Written by `tutorials/flappingWing/Allcompare` (`results.py -compare`); do
not edit.  The tutorial's coarse mesh (%(cells)s cells, `Allrun -coarse`),
pimpleFoam at Re 1000 with deltaT 1/64, the same wing motion for both mesh
motion solvers, from the wing's condition in `0/pointDisplacement`:

- **springs**: the wing on its heave and pitch springs, moved by the flow
  (`sixDoFRigidBodyDisplacement`), time 0 to 10;
- **prescribed**: pitching by 40 sin(pi t) degrees about 0.35 chord
  (`solidBodyMotionDisplacement`, `oscillatingRotatingMotion`), 5 periods,
  time 0 to 10;
- **prescribed80**: the same with 80 degrees, time 0 to 1 (up to 80 degrees
  and back).

Mesh motion: **rbfQuaternion** as the tutorial has it (`rigidMotionRbf`,
WendlandC2, supportRadius 15; here with `checkMotion none`, see below) and
OpenFOAM's **displacementLaplacian** (quadratic inverseDistance diffusivity
from the wing, 20 GAMG cycles per step: `system/fvSolution` says why).

Survives: the run reaches its end time with no invalid cell at any step
(the `meshQualityMetrics` function object's `stopAtInverted`, checkMesh's
criterion: a non-positive volume or a wrongly oriented face pyramid; it
checks both solvers the same way) and checkMesh clean at the end.  f_ss:
Knupp's size-shape metric against the initial mesh (1 for an unchanged
cell), worst over all steps; near the wing: the cells within 0.1 of it.

Motion time per step, median over the steps after the first:

- *own log*: rbfQuaternion's line `rbfQuaternion: step N ... total X s`
  (wall clock, the whole motion step: the wing's condition, with the
  body's forces and equations for the springs, the twists, the RBF solve
  and evaluation, the screw motion at every point);
- *mesh.update()*: for both solvers the same stopwatch round the same
  call, `dynamicMotionSolverFvMesh::update()` (the motion solver and the
  new mesh geometry), from `motionTimer.C` preloaded into pimpleFoam
  (LD_PRELOAD): wall clock and the process's CPU time;
- *whole step*: differences of pimpleFoam's ExecutionTime (CPU; its
  resolution is 0.01 s).

The machine: 2 cores shared with other work, the runs one after the
other; load average %(load)s.  The study took %(wall)s s of wall
time%(quick)s.

"""


def methods_table(f, dirs):
    """The mesh motion alone (Allcompare's compare/methods): f_ss at the
    40-degree pitch, the last valid pitch of the 150-degree sweep."""
    runs = {}
    for d in dirs:
        m = read_pairs(os.path.join(d, "log.method"), "=")
        if not m:
            continue
        runs.setdefault(m["name"], {})[float(m["amplitude"])] = (d, m)
    if not runs:
        return
    f.write("\n## The mesh motion alone: the choice of method\n\n")
    f.write("moveDynamicMesh (no flow) on the same coarse mesh, the "
            "prescribed pitching A sin(pi t) to time 0.5 in 32 steps (the "
            "pitch reaching A), rbfQuaternion with `checkMotion none` and "
            "the settings of `constant/dynamicMeshDict` but those named; "
            "invalid: the quality function object's criterion, as above. "
            "Last valid pitch: the pitch of the last step with no invalid "
            "cell, the steps up to 7.4 degrees.\n\n")
    f.write("| mesh motion | A = 40: mean f_ss | min f_ss | min f_ss near "
            "the wing | A = 150: last valid pitch [deg] |\n")
    f.write("|---|---|---|---|---|\n")
    for name in runs:
        d40, m = runs[name].get(40.0, (None, {}))
        d150, m150 = runs[name].get(150.0, (None, {}))
        label = "displacementLaplacian"
        if name != "laplacian":
            d = d40 or d150
            _, setup = parse_logs([os.path.join(d, "log.moveDynamicMesh")])
            m = re.search(r"method (\w+), kernel (\w+) supportRadius "
                          r"([^,]+)", setup or "")
            label = "%s, %s supportRadius %s" % m.groups() if m else name
            if not (runs[name].get(40.0, (None, {}))[1].get("settings") or
                    runs[name].get(150.0, (None, {}))[1].get("settings")):
                label += " (the tutorial's)"
        cells = ["-"]*3
        if d40:
            q = quality_rows(d40)
            row = q.get(0.5)
            if row and row["invalid"] == 0:
                cells = ["%.3f" % row["mean(fSizeShape)"],
                         "%.3f" % row["min(fSizeShape)"],
                         "%.3f" % row["near:min(fSizeShape)"]]
            else:
                cells = ["invalid before 40 degrees", "-", "-"]
        last = "-"
        if d150:
            q = quality_rows(d150)
            valid = [t for t in sorted(q) if q[t]["invalid"] == 0]
            if valid:
                t = valid[-1]
                last = "%.1f%s" % (150*math.sin(math.pi*t),
                                   " (all valid)" if t == 0.5 and
                                   len(valid) == len(q) else "")
        f.write("| %s | %s | %s |\n" % (label, " | ".join(cells), last))


def compare(cases, out, wall="?", load="?", quick=False, methods=()):
    rows = []
    for case in cases:
        r = read_result(case)
        s = read_settings(case)
        q = quality_rows(case)
        path = os.path.join(case, "log.status")
        status = open(path).read().strip() if os.path.isfile(path) else "?"
        rows.append((os.path.basename(case), s, r, q, status))

    cells = next((r["cells"] for _, _, r, _, _ in rows if "cells" in r), "?")
    with open(out, "w") as f:
        f.write(HEAD % {"cells": cells, "wall": wall, "load": load,
                        "quick": " (-quick: every case to time 0.5 only)"
                        if quick else ""})
        f.write("| case | mesh motion | steps | survives | worst mean f_ss "
                "| min f_ss | min f_ss near the wing | motion per step "
                "(own log) | mesh.update() per step (wall / CPU) | "
                "whole step (CPU) |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for name, s, r, q, status in rows:
            solver = r.get("method", "?") \
                if s.get("solver") == "rbfQuaternion" \
                else "displacementLaplacian"
            quality = r.get("quality")
            f.write("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" % (
                name.split("-")[0], solver, r.get("steps", "?"), status,
                fmt(number(quality, "worst mean f_ss"), "%.3f"),
                fmt(number(quality, "min f_ss"), "%.3f"),
                fmt(number(quality, "near the wing"), "%.3f"),
                fmt(number(r.get("motionTime"), "median"), unit=" s"),
                "%s / %s" % (fmt(number(r.get("updateTime"), "wall"),
                                 unit=" s"),
                             fmt(number(r.get("updateTime"), "cpu"),
                                 unit=" s")),
                fmt(number(r.get("stepTime"), "median"), unit=" s")))
        f.write("\n")

        # Over time: the pitching's extremes (t = 0.5, 1.5, ...), every
        # other period
        picks = [0.5, 1.5, 2.5, 4.5, 6.5, 8.5, 9.5]
        f.write("Mesh quality over time, mean f_ss / min f_ss of all cells "
                "(the prescribed pitching is at +40 degrees at t = 0.5, "
                "2.5, ..., at -40 at 1.5, 3.5, ...):\n\n")
        f.write("| case | mesh motion | " + " | ".join(
            "t = %g" % t for t in picks) + " |\n")
        f.write("|---|---|" + "---|"*len(picks) + "\n")
        for name, s, r, q, status in rows:
            solver = "rbfQuaternion" if s.get("solver") == "rbfQuaternion" \
                else "displacementLaplacian"
            cells_t = []
            for t in picks:
                row = q.get(t)
                cells_t.append("%.3f / %.3f" % (row["mean(fSizeShape)"],
                                                row["min(fSizeShape)"])
                               if row else "-")
            f.write("| %s | %s | %s |\n" % (name.split("-")[0], solver,
                                             " | ".join(cells_t)))
        f.write("\n")

        f.write("The runs' other figures (`compare/<case>/log.result`):"
                "\n\n")
        for name, s, r, q, status in rows:
            extra = ["%s %s" % (k, r[k]) for k in
                     ("continuity", "courant", "heave", "pitch") if k in r]
            f.write("- %s: %s\n" % (name, "; ".join(extra)))
        methods_table(f, methods)
    print("results.py: %d cases -> %s" % (len(rows), out))


def main(argv):
    args = list(argv)
    if args and args[0] in ("-h", "-help", "--help"):
        print(__doc__)
        return 0
    if args and args[0] == "-compare":
        args.pop(0)
        opts = {"out": "flappingWingStudy.md", "wall": "?", "load": "?",
                "quick": False}
        while args and args[0] in ("-o", "-wall", "-load", "-quick"):
            a = args.pop(0)
            if a == "-quick":
                opts["quick"] = True
            else:
                opts[a[1:] if a != "-o" else "out"] = args.pop(0)
        methods = []
        if "-methods" in args:
            i = args.index("-methods")
            methods = [d for d in args[i + 1:] if os.path.isdir(d)]
            args = args[:i]
        compare([d for d in args if os.path.isdir(d)], methods=methods,
                **opts)
        return 0
    for k, v in figures(args).items():
        print("%s %s" % (k, v))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
