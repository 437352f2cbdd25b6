#!/bin/bash
#------------------------------------------------------------------------------
# A full turn of the sycamore leaf: its tutorial's Allrun -fullTurn (the
# default mesh, 360 steps of 1 degree, method rigidMotionRbf, kernel CTPSC0,
# supportRadius 15, polynomial, checkMotion stop: a step whose mesh is
# invalid is fatal), in a fresh copy:
#   - the run succeeds, the log names the method, kernel and polynomial, and
#     checkMesh at 360 degrees says "Mesh OK.";
#   - the leaf's points at 360 are its reference points (a full turn, to
#     1e-9 of the leaf's size), the circle's have not moved;
#   - the mesh really turned with the leaf: every interior point within 0.05
#     of the leaf, its angle about the origin followed through the times
#     written every 5 degrees, has turned by more than 300 degrees (a motion
#     that flipped at 180 degrees, or did not turn the cells, would not).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

leaf="$(freshCase sycamoreLeaf leafFullTurn)"

if (cd "$leaf" && ./Allrun -fullTurn > log.Allrun 2>&1)
then
    pass "Allrun -fullTurn"
else
    fail "Allrun -fullTurn (see $leaf/log.Allrun)"
    tail -20 "$leaf/log.Allrun"
    finish
fi

grep -q "method rigidMotionRbf, kernel CTPSC0 supportRadius 15.*polynomial" \
    "$leaf/log.moveDynamicMesh" \
    && pass "the log: method rigidMotionRbf, kernel CTPSC0, supportRadius 15, polynomial" \
    || fail "the log does not name rigidMotionRbf, CTPSC0, supportRadius 15 and the polynomial"

grep -q "^Time = 360\$" "$leaf/log.checkMesh.latestTime" 2> /dev/null \
    && grep -q "^Mesh OK\." "$leaf/log.checkMesh.latestTime" \
    && pass "checkMesh at 360 degrees: Mesh OK." \
    || fail "checkMesh at 360 degrees (see $leaf/log.checkMesh.latestTime)"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$leaf" <<'PYEOF' && pass "leaf back at its reference points, circle fixed, the cells next to the leaf turned past 300 degrees" || fail "point checks"
import math, sys
import numpy as np
from foamPoints import read_points, patch_points
case = sys.argv[1]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points(case + '/360/polyMesh/points')
leaf = patch_points(case, 'leaf')
outer = patch_points(case, 'outer')
size = max(math.hypot(x0[i][0], x0[i][1]) for i in leaf)
ok = True

e = max(max(abs(u - v) for u, v in zip(x0[i], x[i])) for i in leaf)
print('  leaf: %d points, max distance from the reference at 360 degrees'
      ' %.2e (relative %.2e)' % (len(leaf), e, e/size))
ok &= len(leaf) > 100 and e < 1e-9*size
d = max(max(abs(u - v) for u, v in zip(x0[i], x[i])) for i in outer)
print('  outer: %d points, max displacement %.1e' % (len(outer), d))
ok &= len(outer) > 20 and d == 0

# Interior points within 0.05 of the leaf's points (in the plane)
p0 = np.array(x0)[:, :2]
gap = np.full(len(p0), np.inf)
for j in leaf:
    gap = np.minimum(gap, np.hypot(*(p0 - p0[j]).T))
gap[leaf] = np.inf
near = [int(i) for i in np.flatnonzero(gap < 0.05)]
turned = [0.0]*len(near)
prev = [math.atan2(x0[i][1], x0[i][0]) for i in near]
for t in range(5, 361, 5):
    xt = read_points(case + '/%d/polyMesh/points' % t)
    for k, i in enumerate(near):
        a = math.atan2(xt[i][1], xt[i][0])
        da = (a - prev[k] + math.pi) % (2*math.pi) - math.pi
        turned[k] += da
        prev[k] = a
least = math.degrees(min(turned)) if near else 0
print('  %d interior points within 0.05 of the leaf: turned by %.1f to %.1f'
      ' degrees' % (len(near), least, math.degrees(max(turned)) if near else 0))
ok &= len(near) > 100 and least > 300
sys.exit(0 if ok else 1)
PYEOF

finish
