#!/bin/bash
#------------------------------------------------------------------------------
# The flappingWing tutorial on its coarse mesh (Allrun -coarse: 4729 cells,
# 64 steps of 1/64 to time 1), pimpleFoam with the rbfQuaternion motion
# (rigidMotionRbf) taking the wing's motion from 0/pointDisplacement:
#   - the wing on springs (sixDoFRigidBodyDisplacement): Allrun completes
#     (its own checks: endTime reached, every step's continuity error below
#     1e-6, a motion log line per step, checkMesh "Mesh OK." at the end),
#     64 "rbfQuaternion: step" lines, the body moved: heave and pitch in the
#     state the condition writes into 1/pointDisplacement and in Allrun's
#     table postProcessing/body/0/state.dat;
#   - its restart: 0 -> 0.5, then Allrun -continue to 1 (startFrom
#     latestTime) gives the points of the uninterrupted run 0 -> 1 (1e-12
#     of the chord) and the same body state (1e-12); the restart read
#     rigidMotionRbf's state from 0.5/uniform/rbfQuaternionState;
#   - the prescribed pitching (Allrun -prescribed, 40 sin(pi t) degrees):
#     the wing at 0.5 is its reference turned by 40 degrees, checkMesh
#     clean there and at 1, and its restart equals the uninterrupted run
#     the same way.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=1
T1=0.5

# run dir args...: the tutorial's Allrun, log in log.Allrun (appended)
run()
{
    local dir="$1"
    shift
    (cd "$dir" && ./Allrun "$@" >> log.Allrun 2>&1)
}

# copyCase from name: a copy of a case with its mesh, no results
copyCase()
{
    local dst="$RBFQ_TEST_DIR/$2"
    rm -rf "$dst"
    cp -r "$1" "$dst"
    (cd "$dst" && foamListTimes -rm -noZero > /dev/null 2>&1 \
        && rm -rf 0 postProcessing log.*)
    echo "$dst"
}

# compare full split what: points at T equal, and the wing's state
compare()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
        "$1" "$2" "$T" <<'PYEOF'
import re, sys
from foamPoints import read_points, max_difference, patch_points
full, split, T = sys.argv[1:]
x0 = read_points(full + '/constant/polyMesh/points')
wing = patch_points(full, 'wing')
chord = max(x0[i][0] for i in wing) - min(x0[i][0] for i in wing)
d = max_difference(read_points('%s/%s/polyMesh/points' % (full, T)),
                   read_points('%s/%s/polyMesh/points' % (split, T)))/chord
print('  max |restart - uninterrupted| / chord = %.2e' % d)
ok = d < 1e-12


def state(case):
    text = open('%s/%s/pointDisplacement' % (case, T)).read()
    m = re.search(r'\n    wing\s*\{(.*?)\n    \}', text, re.S)
    if not m or 'sixDoFRigidBodyDisplacement' not in m.group(1):
        return None
    out = []
    for key in ('centreOfRotation', 'orientation', 'velocity',
                'angularMomentum'):
        v = re.search(r'\b' + key + r'\s+\(([^)]*)\)', m.group(1))
        out += [float(x) for x in v.group(1).split()]
    return out


a, b = state(full), state(split)
if a is not None:
    scale = max(abs(x) for x in a)
    e = max(abs(x - y) for x, y in zip(a, b))/scale
    print('  body state at %s: max |restart - uninterrupted| / max = %.2e'
          % (T, e))
    ok &= e < 1e-12
sys.exit(0 if ok else 1)
PYEOF
}

#------------------------------------------------------------------------------
# The wing on its springs

full="$(freshCase flappingWing flappingWingFull)"
t0=$SECONDS
if run "$full" -coarse && [ -d "$full/$T" ]
then
    pass "Allrun -coarse: the springs case to $T, its checks passed ($((SECONDS - t0)) s)"
else
    fail "Allrun -coarse (see $full/log.Allrun)"; tail -5 "$full/log.Allrun"
    finish
fi

n="$(grep -c '^rbfQuaternion: step' "$full/log.pimpleFoam")"
[ "$n" -eq 64 ] && pass "64 rbfQuaternion motion log lines" \
    || fail "$n rbfQuaternion motion log lines, expected 64"
grep -q "set-up: .*method rigidMotionRbf" "$full/log.pimpleFoam" \
    && pass "set-up line: method rigidMotionRbf" \
    || fail "no rigidMotionRbf set-up line"
