#!/bin/bash
#------------------------------------------------------------------------------
# Axisymmetric (wedge) meshes: tutorials/axisymmetricCone shortened to 10
# steps (the projectile moves 0.5 along the axis), on a 5 degree wedge about
# the x axis:
#   - methods rbf, hybrid and rigidMotionRbf: the run completes and
#     checkMesh at the last time is clean; every point of the two wedge
#     planes is on its plane and every point of the axis on the axis to
#     1e-12 of the domain's length (10); the projectile is translated by
#     0.5 along x to 1e-12; points off the body do move (the mesh follows);
#   - rbf on 2 processors (decomposePar, mpirun, reconstructPar) gives the
#     serial points (1e-12 of the domain);
#   - rigidMotionRbf (a method with a state) restarted at the half-way time
#     gives the uninterrupted run's points (1e-12 of the domain);
#   - bad input: a rotation about the y axis (not the wedge's axis) and a
#     translation off the axis are FatalIOErrors naming the patch and the
#     solidBodyMotionFunction, with no time directory written; a rotation
#     about the wedge's own axis is accepted and moves no point; a
#     0/pointDisplacement condition along the axis moves the body as the
#     dictionary's motion does, one with a component off the wedge planes
#     is a FatalIOError naming the patch, with nothing written;
#   - a symmetryPlane across the axis (the outlet): the centres are
#     mirrored across it in the meridional plane, its points slide in it.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

base="$(freshCase axisymmetricCone wedgeBase)"
(
    cd "$base" || exit 1
    blockMesh > log.blockMesh 2>&1 && cp -r 0.orig 0 &&
    foamDictionary system/controlDict -entry endTime -set 0.5 &&
    foamDictionary system/controlDict -entry writeInterval -set 5
) > /dev/null 2>&1 && pass "wedge mesh (blockMesh)" \
    || { fail "wedge mesh (see $base)"; finish; }

# wedgeCase name [method]: a copy of the base case
wedgeCase()
{
    local dir
    dir="$(copyCase "$base" "$1")" || { fail "could not copy $base"; return 1; }
    if [ -n "${2:-}" ]
    then
        foamDictionary -entry rbfQuaternionCoeffs/method -set "$2" \
            "$dir/constant/dynamicMeshDict" > /dev/null 2>&1 \
            || { fail "could not set method $2 in $dir"; return 1; }
    fi
    echo "$dir"
}

# checkWedge dir time: planes, axis, body
checkWedge()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$1" "$2" <<'PYEOF'
import math, sys
from foamPoints import read_points, patch_points
case, t = sys.argv[1:]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points('%s/%s/polyMesh/points' % (case, t))
L = 10.0
a = math.radians(2.5)
# the planes: back -sin(a) y - cos(a) z = 0, front -sin(a) y + cos(a) z = 0
def fromPlane(p, side):
    return abs(-math.sin(a)*p[1] + side*math.cos(a)*p[2])
axis = [i for i, p in enumerate(x0) if math.hypot(p[1], p[2]) < 1e-12]
off = set(axis)
worst = {}
for name, side in (('back', -1), ('front', 1)):
    pts = [i for i in patch_points(case, name) if i not in off]
    worst[name] = (len(pts), max(fromPlane(x0[i], side) for i in pts)/L,
                   max(fromPlane(x[i], side) for i in pts)/L)
rAxis = max(math.hypot(x[i][1], x[i][2]) for i in axis)/L
body = patch_points(case, 'projectile')
bodyErr = max(max(abs(x[i][0] - x0[i][0] - 0.5), abs(x[i][1] - x0[i][1]),
                  abs(x[i][2] - x0[i][2])) for i in body)/L
moved = sum(1 for i in range(len(x0)) if i not in set(body)
            and math.dist(x[i], x0[i]) > 1e-3)
for name in ('back', 'front'):
    print('  %s: %d points, distance from the plane / L: %.2e (reference %.2e)'
          % (name, worst[name][0], worst[name][2], worst[name][1]))
print('  %d axis points: largest radius / L %.2e; projectile error / L %.2e;'
      ' %d other points moved' % (len(axis), rAxis, bodyErr, moved))
ok = all(w[0] > 700 and w[2] < 1e-12 for w in worst.values())
ok &= len(axis) == 37 and rAxis < 1e-12 and bodyErr < 1e-12 and moved > 200
sys.exit(0 if ok else 1)
PYEOF
}

checkMeshOK()
{
    (cd "$1" && checkMesh -latestTime > log.checkMesh.latestTime 2>&1) &&
    grep -q "^Time = 0.5\$" "$1/log.checkMesh.latestTime" &&
    grep -q "^Mesh OK\." "$1/log.checkMesh.latestTime"
}

