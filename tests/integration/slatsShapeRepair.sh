#!/bin/bash
#------------------------------------------------------------------------------
# shapeRepair on slatsAndFlaps (coarse mesh, rigidMotionRbf Wendland C2
# supportRadius 2, the tutorial's dictionary), deflected down to step 55,
# past the last valid step without the repair (46):
#   - without shapeRepair, checkMotion stop ends the run at step 47 with
#     the invalid-mesh error (the repair is what carries it further);
#   - with it, the run reaches step 55, the log reports the repair there,
#     checkMesh at 55 says "Mesh OK.";
#   - against the same run without the repair (checkMotion warn), every
#     point of the walls (slat, main, flap1, flap2, outer) is the same to
#     the bit, some points differ but not most of them (the repair is
#     local), and the run without it has inverted triangles at 55;
#   - 2 processors give the serial points at 55 bitwise, and so does a
#     run restarted from step 50 (the repair is computed from the current
#     time's interpolated motion: nothing carried between steps).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=55
repairDir="$RBFQ_TEST_DIR/slatsShapeRepair"
rm -rf "$repairDir"
mkdir -p "$repairDir"
RBFQ_TEST_DIR="$repairDir"
freshCase fourElementAirfoil fourElementAirfoil > /dev/null
base="$(freshCase slatsAndFlaps slatsAndFlaps)"

# The mesh (the tutorial's run to its setting, then its times removed)
if (cd "$base" && ./Allrun -coarse > log.Allrun 2>&1 &&
    foamListTimes -rm > /dev/null 2>&1 && rm -f log.moveDynamicMesh)
then
    pass "slatsAndFlaps coarse mesh"
else
    fail "slatsAndFlaps -coarse (see $base/log.Allrun)"; finish
fi
grep -q "shapeRepair" "$base/constant/dynamicMeshDict" \
    && pass "the tutorial's dictionary has shapeRepair" \
    || fail "the tutorial's dictionary lacks shapeRepair"

# variant name checkMotion repair(yes|no) -> prints dir
variant()
{
    local dir
    dir="$(copyCase "$base" "$1")" || return 1
    (
        cd "$dir" &&
        foamDictionary system/controlDict -entry endTime -set "$T" &&
        foamDictionary system/controlDict -entry writeInterval -set "$T" &&
        foamDictionary constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/checkMotion -set "$2" &&
        if [ "$3" = no ]
        then
            foamDictionary constant/dynamicMeshDict \
                -entry rbfQuaternionCoeffs/shapeRepair -remove
        fi
    ) > /dev/null 2>&1 && echo "$dir"
}

none="$(variant noRepair stop no)" || { fail "noRepair set-up"; finish; }
repaired="$(variant repair stop yes)" || { fail "repair set-up"; finish; }
unrepaired="$(variant unrepaired warn no)" || { fail "unrepaired set-up"; finish; }
parallel="$(variant repairParallel stop yes)" || { fail "repairParallel set-up"; finish; }
restart="$(variant repairRestart stop yes)" || { fail "repairRestart set-up"; finish; }

stopsWithoutRepair "$none" 47 "$T" step
reachesWithRepair "$repaired" "$T" step "$T"

(cd "$unrepaired" && moveDynamicMesh > log.moveDynamicMesh 2>&1)

# A restart from step 50, where the repair acts, to 55
if (cd "$restart" &&
    foamDictionary system/controlDict -entry endTime -set 50 > /dev/null &&
    foamDictionary system/controlDict -entry writeInterval -set 50 > /dev/null &&
    moveDynamicMesh > log.moveDynamicMesh 2>&1 &&
    foamDictionary system/controlDict -entry endTime -set "$T" > /dev/null &&
    foamDictionary system/controlDict -entry writeInterval -set "$T" > /dev/null &&
    foamDictionary system/controlDict -entry startFrom -set latestTime > /dev/null &&
    moveDynamicMesh > log.restart 2>&1) && [ -d "$restart/$T" ] &&
    grep -q "shape repair at time 50:" "$restart/log.moveDynamicMesh"
then
    pass "with shapeRepair: 0 -> 50 (repaired there), restarted 50 -> $T"
else
    fail "with shapeRepair: the restart (see $restart)"
fi
parallelWithRepair "$parallel" "$T" step

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$repaired" "$unrepaired" "$parallel" "$T" "$restart" <<'PYEOF' \
    && pass "walls bitwise, the repair local, the unrepaired mesh inverted, 2 processors and the restart bitwise" \
    || fail "point comparisons"
import re
import sys
from foamPoints import read_points, patch_points
rep, unrep, par, t, rst = sys.argv[1:6]
x0 = read_points(rep + '/constant/polyMesh/points')
a = read_points('%s/%s/polyMesh/points' % (rep, t))
b = read_points('%s/%s/polyMesh/points' % (unrep, t))
p = read_points('%s/%s/polyMesh/points' % (par, t))
ok = len(a) == len(b) == len(p) == len(x0)
walls = set()
for name in ('slat', 'main', 'flap1', 'flap2', 'outer'):
    walls |= set(patch_points(rep, name))
wallDiff = max(max(abs(u - v) for u, v in zip(a[i], b[i])) for i in walls)
moved = [i for i in range(len(a)) if a[i] != b[i]]
print('  %d points, %d on the walls: largest wall difference %.1e; %d points'
      ' moved by the repair (%.1f %%)'
      % (len(a), len(walls), wallDiff, len(moved), 100.0*len(moved)/len(a)))
ok &= len(walls) > 200 and wallDiff == 0 and 0 < len(moved) < 0.35*len(a)

# Inverted triangles in the front plane of the unrepaired mesh, none in
# the repaired one (signed areas against the reference's orientation)
faces = open(rep + '/constant/polyMesh/faces').read()
z0 = min(q[2] for q in x0)
body = faces[re.search(r'\n(\d+)\s*\n\(', faces).end():]
tris = [list(map(int, m.group(1).split()))
        for m in re.finditer(r'(?<!\d)3\(([^)]*)\)', body)]
tris = [f for f in tris if all(abs(x0[i][2] - z0) < 1e-12 for i in f)]
def area(x, f):
    (ax, ay, _), (bx, by, _), (cx, cy, _) = (x[i] for i in f)
    return (bx - ax)*(cy - ay) - (by - ay)*(cx - ax)
sign = [1 if area(x0, f) > 0 else -1 for f in tris]
badA = sum(1 for f, s in zip(tris, sign) if s*area(a, f) <= 0)
badB = sum(1 for f, s in zip(tris, sign) if s*area(b, f) <= 0)
print('  %d front triangles: inverted with the repair %d, without %d'
      % (len(tris), badA, badB))
ok &= len(tris) > 2000 and badA == 0 and badB > 0

parDiff = max(max(abs(u - v) for u, v in zip(a[i], p[i])) for i in range(len(a)))
print('  serial vs 2 processors: largest difference %.1e' % parDiff)
ok &= parDiff == 0
r = read_points('%s/%s/polyMesh/points' % (rst, t))
rstDiff = max(max(abs(u - v) for u, v in zip(a[i], r[i])) for i in range(len(a)))
print('  uninterrupted vs restarted from 50: largest difference %.1e' % rstDiff)
ok &= len(r) == len(a) and rstDiff == 0
sys.exit(0 if ok else 1)
PYEOF

finish
