#!/bin/bash
#------------------------------------------------------------------------------
# OpenFOAM's movingCone (tutorials/movingConeSlip, -motionOnly): a wedge
# mesh, the cone pushed 3 mm along the axis in 600 steps, the far fields
# slip, the gap behind the cone closing from 3.5 to 0.5 mm:
#   - rbf and rigidMotionRbf (linearSpline, distanceScaling (1 0.1 1)) run
#     the 600 steps with checkMesh OK at the end, and a largest
#     non-orthogonality no worse than the tutorial's own
#     velocityComponentLaplacian on the same mesh (run beside them);
#   - at the end, the points of the wedge planes have moved in their
#     planes and the axis points along the axis, and the points of the slip
#     far fields are on their plane (y = 2.5 mm) to 1e-11 of the domain's
#     length, and did slide (behind the cone they moved along the axis).
#     The wedge's tolerances are 1e-9 of the domain and 1e-8 of the axial
#     motion: the tutorial's vertices have 8 significant digits, so its
#     wedge planes are planar to 2.7e-10 of the domain and meet in a line
#     4e-9 off the x axis; the solver follows the mesh's own planes;
#   - the same motion with isotropic distances and Wendland C2 (the
#     defaults) inverts cells before the end: the check above is not one
#     that any setting passes.
# Skipped (77) without OpenFOAM's tutorials ($FOAM_TUTORIALS).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

[ -d "${FOAM_TUTORIALS:-}/incompressible/pimpleFoam/laminar/movingCone" ] \
    || { echo "  skip: no movingCone in \$FOAM_TUTORIALS"; exit 77; }

case="$(freshCase movingConeSlip coneSlip)"
if (cd "$case" && ./Allrun -motionOnly > log.Allrun 2>&1)
then
    pass "Allrun -motionOnly: every rbfQuaternion run Mesh OK at 3 mm"
else
    fail "Allrun -motionOnly (see $case/log.Allrun)"
    tail -5 "$case/log.Allrun"
fi

# The largest non-orthogonality of a run, from results.md
nonOrtho()
{
    awk -F'|' -v r="$1" '$2 ~ "^ " r " $" {gsub(/ /, "", $5); print $5}' \
        "$case/results.md"
}
lap="$(nonOrtho velocityComponentLaplacian)"
for method in rbf rigidMotionRbf
do
    mine="$(nonOrtho "rbfQuaternion-$method")"
    if [ -n "$mine" ] && [ -n "$lap" ] \
        && awk -v a="$mine" -v b="$lap" 'BEGIN {exit !(a <= b)}'
    then
        pass "$method: max non-orthogonality $mine <= velocityComponentLaplacian's $lap"
    else
        fail "$method: max non-orthogonality '$mine' against velocityComponentLaplacian's '$lap'"
    fi
done

# Wedge planes, axis and slip far fields at the end
for method in rbf rigidMotionRbf
do
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
        "$case/rbfQuaternion-$method" <<'PYEOF' \
        && pass "$method: wedge planes, axis and slip far fields to the mesh's precision" \
        || fail "$method: a wedge, axis or slip point left its surface"
import math, sys
from foamPoints import read_points, patch_points
case = sys.argv[1]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points(case + '/0.003/polyMesh/points')
L = 7.5e-3
a = math.radians(2.5)
def d(i, k):
    return x[i][k] - x0[i][k]
axis = [i for i, p in enumerate(x0) if math.hypot(p[1], p[2]) < 1e-12*L]
off = set(axis)
ok = len(axis) > 30
for name, side in (('back', -1), ('front', 1)):
    pts = [i for i in patch_points(case, name) if i not in off]
    n = (0, -math.sin(a), side*math.cos(a))
    err = max(abs(sum(n[k]*d(i, k) for k in range(3))) for i in pts)/L
    print('  %s: %d points, motion normal to the plane / L %.1e' % (name, len(pts), err))
    ok &= len(pts) > 900 and err < 1e-9
rAxis = max(math.hypot(d(i, 1), d(i, 2)) for i in axis)/L
along = max(abs(d(i, 0)) for i in axis)/L
print('  %d axis points: radial motion / L %.1e (along the axis %.2f)'
      % (len(axis), rAxis, along))
ok &= rAxis < 1e-8*along
slid = 0
for name in ('farField', 'farFieldMoving'):
    pts = patch_points(case, name)
    err = max(abs(d(i, 1)) for i in pts)/L
    slid += sum(1 for i in pts if abs(d(i, 0)) > 1e-4)
    print('  %s: %d points, off y = 2.5 mm / L %.1e' % (name, len(pts), err))
    ok &= err < 1e-11
print('  %d far-field points slid more than 0.1 mm along the axis' % slid)
ok &= slid > 50
sys.exit(0 if ok else 1)
PYEOF
done

# The defaults (Wendland C2, isotropic) do not get there
iso="$(copyCase "$case/rbfQuaternion-rbf" coneSlipDefaults)"
rm -rf "$iso"/0.0*
foamDictionary -remove -entry rbfQuaternionCoeffs/kernel \
    "$iso/constant/dynamicMeshDict" > /dev/null 2>&1
foamDictionary -remove -entry rbfQuaternionCoeffs/distanceScaling \
    "$iso/constant/dynamicMeshDict" > /dev/null 2>&1
(cd "$iso" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
if grep -q "gives an invalid mesh" "$iso/log.moveDynamicMesh"
then
    pass "the defaults: invalid cells reported from $(grep -m1 'gives an invalid mesh' \
        "$iso/log.moveDynamicMesh" | sed 's/.*at time \([^ ]*\) .*/\1/') s"
else
    fail "the defaults gave no invalid mesh: the acceptance above proves nothing (see $iso)"
fi

finish
