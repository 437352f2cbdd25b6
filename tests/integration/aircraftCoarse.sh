#!/bin/bash
#------------------------------------------------------------------------------
# The aircraft tutorial (3D: tetrahedra in a sphere) on its coarse mesh, in a
# fresh copy, pitched 4 degrees with its default method rigidMotionRbf:
#   - Allrun -coarse -angle 4 succeeds;
#   - checkMesh at 4 degrees says "Mesh OK.";
#   - every point of the aircraft is its reference point turned by 4
#     degrees about the y axis through the origin (to 1e-9).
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

finish
