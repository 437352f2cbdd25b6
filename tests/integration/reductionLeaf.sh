#!/bin/bash
#------------------------------------------------------------------------------
# Data reduction (reduction on, reductionTolerance 0.01) with method
# rigidMotionRbf (Wendland C2, supportRadius 11) on the coarse sycamore
# leaf, turned 60 degrees in steps of 5:
#   - the log says how many centres were chosen (fewer than the boundary
#     points) and with which boundary error (<= reductionTolerance), and the
#     state file holds the selection;
#   - every leaf point is its reference point turned by 60 degrees
#     (relative 1e-9): the wall correction matches the walls exactly;
#   - a restart from 30 (startFrom latestTime) gives the uninterrupted run's
#     points at 60 (relative 1e-12) and reads the selection back;
#   - 2 processors (split in x) and 3 (split in y), each processor choosing
#     the centres itself and measuring each step's boundary error at its
#     share of the boundary points (the log says so), give the serial
#     points (relative 1e-9);
#   - checkMesh at 60 is clean.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=60
T1=30

mesh="$(leafMeshCase reductionMesh 2)" \
    && pass "leaf mesh (-meshScale 2)" || { fail "leaf mesh (see $RBFQ_TEST_DIR/reductionMesh)"; finish; }

# reducedCase name endTime
reducedCase()
{
    local dir
    dir="$(copyCase "$mesh" "$1")" || { fail "could not copy $mesh"; return 1; }
    (
        cd "$dir" || exit 1
        local d=constant/dynamicMeshDict c=system/controlDict
        useRigidMotionRbf . &&
        local k
        for k in "reduction on" "reductionTolerance 0.01" \
            "reselectTolerance 0.05" "minCentres 16" "checkMotion stop"
        do
            foamDictionary -precision 17 "$d" \
                -entry "rbfQuaternionCoeffs/${k% *}" -add "${k#* }" || exit 1
        done &&
        foamDictionary "$c" -entry deltaT -set 5 &&
        foamDictionary "$c" -entry writeInterval -set 6 &&
        foamDictionary "$c" -entry endTime -set "$2"
    ) > /dev/null 2>&1 || { fail "could not set up $dir"; return 1; }
    echo "$dir"
}

full="$(reducedCase reductionFull "$T")" || finish
split="$(reducedCase reductionSplit "$T1")" || finish
para="$(reducedCase reductionParallel "$T")" || finish
para3="$(reducedCase reductionParallel3 "$T")" || finish
(
    cd "$para3" &&
    foamDictionary system/decomposeParDict -entry numberOfSubdomains -set 3 &&
    foamDictionary system/decomposeParDict -entry coeffs/n -set "(1 3 1)"
) > /dev/null 2>&1 || fail "could not set 3 processors in $para3"

(cd "$full" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -d "$full/$T" ] \
    && pass "serial run 0 -> $T" \
    || { fail "serial run (see $full/log.moveDynamicMesh)"; grep -A6 FATAL "$full/log.moveDynamicMesh" | head; }

line="$(grep -m1 "rbfQuaternion: data reduction at time" "$full/log.moveDynamicMesh")"
echo "  $line"
n="$(echo "$line" | sed -n 's/.*selected \([0-9]*\) of \([0-9]*\) centres.*/\1 \2/p')"
err="$(echo "$line" | sed -n 's/.*boundary error \([0-9.e+-]*\).*/\1/p')"
if [ -n "$n" ] && [ "${n% *}" -lt "${n#* }" ] \
&& /usr/bin/python3 -c "import sys; sys.exit(0 if float('$err') <= 1e-2 else 1)"
then
    pass "selection logged: ${n% *} of ${n#* } centres, boundary error $err"
else
    fail "no selection line with fewer centres and error <= 1e-2"
fi
grep -q "^selection" "$full/$T/uniform/rbfQuaternionState" \
    && pass "$T/uniform/rbfQuaternionState holds the selection" \
    || fail "no selection in $T/uniform/rbfQuaternionState"

(cd "$split" && moveDynamicMesh > log.moveDynamicMesh 2>&1) &&
(
    cd "$split" &&
    foamDictionary system/controlDict -entry startFrom -set latestTime &&
    foamDictionary system/controlDict -entry endTime -set "$T" &&
    moveDynamicMesh > log.restart 2>&1
) > /dev/null 2>&1 && [ -d "$split/$T" ] \
    && pass "run 0 -> $T1, restart to $T" \
    || fail "split run or restart (see $split)"
grep -Eq "reduced centres read from \"?$T1/uniform/rbfQuaternionState" "$split/log.restart" \
    && pass "restart log: reduced centres read back" \
    || fail "restart log does not say the reduced centres were read"

for p in "$para" "$para3"
do
    moveParallel "$p" log.moveDynamicMesh && (cd "$p" && reconstructPar > log.reconstructPar 2>&1) \
        && [ -d "$p/$T" ] && pass "$(basename "$p") 0 -> $T" \
        || { fail "parallel run (see $p)"; grep -A6 FATAL "$p/log.moveDynamicMesh" | head; }
    # The boundary error shared out: the first processor's share of the 337
    shared="$(grep -o "boundary error shared over the processors ([0-9]* centres on the first)" \
        "$p/log.moveDynamicMesh" | grep -o "([0-9]*" | tr -d '(')"
    [ -n "$shared" ] && [ "$shared" -gt 0 ] && [ "$shared" -lt 337 ] \
        && pass "$(basename "$p"): boundary error shared out, $shared centres on the first processor" \
        || fail "$(basename "$p"): the log does not say the boundary error was shared out"
done

(cd "$full" && checkMesh -latestTime > log.checkMesh.latestTime 2>&1)
grep -q "^Mesh OK\." "$full/log.checkMesh.latestTime" \
    && pass "checkMesh clean at $T degrees" || fail "checkMesh at $T degrees"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$full" "$split" "$para" "$para3" "$T" <<'PYEOF' \
    && pass "walls exact, restart and 2 and 3 processors equal the serial run" \
    || fail "point checks"
import sys
from foamPoints import read_points, max_difference, patch_points, rotated
full, split, para, para3, T = sys.argv[1:]
T = int(T)
x0 = read_points(full + '/constant/polyMesh/points')
xf = read_points('%s/%d/polyMesh/points' % (full, T))
leaf = patch_points(full, 'leaf')
size = max(max(x0[i][k] for i in leaf) - min(x0[i][k] for i in leaf) for k in (0, 1))
ok = True
ref = [rotated(x0[i], (0, 0, 1), T, (0, 0, 0)) for i in leaf]
e = max_difference(ref, [xf[i] for i in leaf])/size
print('  leaf points against the reference turned by %d degrees: %.2e' % (T, e))
ok &= e < 1e-9
moved = max_difference(x0, xf)/size
print('  largest displacement / size: %.3f' % moved)
ok &= moved > 0.1
for name, case, tol in (('restart', split, 1e-12), ('2 processors', para, 1e-9),
                        ('3 processors', para3, 1e-9)):
    d = max_difference(xf, read_points('%s/%d/polyMesh/points' % (case, T)))/size
    print('  %s: max |difference| / size = %.2e' % (name, d))
    ok &= d < tol
sys.exit(0 if ok else 1)
PYEOF

finish