# Serial runs of the three methods
for method in rbf hybrid rigidMotionRbf
do
    dir="$(wedgeCase "wedge_$method" "$method")" || continue
    if (cd "$dir" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -d "$dir/0.5" ]
    then
        pass "$method: run to 0.5"
    else
        fail "$method: run (see $dir/log.moveDynamicMesh)"
        grep -A6 "FATAL" "$dir/log.moveDynamicMesh" | head -8
        continue
    fi
    checkWedge "$dir" 0.5 && pass "$method: wedge planes, axis and projectile" \
        || fail "$method: wedge planes, axis or projectile"
    checkMeshOK "$dir" && pass "$method: checkMesh OK at 0.5 (max non-orthogonality $(sed -n \
        's/.*non-orthogonality Max: \([^ ]*\).*/\1/p' "$dir/log.checkMesh.latestTime"))" \
        || fail "$method: checkMesh at 0.5 (see $dir/log.checkMesh.latestTime)"
done

# samePoints a b time label: the points of a and b at time, to 1e-12 of L
samePoints()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$@" <<'PYEOF'
import sys
from foamPoints import read_points, max_difference
a, b, t, label = sys.argv[1:]
d = max_difference(read_points('%s/%s/polyMesh/points' % (a, t)),
                   read_points('%s/%s/polyMesh/points' % (b, t)))/10.0
print('  max |%s| / L = %.2e' % (label, d))
sys.exit(0 if d < 1e-12 else 1)
PYEOF
}

# 2 processors
par="$(wedgeCase wedge_parallel rbf)"
if moveParallel "$par" log.moveDynamicMesh \
&& (cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) && [ -d "$par/0.5" ]
then
    pass "rbf on 2 processors"
    samePoints "$RBFQ_TEST_DIR/wedge_rbf" "$par" 0.5 "serial - parallel" \
        && pass "2 processors give the serial points" || fail "parallel differs from serial"
else
    fail "rbf on 2 processors (see $par)"
    grep -A6 "FATAL" "$par/log.moveDynamicMesh" | head -8
fi

# Restart (rigidMotionRbf: the method with a state)
split="$(wedgeCase wedge_restart rigidMotionRbf)"
if (
    cd "$split" &&
    foamDictionary system/controlDict -entry endTime -set 0.25 > /dev/null &&
    moveDynamicMesh > log.moveDynamicMesh 2>&1 &&
    foamDictionary system/controlDict -entry startFrom -set latestTime > /dev/null &&
    foamDictionary system/controlDict -entry endTime -set 0.5 > /dev/null &&
    moveDynamicMesh > log.restart 2>&1
) && [ -d "$split/0.5" ]
then
    pass "rigidMotionRbf: run to 0.25, restart to 0.5"
    samePoints "$RBFQ_TEST_DIR/wedge_rigidMotionRbf" "$split" 0.5 "restart - uninterrupted" \
        && pass "restart gives the uninterrupted run's points" || fail "restart differs"
else
    fail "restart (see $split)"
fi

# refused dir pattern what: a FatalIOError at the first step (time 0.05)
# whose message has pattern, and no time directory written
refused()
{
    if grep -q "FOAM FATAL IO ERROR" "$1/log.moveDynamicMesh" \
    && grep -q "$2" "$1/log.moveDynamicMesh" \
    && grep -q "rbfQuaternion: at time 0.05 " "$1/log.moveDynamicMesh" \
    && [ -z "$(find "$1" -maxdepth 1 -name '0.*' -print -quit)" ]
    then
        pass "$3: FatalIOError at the first step naming the patch, no time directory written"
    else
        fail "$3 not refused clearly (see $1/log.moveDynamicMesh)"
        grep -A8 "FATAL" "$1/log.moveDynamicMesh" | head -10
    fi
}