grep -q "^Mesh OK\." "$full/log.checkMesh.latestTime" \
    && grep -q "^Time = $T\$" "$full/log.checkMesh.latestTime" \
    && pass "checkMesh clean at $T" || fail "checkMesh at $T"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$full" "$T" <<'PYEOF' \
    && pass "the body moved (heave and pitch in $T/pointDisplacement and state.dat)" \
    || fail "the body's state"
import math, re, sys
case, T = sys.argv[1:]
text = open('%s/%s/pointDisplacement' % (case, T)).read()
cor = [float(x) for x in re.search(r'centreOfRotation\s+\(([^)]*)\)', text).group(1).split()]
q = [float(x) for x in re.search(r'\borientation\s+\(([^)]*)\)', text).group(1).split()]
heave, pitch = cor[1], -math.degrees(math.atan2(q[3], q[0]))
print('  at %s: heave %.4g, pitch %.4g degrees' % (T, heave, pitch))
rows = [[float(x) for x in l.split()] for l in open(case + '/postProcessing/body/0/state.dat')
        if not l.startswith('#')]
print('  state.dat: %d steps, largest |heave| %.4g, |pitch| %.4g'
      % (len(rows), max(abs(r[1]) for r in rows), max(abs(r[2]) for r in rows)))
ok = abs(heave) > 1e-3 and abs(pitch) > 0.1 and len(rows) == 64
ok &= abs(rows[-1][1] - heave) < 1e-9 and cor[0] == 0 and cor[2] == 0
sys.exit(0 if ok else 1)
PYEOF

# The same run stopped at T1 and continued to T
split="$(copyCase "$full" flappingWingSplit)"
if run "$split" -coarse -noMesh -endTime "$T1" && run "$split" -continue -endTime "$T"
then
    pass "0 -> $T1, then Allrun -continue to $T"
else
    fail "the split run (see $split/log.Allrun)"; tail -5 "$split/log.Allrun"
fi
grep -Eq "rbfQuaternion: state read from \"?$T1/uniform/rbfQuaternionState" \
    "$split/log.pimpleFoam.from$T1" \
    && pass "the restart read $T1/uniform/rbfQuaternionState" \
    || fail "the restart log does not say the state was read"
n="$(grep -c '^rbfQuaternion: step' "$split/log.pimpleFoam.from$T1")"
[ "$n" -eq 32 ] && pass "32 motion log lines after the restart" \
    || fail "$n motion log lines after the restart, expected 32"
compare "$full" "$split" \
    && pass "restart equals the uninterrupted run (points and body state, 1e-12)" \
    || fail "restart differs from the uninterrupted run"

#------------------------------------------------------------------------------
# The prescribed pitching

pFull="$(copyCase "$full" flappingWingPrescribed)"
if run "$pFull" -coarse -prescribed -noMesh && [ -d "$pFull/$T" ]
then
    pass "Allrun -coarse -prescribed to $T, its checks passed"
else
    fail "Allrun -coarse -prescribed (see $pFull/log.Allrun)"; tail -5 "$pFull/log.Allrun"
fi
(cd "$pFull" && checkMesh -time "$T1" > log.checkMesh.half 2>&1)
grep -q "^Mesh OK\." "$pFull/log.checkMesh.half" \
    && pass "checkMesh clean at $T1 (40 degrees)" || fail "checkMesh at $T1"
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$pFull" "$T1" <<'PYEOF' \
    && pass "the wing at $T1 turned by 40 degrees about the pitch axis" \
    || fail "the wing's prescribed position"
import sys
from foamPoints import read_points, patch_points, rotated
case, T1 = sys.argv[1:]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points('%s/%s/polyMesh/points' % (case, T1))
wing = patch_points(case, 'wing')
e = max(max(abs(a - b) for a, b in zip(rotated(x0[i], (0, 0, 1), 40, (0, 0, 0)), x[i]))
        for i in wing)
print('  wing points against the reference turned by 40 degrees: %.2e' % e)
sys.exit(0 if e < 1e-9 else 1)
PYEOF

pSplit="$(copyCase "$full" flappingWingPrescribedSplit)"
if run "$pSplit" -coarse -prescribed -noMesh -endTime "$T1" \
&& run "$pSplit" -continue -endTime "$T"
then
    pass "prescribed 0 -> $T1, then Allrun -continue to $T"
else
    fail "the prescribed split run (see $pSplit/log.Allrun)"; tail -5 "$pSplit/log.Allrun"
fi
compare "$pFull" "$pSplit" \
    && pass "prescribed restart equals the uninterrupted run (points, 1e-12)" \
    || fail "prescribed restart differs from the uninterrupted run"

finish
