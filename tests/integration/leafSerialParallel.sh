#!/bin/bash
#------------------------------------------------------------------------------
# The sycamore leaf (coarse mesh) rotated to 15 degrees with the hybrid:
#   - serial run: moveDynamicMesh completes, checkMesh at 15 degrees is clean
#    ;
#   - parallel run (decomposePar, mpirun -np 2, reconstructPar): the points
#     equal the serial ones to a relative 1e-9.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

serial="$(freshCase sycamoreLeaf leafSerial)"
parallel="$(freshCase sycamoreLeaf leafParallel)"

if (cd "$serial" && ./Allrun -coarse -angle 15 > log.Allrun 2>&1)
then
    pass "serial run to 15 degrees"
else
    fail "serial run (see $serial/log.Allrun)"; tail -20 "$serial/log.Allrun"
fi

if grep -q "Mesh OK." "$serial"/log.checkMesh* 2>/dev/null \
&& [ -d "$serial/15" ] \
&& (cd "$serial" && checkMesh -latestTime 2>&1 | grep -q "Mesh OK.")
then
    pass "checkMesh clean at 15 degrees"
else
    fail "checkMesh at 15 degrees"
fi

grep -q "rbfQuaternion: step 15 " "$serial/log.moveDynamicMesh" \
    && pass "one log line per step" || fail "per-step log line missing"

if (cd "$parallel" && ./Allrun -coarse -angle 15 -parallel > log.Allrun 2>&1)
then
    pass "parallel run to 15 degrees"
else
    fail "parallel run (see $parallel/log.Allrun)"; tail -20 "$parallel/log.Allrun"
fi

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" "$parallel" <<'PYEOF' && pass "parallel points equal serial (rel 1e-9); 2D columns move identically, in plane" || fail "serial/parallel comparison"
import math, re, sys
from foamPoints import read_points, max_difference, max_norm
s0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
s = read_points(sys.argv[1] + '/15/polyMesh/points')
p = read_points(sys.argv[2] + '/15/polyMesh/points')
assert len(s) == len(p), 'point counts differ'
scale = max_norm(s)
err = max_difference(s, p)
print('  max |serial - parallel| / scale = %.3e' % (err/scale))
assert err/scale < 1e-9
moved = max_difference(s0, s)
print('  max displacement = %.4f' % moved)
assert moved > 0.1, 'mesh did not move'
# 2D: the front and back points of a column move identically, in the plane
cols = {}
for u, v in zip(s0, s):
    cols.setdefault((u[0], u[1]), []).append((u, v))
bad = 0
for pts in cols.values():
    assert len(pts) == 2, 'a column without two points'
    (u1, v1), (u2, v2) = pts
    if abs(v1[0] - v2[0]) > 0 or abs(v1[1] - v2[1]) > 0: bad += 1
    if v1[2] != u1[2] or v2[2] != u2[2]: bad += 1
print('  columns: %d, front/back or out-of-plane mismatches: %d' % (len(cols), bad))
assert bad == 0
PYEOF

finish