# badMotion name motion what: a motion that leaves the wedge planes is a
# FatalIOError naming the patch and its solidBodyMotionFunction; nothing
# is written
badMotion()
{
    local dir
    dir="$(wedgeCase "wedge_$1")" || return
    foamDictionary -entry rbfQuaternionCoeffs/movingPatches/projectile -set "$2" \
        "$dir/constant/dynamicMeshDict" > /dev/null 2>&1 || { fail "set $1"; return; }
    (cd "$dir" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    grep -q "off the wedge planes" "$dir/log.moveDynamicMesh" \
        && grep -q "dynamicMeshDict" "$dir/log.moveDynamicMesh" \
        || fail "$3: the message does not say the motion leaves the planes, or the file"
    refused "$dir" "solidBodyMotionFunction of moving patch 'projectile'" "$3"
}
badMotion tiltY "{ solidBodyMotionFunction rotatingMotion; origin (0 0 0); axis (0 1 0); omega 0.1; }" \
    "a rotation about the y axis"
badMotion offAxis "{ solidBodyMotionFunction linearMotion; velocity (0.2 0.1 0); }" \
    "a translation off the axis"

# The motion from 0/pointDisplacement: along the axis it moves the body (its
# axis points too); a condition that moves points off their wedge planes
# is a FatalIOError naming the patch, with nothing written
condCase()
{
    local dir
    dir="$(wedgeCase "wedge_$1")" || return 1
    (
        cd "$dir" || exit 1
        foamDictionary -entry rbfQuaternionCoeffs/movingPatches -set "(projectile)" \
            constant/dynamicMeshDict &&
        foamDictionary -entry boundaryField/projectile -set \
            "{ type solidBodyMotionDisplacement; solidBodyMotionFunction linearMotion; velocity $2; value uniform (0 0 0); }" \
            0/pointDisplacement &&
        moveDynamicMesh > log.moveDynamicMesh 2>&1
    ) > /dev/null 2>&1
    echo "$dir"
}
cond="$(condCase condAxial "(1 0 0)")"
if [ -d "$cond/0.5" ] && checkWedge "$cond" 0.5
then
    pass "a condition along the axis moves the body, planes and axis kept"
else
    fail "condition along the axis (see $cond/log.moveDynamicMesh)"
fi
cond="$(condCase condOff "(1 0 0.01)")"
refused "$cond" "the condition of moving patch 'projectile' in pointDisplacement moves points off" \
    "a condition off the wedge planes"

# A symmetryPlane across the axis (the outlet, x = 6): its points stay in
# it, and the centres are mirrored across it in the meridional plane (the
# set-up has about twice the centres).  (The axial translation gives no
# radial motion anywhere: the plane's points stay where they are.)
sym="$(wedgeCase wedge_symmetryPlane)"
(
    cd "$sym" || exit 1
    foamDictionary -entry entry0/outlet/type -set symmetryPlane constant/polyMesh/boundary &&
    foamDictionary -entry boundaryField/outlet -set "{ type symmetryPlane; }" 0/pointDisplacement &&
    foamDictionary -entry rbfQuaternionCoeffs/staticPatches -set "(inlet tube)" constant/dynamicMeshDict &&
    moveDynamicMesh > log.moveDynamicMesh 2>&1
) > /dev/null 2>&1
nc() { sed -n 's/.*set-up: \([0-9]*\) centres.*/\1/p' "$1/log.moveDynamicMesh"; }
if [ -d "$sym/0.5" ] && [ "$(nc "$sym")" -gt $(( $(nc "$RBFQ_TEST_DIR/wedge_rbf") * 3 / 2 )) ] \
&& PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$sym" <<'PYEOF'
import math, sys
from foamPoints import read_points, patch_points
x0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
x = read_points(sys.argv[1] + '/0.5/polyMesh/points')
pts = patch_points(sys.argv[1], 'outlet')
off = max(abs(x[i][0] - 6) for i in pts)
print('  symmetryPlane outlet: %d points, max |x - 6| %.2e' % (len(pts), off))
sys.exit(0 if len(pts) == 21 and off < 1e-12 else 1)
PYEOF
then
    pass "symmetryPlane on a wedge mesh: centres mirrored, its points stay in it"
else
    fail "symmetryPlane on a wedge mesh (see $sym/log.moveDynamicMesh)"
fi

# A rotation about the wedge's own axis: accepted, no point moves
spin="$(wedgeCase wedge_spin)"
foamDictionary -entry rbfQuaternionCoeffs/movingPatches/projectile -set \
    "{ solidBodyMotionFunction rotatingMotion; origin (3 0 0); axis (-1 0 0); omega 0.5; }" \
    "$spin/constant/dynamicMeshDict" > /dev/null 2>&1
if (cd "$spin" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -d "$spin/0.5" ] \
&& PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$spin" <<'PYEOF'
import sys
from foamPoints import read_points, max_difference
d = max_difference(read_points(sys.argv[1] + '/constant/polyMesh/points'),
                   read_points(sys.argv[1] + '/0.5/polyMesh/points'))
print('  spin about the axis: max point motion %.2e' % d)
sys.exit(0 if d < 1e-12 else 1)
PYEOF
then
    pass "a rotation about the wedge's own axis moves no point"
else
    fail "rotation about the wedge's axis (see $spin/log.moveDynamicMesh)"
fi

finish
