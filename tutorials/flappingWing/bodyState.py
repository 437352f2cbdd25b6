#!/usr/bin/python3
"""The wing's state, step by step, from the log of a flappingWing run.

sixDoFRigidBodyDisplacement (report on) prints the body's state every step
("6-DoF rigid body motion": centre of rotation, orientation, velocities);
OpenFOAM's function object for that state (sixDoFRigidBodyState) serves
only the sixDoFRigidBodyMotion motion solver, not this condition.  This
script tabulates it:

    time  heave  pitch  heaveVelocity  pitchRate

heave: the pitch axis's displacement along y (chords); pitch: nose up,
degrees, from the mesh's position (the springs' rest, 8 degrees nose up);
heaveVelocity, pitchRate (nose up, degrees per unit time).  The last
state logged in a step is the step's (with more outer correctors the
condition reports once per mesh motion).

Usage
    bodyState.py [-o FILE] LOG...

    LOG: pimpleFoam logs in time order (a run and its restarts; a later
    log's times replace an earlier one's).  FILE: the table (default
    postProcessing/body/0/state.dat).  Prints the largest |heave| and
    |pitch| and exits non-zero if the logs have no state.
"""

import math
import os
import re
import sys

VECTOR = r"\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)"
TENSOR = r"\(" + " ".join([r"([-+0-9.eE]+)"]*9) + r"\)"


def states(path):
    """{time: (heave, pitch, heaveVelocity, pitchRate)} of one log."""
    out = {}
    time = None
    state = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^Time = (\S+)$", line.strip())
            if m:
                time = float(m.group(1))
                continue
            line = line.strip()
            for key, pattern in (("centre", "Centre of rotation: " + VECTOR),
                                 ("Q", "Orientation: " + TENSOR),
                                 ("v", "Linear velocity: " + VECTOR),
                                 ("omega", "Angular velocity: " + VECTOR)):
                m = re.match(pattern, line)
                if m:
                    state[key] = [float(x) for x in m.groups()]
            if time is not None and len(state) == 4:
                q = state["Q"]
                # the rotation about +z (nose down with the leading edge
                # upstream): pitch nose up is its negative
                angle = math.atan2(q[3], q[0])
                out[time] = (state["centre"][1], -math.degrees(angle),
                             state["v"][1], -math.degrees(state["omega"][2]))
                state = {}
    return out


def main(argv):
    out = os.path.join("postProcessing", "body", "0", "state.dat")
    logs = []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "-o" and args:
            out = args.pop(0)
        elif a in ("-h", "-help", "--help"):
            print(__doc__)
            return 0
        else:
            logs.append(a)
    table = {}
    for log in logs:
        table.update(states(log))
    if not table:
        sys.stderr.write("bodyState.py: no body state in %s\n" % " ".join(logs))
        return 1
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "w") as f:
        f.write("# The wing's state (sixDoFRigidBodyDisplacement), from %s\n"
                % " ".join(logs))
        f.write("# heave [chord] along y; pitch [deg] nose up from the"
                " springs' rest; rates per unit time\n")
        f.write("# time heave pitch heaveVelocity pitchRate\n")
        for t in sorted(table):
            f.write("%.10g %.10e %.10e %.10e %.10e\n" % ((t,) + table[t]))
    heave = max(table.values(), key=lambda s: abs(s[0]))[0]
    pitch = max(table.values(), key=lambda s: abs(s[1]))[1]
    print("%d steps, times %g to %g: largest heave %.4g, pitch %.4g degrees"
          " (nose up) -> %s" % (len(table), min(table), max(table), heave,
                                pitch, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
