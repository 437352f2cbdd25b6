#!/bin/bash
#------------------------------------------------------------------------------
# method rigidMotionRbf on 2 processors (decomposePar with the case's
# system/decomposeParDict, hierarchical; mpirun -np 2 moveDynamicMesh
# -parallel; reconstructPar) gives the serial points (relative 1e-9):
#   - the sycamore leaf (-meshScale 2, Wendland C2 supportRadius 11),
#     5 degrees per step: at 190 degrees, and at 200 after a parallel
#     restart from processor*/190 (whose uniform/rbfQuaternionState is
#     written and read back); the state each processor writes at 200 is
#     the serial run's, and its leaf centres have turned by +200 degrees;
#   - the 3D box body (tests/integration/cases/box3D) turned 20 degrees
#     about an oblique axis: serial and parallel, every body point exactly
#     where the rigid rotation puts it, checkMesh clean.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=200
T1=190

#------------------------------------------------------------------------------
# The leaf

serial="$(leafMeshCase rigidParallelLeafSerial 2)" \
    && pass "leaf mesh (-meshScale 2)" || { fail "leaf mesh (see $RBFQ_TEST_DIR/rigidParallelLeafSerial)"; finish; }
(
    cd "$serial" &&
    foamDictionary system/controlDict -entry deltaT -set 5 &&
    foamDictionary system/controlDict -entry writeInterval -set 2 &&
    foamDictionary system/controlDict -entry endTime -set "$T1"
) > /dev/null 2>&1 && useRigidMotionRbf "$serial" \
    || { fail "could not set up $serial"; finish; }

parallel="$RBFQ_TEST_DIR/rigidParallelLeafParallel"
rm -rf "$parallel"
cp -r "$serial" "$parallel"

t0=$SECONDS
if (cd "$serial" && moveDynamicMesh > log.moveDynamicMesh 2>&1 &&
    foamDictionary system/controlDict -entry startFrom -set latestTime > /dev/null &&
    foamDictionary system/controlDict -entry endTime -set "$T" > /dev/null &&
    moveDynamicMesh > log.restart 2>&1) && [ -d "$serial/$T" ]
then
    pass "serial leaf run 0 -> $T1 -> $T ($((SECONDS - t0)) s)"
else
    fail "serial leaf run (see $serial)"
fi

t0=$SECONDS
if moveParallel "$parallel" log.moveDynamicMesh \
&& [ -f "$parallel/processor0/$T1/uniform/rbfQuaternionState" ] \
&& [ -f "$parallel/processor1/$T1/uniform/rbfQuaternionState" ]
then
    pass "parallel leaf run 0 -> $T1 wrote processor*/$T1/uniform/rbfQuaternionState"
else
    fail "parallel leaf run 0 -> $T1 or its state files (see $parallel)"
fi
if (cd "$parallel" &&
    foamDictionary system/controlDict -entry startFrom -set latestTime > /dev/null &&
    foamDictionary system/controlDict -entry endTime -set "$T" > /dev/null) &&
    moveParallel "$parallel" log.restart &&
    (cd "$parallel" && reconstructPar -time "$T1:$T" > log.reconstructPar 2>&1) &&
    [ -d "$parallel/$T" ]
then
    pass "parallel restart $T1 -> $T, reconstructPar ($((SECONDS - t0)) s)"
else
    fail "parallel restart or reconstructPar (see $parallel)"
fi
grep -Eq "rbfQuaternion: state read from \"?$T1/uniform/rbfQuaternionState" \
    "$parallel/log.restart" && ! grep -q "Warning" "$parallel/log.restart" \
    && pass "parallel restart log: state read, no warning" \
    || fail "parallel restart log: state not read, or a warning"

stateBody() { sed '1,/^\/\/ \* \* \*/d' "$1/$T/uniform/rbfQuaternionState"; }
if [ -f "$serial/$T/uniform/rbfQuaternionState" ] \
&& [ "$(stateBody "$parallel/processor0")" = "$(stateBody "$serial")" ] \
&& [ "$(stateBody "$parallel/processor1")" = "$(stateBody "$serial")" ]
then
    pass "processor*/$T/uniform/rbfQuaternionState: the serial run's state"
else
    fail "processor*/$T/uniform/rbfQuaternionState differ from the serial one (or are missing)"
