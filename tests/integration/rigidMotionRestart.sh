#!/bin/bash
#------------------------------------------------------------------------------
# method rigidMotionRbf (Wendland C2, supportRadius 11, its default
# polynomial) on the sycamore leaf (-meshScale 2), turned past 180 degrees,
# 2 degrees per step, checkMotion stop:
#   - one run 0 -> 200 and a run 0 -> 190 restarted from 190 (startFrom
#     latestTime) to 200 give the same points at 200 (relative 1e-12 of the
#     leaf's size); the restart log says the state was read from
#     190/uniform/rbfQuaternionState;
#   - the motion really went past 180: the leaf's points at 200 are its
#     reference points turned by +200 degrees (relative 1e-9); every
#     point's angle, followed through the times written every 10 degrees,
#     grows by 0 to 10 degrees in each, and the interior points next to the
#     leaf have turned by more than 180 degrees; checkMesh at 200 is clean;
#   - without the state file a restart from 190 (checkMotion warn) warns
#     that it is missing, and gives other points at 200: the state is what
#     the restart needs;
#   - writeFormat binary (a run to 20, restarted from 10): the state is
#     written in ascii, read back on the restart, and the state at 20
#     equals the uninterrupted run's (a dictionary's lists cannot be read
#     from a binary file: such a restart used to stop in ITstream::readRaw).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=200
T1=190

mesh="$(leafMeshCase rigidRestartMesh 2)" \
    && pass "leaf mesh (-meshScale 2)" || { fail "leaf mesh (see $RBFQ_TEST_DIR/rigidRestartMesh)"; finish; }

# rigidCase name endTime: a copy of the mesh case set up for rigidMotionRbf
rigidCase()
{
    local dir
    dir="$(copyCase "$mesh" "$1")" || { fail "could not copy $mesh"; return 1; }
    (
        cd "$dir" || exit 1
        local c=system/controlDict
        useRigidMotionRbf . &&
        foamDictionary -precision 17 constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/checkMotion -add stop &&
        foamDictionary "$c" -entry deltaT -set 2 &&
        foamDictionary "$c" -entry writeInterval -set 5 &&
        foamDictionary "$c" -entry endTime -set "$2"
    ) > /dev/null 2>&1 || { fail "could not set up $dir"; return 1; }
    echo "$dir"
}

# restart dir: from the latest time to T, log in log.restart
restart()
{
    (
        cd "$1" &&
        foamDictionary system/controlDict -entry startFrom -set latestTime &&
        foamDictionary system/controlDict -entry endTime -set "$T"
    ) > /dev/null 2>&1 &&
    (cd "$1" && moveDynamicMesh > log.restart 2>&1)
}

full="$(rigidCase rigidRestartFull "$T")" || finish
split="$(rigidCase rigidRestartSplit "$T1")" || finish

t0=$SECONDS
if (cd "$full" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -d "$full/$T" ]
then
    pass "uninterrupted run 0 -> $T ($((SECONDS - t0)) s)"
else
    fail "uninterrupted run (see $full/log.moveDynamicMesh)"
    grep -A6 "FATAL" "$full/log.moveDynamicMesh" | head -10
fi
grep -q "set-up: .*method rigidMotionRbf.*polynomial" "$full/log.moveDynamicMesh" \
    && pass "set-up line: method rigidMotionRbf, polynomial by default" \
    || fail "set-up line lacks 'method rigidMotionRbf ... polynomial'"

