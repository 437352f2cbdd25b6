#!/bin/bash
#------------------------------------------------------------------------------
# The aircraft tutorial (3D: tetrahedra in a sphere) on its coarse mesh, in a
# fresh copy, pitched 4 degrees with its default method rigidMotionRbf:
#   - Allrun -coarse -angle 4 succeeds;
#   - checkMesh at 4 degrees says "Mesh OK.";
#   - every point of the aircraft is its reference point turned by 4
#     degrees about the y axis through the origin (to 1e-9);
#   - with the data reduction forced on (reduction on; the coarse mesh's 954
#     boundary points are below auto's threshold, the default mesh takes it),
#     the same 4 degrees on 1, 2 and 3 processors (decomposePar
#     hierarchical, reconstructPar) give the same points (relative 1e-9),
#     and every run selected the same centres at the same times.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

# The case beside the file its Allrun sources,
# ../fourElementAirfoil/airfoilFunctions, as in tutorials/
aircraftDir="$RBFQ_TEST_DIR/aircraftCoarse"
rm -rf "$aircraftDir"
mkdir -p "$aircraftDir/fourElementAirfoil"
cp "$RBFQ_TOP/tutorials/fourElementAirfoil/airfoilFunctions" \
    "$aircraftDir/fourElementAirfoil/"
RBFQ_TEST_DIR="$aircraftDir"
dir="$(freshCase aircraft aircraft)"

if (cd "$dir" && ./Allrun -coarse -angle 4 > log.Allrun 2>&1)
then
    pass "aircraft: Allrun -coarse -angle 4"
else
    fail "aircraft: Allrun -coarse -angle 4 (see $dir/log.Allrun)"
    tail -20 "$dir/log.Allrun"
fi
grep -q "^Mesh OK\." "$dir/log.checkMesh.latestTime" 2> /dev/null \
    && pass "aircraft: checkMesh at 4 degrees: Mesh OK." \
    || fail "aircraft: checkMesh at 4 degrees"
grep -q "method rigidMotionRbf" "$dir/log.moveDynamicMesh" 2> /dev/null \
    && pass "aircraft: method rigidMotionRbf" \
    || fail "aircraft: not method rigidMotionRbf"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$dir" <<'PYEOF' && pass "the aircraft pitched rigidly by 4 degrees about y (1e-9)" || fail "aircraft point check"
import math, sys
from foamPoints import read_points, patch_points
case = sys.argv[1]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points(case + '/4/polyMesh/points')
pts = patch_points(case, 'aircraft')
# A turn about y through the origin: x' = x c + z s, z' = -x s + z c
a = math.radians(4)
c, s = math.cos(a), math.sin(a)
e = max(max(abs(x0[i][0]*c + x0[i][2]*s - x[i][0]),
            abs(x0[i][1] - x[i][1]),
            abs(-x0[i][0]*s + x0[i][2]*c - x[i][2])) for i in pts)
d = max(abs(x0[i][0] - x[i][0]) + abs(x0[i][2] - x[i][2]) for i in pts)
print('  aircraft %d points, largest displacement %.3f, max error against'
      ' the reference turned by 4 degrees %.2e' % (len(pts), d, e))
sys.exit(0 if len(pts) > 500 and d > 0.1 and e < 1e-9 else 1)
PYEOF

#------------------------------------------------------------------------------
# The reduced path in serial and on 2 and 3 processors

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
reduced=""
for np in 1 2 3
do
    case="$RBFQ_TEST_DIR/aircraftReduced$np"
    rm -rf "$case"
    mkdir -p "$case"
    cp -r "$dir/constant" "$dir/system" "$case/" &&
    cp -r "$dir/0.orig" "$case/0" &&
    (
        cd "$case" &&
        foamDictionary constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/reduction -set on &&
        foamDictionary system/controlDict -entry endTime -set 4 &&
        foamDictionary system/controlDict -entry writeInterval -set 4 &&
        foamDictionary system/decomposeParDict \
            -entry numberOfSubdomains -set "$np" &&
        foamDictionary system/decomposeParDict \
            -entry coeffs/n -set "($np 1 1)"
    ) > /dev/null 2>&1 || { fail "could not set up $case"; continue; }
    if [ "$np" -eq 1 ]
    then
        (cd "$case" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    else
        moveParallel "$case" log.moveDynamicMesh &&
        (cd "$case" && reconstructPar -latestTime > log.reconstructPar 2>&1)
    fi
    if [ -f "$case/4/polyMesh/points" ] &&
        grep -q "set-up: .*reduction" "$case/log.moveDynamicMesh"
    then
        pass "aircraft, reduction on, $np processor(s): 4 degrees"
        reduced="$reduced $case"
    else
        fail "aircraft, reduction on, $np processor(s) (see $case)"
    fi
done

# The same selections (when, how many centres) in every run
selections()
{
    grep -o "data reduction at time [0-9]*: selected [0-9]* of [0-9]* centres" \
        "$1/log.moveDynamicMesh"
}
first="$(set -- $reduced; selections "$1")"
same=true
for case in $reduced
do
    [ "$(selections "$case")" = "$first" ] || same=false
done
[ -n "$first" ] && [ "$same" = true ] \
    && pass "aircraft, reduction on: the same selections on 1, 2, 3 processors ($(echo "$first" | head -1 | sed 's/.*: //'))" \
    || fail "aircraft, reduction on: the centre selections differ (or none was logged)"

# shellcheck disable=SC2086
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - $reduced <<'PYEOF' \
    && pass "aircraft, reduction on: 2 and 3 processors give the serial points (1e-9)" \
    || fail "aircraft, reduction on: serial/parallel comparison"
import sys
from foamPoints import read_points, max_difference, max_norm
if len(sys.argv) != 4:
    sys.exit(1)
x0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
s = read_points(sys.argv[1] + '/4/polyMesh/points')
moved = max_difference(s, x0)
ok = moved > 0.1
for case in sys.argv[2:]:
    p = read_points(case + '/4/polyMesh/points')
    d = max_difference(s, p)/max_norm(s)
    print('  %s: max |serial - parallel| / scale = %.2e (largest motion %.3f)'
          % (case.split('/')[-1], d, moved))
    ok &= d < 1e-9
sys.exit(0 if ok else 1)
PYEOF

finish