fi

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$serial" "$parallel" "$T1" "$T" <<'PYEOF' \
    && pass "leaf: parallel equals serial at $T1 and, restarted, at $T" \
    || fail "leaf: serial/parallel comparison"
import math, re, sys
from foamPoints import read_points, max_difference, max_norm
serial, parallel = sys.argv[1:3]
ok = True
for t in sys.argv[3:]:
    s = read_points('%s/%s/polyMesh/points' % (serial, t))
    p = read_points('%s/%s/polyMesh/points' % (parallel, t))
    d = max_difference(s, p)/max_norm(s)
    print('  leaf at %s degrees: max |serial - parallel| / scale = %.2e' % (t, d))
    ok &= d < 1e-9
# The branch in the state: the leaf's centres turned by +T, not T - 360
t = sys.argv[-1]
v = open('%s/processor0/%s/uniform/rbfQuaternionState' % (parallel, t)).read()
v = [float(x) for x in re.search(r'\nstate\s+\d+\s*\(([^)]*)\)', v).group(1).split()]
angle = max(math.degrees(math.sqrt(sum(c*c for c in v[j:j + 3]))) for j in range(0, len(v), 6))
print('  largest rotation angle in processor0/%s/uniform/rbfQuaternionState: %.12f degrees'
      % (t, angle))
ok &= abs(angle - float(t)) < 1e-9
sys.exit(0 if ok else 1)
PYEOF

#------------------------------------------------------------------------------
# The 3D box body

boxSerial="$(gmshCase box3D rigidParallelBoxSerial)" && useRigidMotionRbf "$boxSerial" \
    || { fail "box case $RBFQ_TEST_DIR/rigidParallelBoxSerial"; finish; }
boxParallel="$RBFQ_TEST_DIR/rigidParallelBoxParallel"
rm -rf "$boxParallel"
cp -r "$boxSerial" "$boxParallel"

if (cd "$boxSerial" && moveDynamicMesh > log.moveDynamicMesh 2>&1 &&
    checkMesh -latestTime > log.checkMesh 2>&1)
then
    pass "serial box run to 20 degrees"
else
    fail "serial box run (see $boxSerial)"
fi
grep -q "^Mesh OK\." "$boxSerial/log.checkMesh" && grep -q "^Time = 10\$" "$boxSerial/log.checkMesh" \
    && pass "box: checkMesh clean at 20 degrees" || fail "box: checkMesh at 20 degrees"
if moveParallel "$boxParallel" log.moveDynamicMesh \
&& (cd "$boxParallel" && reconstructPar -latestTime > log.reconstructPar 2>&1)
then
    pass "parallel box run (2 processors)"
else
    fail "parallel box run (see $boxParallel)"
fi

for log in "$serial/log.moveDynamicMesh" "$parallel/log.moveDynamicMesh" \
    "$boxSerial/log.moveDynamicMesh" "$boxParallel/log.moveDynamicMesh"
do
    grep -q "set-up: .*method rigidMotionRbf" "$log" \
        || fail "no 'method rigidMotionRbf' in the set-up line of $log"
done

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$boxSerial" "$boxParallel" <<'PYEOF' \
    && pass "box: body rigidly rotated in serial and parallel; parallel equals serial" \
    || fail "box: point checks"
import math, sys
from foamPoints import read_points, max_difference, max_norm, rotated
x0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
def rot(x):
    # about axis (1 2 3) by 20 degrees through (0.2 0.1 0)
    return rotated(x, (1, 2, 3), 20, (0.2, 0.1, 0))
onBody = [i for i, x in enumerate(x0)
          if abs(x[0]) <= 1 + 1e-9 and abs(x[1]) <= 0.5 + 1e-9 and abs(x[2]) <= 0.3 + 1e-9]
ok = len(onBody) > 50
x = {}
for case in sys.argv[1:]:
    x[case] = read_points(case + '/10/polyMesh/points')
    err = max(max(abs(u - v) for u, v in zip(rot(x0[i]), x[case][i])) for i in onBody)
    print('  body points: %d, max error against the rigid rotation %.2e (%s)'
          % (len(onBody), err, case.split('/')[-1]))
    ok &= err < 1e-12
s, p = (x[case] for case in sys.argv[1:])
d = max_difference(s, p)/max_norm(s)
print('  box: max |serial - parallel| / scale = %.2e' % d)
ok &= d < 1e-9
sys.exit(0 if ok else 1)
PYEOF

finish
