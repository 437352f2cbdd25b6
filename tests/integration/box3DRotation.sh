#!/bin/bash
#------------------------------------------------------------------------------
# 3D: a box-shaped body (tetrahedral gmsh mesh, tests/integration/cases/box3D)
# turned 20 degrees about an oblique axis through an off-centre point, with
# the hybrid (Wendland C2, Gaussian weight), checkMotion stop:
#   - the run completes and checkMesh on the last time is clean;
#   - every body point is exactly where the rigid rotation puts it;
#   - 2 processors give the serial points (relative 1e-9).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

serial="$(gmshCase box3D box3DSerial)" \
    || { fail "mesh generation in $RBFQ_TEST_DIR/box3DSerial"; finish; }
parallel="$(gmshCase box3D box3DParallel)" \
    || { fail "mesh generation in $RBFQ_TEST_DIR/box3DParallel"; finish; }

if (cd "$serial" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
then
    pass "serial run to 20 degrees"
else
    fail "serial run"; grep -A8 "FATAL" "$serial/log.moveDynamicMesh" | head -10
fi
(cd "$serial" && checkMesh -latestTime > log.checkMesh 2>&1)
grep -q "Mesh OK." "$serial/log.checkMesh" && [ -d "$serial/10" ] \
    && pass "checkMesh clean at 20 degrees" || fail "checkMesh at 20 degrees"

if moveParallel "$parallel" log.moveDynamicMesh &&
    (cd "$parallel" && reconstructPar -latestTime > log.reconstructPar 2>&1)
then
    pass "parallel run (2 processors)"
else
    fail "parallel run (see $parallel)"
fi

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" "$parallel" <<'PYEOF' && pass "body rigidly rotated; parallel equals serial" || fail "point checks"
import math, re, sys
from foamPoints import read_points, max_difference, max_norm, rotated
s0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
s = read_points(sys.argv[1] + '/10/polyMesh/points')
p = read_points(sys.argv[2] + '/10/polyMesh/points')
def rot(x):
    # about axis (1 2 3) by 20 degrees through (0.2 0.1 0)
    return rotated(x, (1, 2, 3), 20, (0.2, 0.1, 0))
onBody = [i for i, x in enumerate(s0)
          if abs(x[0]) <= 1 + 1e-9 and abs(x[1]) <= 0.5 + 1e-9 and abs(x[2]) <= 0.3 + 1e-9]
err = max(max(abs(u - v) for u, v in zip(rot(s0[i]), s[i])) for i in onBody)
print('  body points: %d, max error against the rigid rotation %.2e' % (len(onBody), err))
assert len(onBody) > 50 and err < 1e-12
scale = max_norm(s)
dif = max_difference(s, p)
print('  max |serial - parallel| / scale = %.2e' % (dif/scale))
assert dif/scale < 1e-9
PYEOF

finish