if (cd "$split" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
&& [ -f "$split/$T1/uniform/rbfQuaternionState" ]
then
    pass "run 0 -> $T1 wrote $T1/uniform/rbfQuaternionState"
else
    fail "run 0 -> $T1 or its state file (see $split)"
fi

# The same restart without the state file
noState="$RBFQ_TEST_DIR/rigidRestartNoState"
rm -rf "$noState"
cp -r "$split" "$noState"
rm -f "$noState/$T1/uniform/rbfQuaternionState"
foamDictionary -precision 17 "$noState/constant/dynamicMeshDict" \
    -entry rbfQuaternionCoeffs/checkMotion -set warn > /dev/null 2>&1 \
    || fail "could not set checkMotion warn in $noState"

if restart "$split" && [ -d "$split/$T" ]
then
    pass "restart $T1 -> $T"
else
    fail "restart (see $split/log.restart)"; grep -A6 "FATAL" "$split/log.restart" | head -10
fi
grep -Eq "rbfQuaternion: state read from \"?$T1/uniform/rbfQuaternionState" "$split/log.restart" \
    && pass "restart log: state read from $T1/uniform/rbfQuaternionState" \
    || fail "restart log does not say the state was read"
grep -q "Warning" "$split/log.restart" \
    && fail "restart log has a warning" || pass "restart log has no warning"

# The state written at T: the same after the restart (the file's body)
stateBody() { sed '1,/^\/\/ \* \* \*/d' "$1/$T/uniform/rbfQuaternionState"; }
if [ -f "$split/$T/uniform/rbfQuaternionState" ] \
&& grep -q "^method *rigidMotionRbf;" "$full/$T/uniform/rbfQuaternionState" \
&& [ "$(stateBody "$full")" = "$(stateBody "$split")" ]
then
    pass "$T/uniform/rbfQuaternionState: the restart writes the uninterrupted run's"
else
    fail "$T/uniform/rbfQuaternionState differs after the restart (or is missing)"
fi

(cd "$full" && checkMesh -latestTime > log.checkMesh.latestTime 2>&1)
grep -q "^Mesh OK\." "$full/log.checkMesh.latestTime" \
    && grep -q "^Time = $T\$" "$full/log.checkMesh.latestTime" \
    && pass "checkMesh clean at $T degrees" || fail "checkMesh at $T degrees"

# Without the state (checkMotion warn: the mesh flips back, invalid)
restart "$noState" || fail "restart without the state file failed"
grep -Eq "no \"?$T1/uniform/rbfQuaternionState\"? at the start time $T1" "$noState/log.restart" \
    && pass "restart without the state file: warning" \
    || fail "restart without the state file: no warning"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$full" "$split" "$noState" "$T" <<'PYEOF' \
    && pass "restart equals uninterrupted; leaf turned +$T, interior past 180; no state differs" \
    || fail "point checks"
import math, re, sys
from foamPoints import read_points, max_difference, patch_points
full, split, noState, T = sys.argv[1:]
T = int(T)

x0 = read_points(full + '/constant/polyMesh/points')
xf = read_points('%s/%d/polyMesh/points' % (full, T))
xr = read_points('%s/%d/polyMesh/points' % (split, T))
leaf = patch_points(full, 'leaf')
size = max(max(x0[i][k] for i in leaf) - min(x0[i][k] for i in leaf) for k in (0, 1))
ok = True

# (a, b) restart against the uninterrupted run
d = max_difference(xf, xr)/size
print('  leaf: %d points, size %.3f; max |restart - uninterrupted| / size = %.2e'
      % (len(leaf), size, d))
ok &= d < 1e-12

# (d) the leaf turned by +T about z through the origin
a = math.radians(T); c, s = math.cos(a), math.sin(a)
e = max(max(abs(x0[i][0]*c - x0[i][1]*s - xf[i][0]), abs(x0[i][0]*s + x0[i][1]*c - xf[i][1]),
            abs(x0[i][2] - xf[i][2])) for i in leaf)/size
print('  leaf points against the reference turned by %d degrees: %.2e' % (T, e))
ok &= e < 1e-9

# Every point's angle followed through the times written every 10 degrees:
# each turns by 0 to 10 degrees in each (continuous, no flip), so that the
# sum is its whole turn; the interior points next to the leaf (closer than
# 5 % of its size) have turned by more than 180 degrees
onLeaf = set(leaf)
near = [i for i in range(len(x0)) if i not in onLeaf
        and min(math.dist(x0[i], x0[j]) for j in leaf) < 0.05*size]
turn = [0.0]*len(x0)
step = [0.0, 0.0]
prev = x0
for t in range(10, T + 1, 10):
    x = read_points('%s/%d/polyMesh/points' % (full, t))
    for i in range(len(x0)):
        da = math.atan2(x[i][1], x[i][0]) - math.atan2(prev[i][1], prev[i][0])
        da = math.degrees((da + math.pi) % (2*math.pi) - math.pi)
        step = [min(step[0], da), max(step[1], da)]
        turn[i] += da
    prev = x
nearTurn = [turn[i] for i in near]
print('  turn of every point in each 10 degrees: %.4f to %.4f degrees' % tuple(step))
print('  %d interior points next to the leaf: turned by %.4f to %.4f degrees'
      % (len(near), min(nearTurn), max(nearTurn)))
ok &= step[0] > -0.5 and step[1] < 10.5
ok &= len(near) > 20 and min(nearTurn) > 180 and max(nearTurn) < T + 1

# Without the state: other points at T
xn = read_points('%s/%d/polyMesh/points' % (noState, T))
dn = max_difference(xf, xn)/size
print('  without the state: max |difference| / size = %.2e' % dn)
ok &= dn > 1e-3
sys.exit(0 if ok else 1)
PYEOF

# writeFormat binary: the state is ascii and a restart reads it
binFull="$(rigidCase rigidRestartBinaryFull 20)" || finish
binSplit="$(rigidCase rigidRestartBinarySplit 10)" || finish
for d in "$binFull" "$binSplit"
do
    foamDictionary "$d/system/controlDict" -entry writeFormat -set binary \
        > /dev/null 2>&1 || fail "could not set writeFormat binary in $d"
done
(cd "$binFull" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
    || fail "binary: run 0 -> 20 (see $binFull/log.moveDynamicMesh)"
(cd "$binSplit" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
    || fail "binary: run 0 -> 10 (see $binSplit/log.moveDynamicMesh)"
grep -q "^ *format *ascii;" "$binSplit/10/uniform/rbfQuaternionState" 2>/dev/null \
    && grep -q "^ *format *binary;" "$binSplit/10/polyMesh/points" 2>/dev/null \
    && pass "binary case: points binary, 10/uniform/rbfQuaternionState ascii" \
    || fail "binary case: the state file is not ascii (or the points not binary)"
T=20
if restart "$binSplit" && [ -d "$binSplit/20" ] \
&& grep -Eq "rbfQuaternion: state read from \"?10/uniform/rbfQuaternionState" "$binSplit/log.restart" \
&& [ "$(stateBody "$binFull")" = "$(stateBody "$binSplit")" ]
then
    pass "binary case: restart 10 -> 20 reads the state and writes the uninterrupted run's"
else
    fail "binary case: restart (see $binSplit/log.restart)"
    grep -A6 "FATAL" "$binSplit/log.restart" | head -8
fi

finish
