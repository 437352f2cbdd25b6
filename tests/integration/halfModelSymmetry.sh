#!/bin/bash
#------------------------------------------------------------------------------
# 3D half-model: a box-shaped body cut by a symmetryPlane (y = 0), pitched
# 20 degrees about the axis (0 1 0) through (0.2 0 0), tetrahedral mesh
# (tests/integration/cases/halfBox3D), for the hybrid and rigidMotionRbf,
# serial, and rigidMotionRbf on 2 processors:
#   - the run completes and checkMesh on the last time is clean;
#   - every point of the symmetry plane stays in it (|y| below 1e-12), and
#     the plane's interior points do move (they slide, they are not held);
#   - the body is exactly where the rigid rotation puts it;
#   - 2 processors give the serial points (relative 1e-9).
# Also: on a wedge (axisymmetric) mesh a rotation about the wedge's own axis
# moves no point (it changes no point's axial coordinate and radius).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

# makeCase name [method] -> prints dir; non-zero status on failure
makeCase()
{
    local dir
    dir="$(gmshCase halfBox3D "$1")" &&
    (
        cd "$dir" &&
        foamDictionary -entry entry0/symmetry/type -set symmetryPlane \
            constant/polyMesh/boundary > /dev/null &&
        if [ -n "${2:-}" ]
        then
            foamDictionary -precision 17 -entry rbfQuaternionCoeffs/method -set "$2" \
                constant/dynamicMeshDict > /dev/null
        fi
    ) && echo "$dir"
}

# checkCase dir label: symmetry points in the plane, body rigid
checkCase()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$1" <<'PYEOF'
import math, sys
from foamPoints import read_points, rotated
s0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
s = read_points(sys.argv[1] + '/10/polyMesh/points')
def rot(x):
    return rotated(x, (0, 1, 0), 20, (0.2, 0, 0))
onPlane = [i for i, x in enumerate(s0) if abs(x[1]) < 1e-12]
onBody = [i for i, x in enumerate(s0)
          if abs(x[0]) <= 1 + 1e-9 and 0 <= x[1] <= 0.5 + 1e-9 and abs(x[2]) <= 0.3 + 1e-9]
inner = [i for i in onPlane if i not in set(onBody)
         and max(abs(s0[i][0]), abs(s0[i][2])) < 4 - 1e-9]
yMax = max(abs(s[i][1]) for i in onPlane)
moved = max(math.dist(s[i], s0[i]) for i in inner)
err = max(max(abs(u - v) for u, v in zip(rot(s0[i]), s[i])) for i in onBody)
print('  plane points %d (%d free): max |y| %.2e, largest slide %.3f; body'
      ' points %d: max error against the rigid rotation %.2e'
      % (len(onPlane), len(inner), yMax, moved, len(onBody), err))
assert len(inner) > 20 and yMax < 1e-12 and moved > 0.05
assert len(onBody) > 50 and err < 1e-12
PYEOF
}

for method in hybrid rigidMotionRbf
do
    dir="$(makeCase "half_$method" "$method")" \
        || { fail "$method: mesh generation in $RBFQ_TEST_DIR/half_$method"; continue; }
    if (cd "$dir" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    then
        pass "$method: run to 20 degrees"
    else
        fail "$method: run"; grep -A8 "FATAL" "$dir/log.moveDynamicMesh" | head -10
        continue
    fi
    grep -q "sliding points: .* on symmetry (symmetryPlane, planar)" "$dir/log.moveDynamicMesh" \
        && pass "$method: sliding points reported" \
        || fail "$method: no sliding points reported"
    (cd "$dir" && checkMesh -latestTime > log.checkMesh 2>&1)
    grep -q "Mesh OK." "$dir/log.checkMesh" \
        && pass "$method: checkMesh clean at 20 degrees" \
        || fail "$method: checkMesh at 20 degrees"
    checkCase "$dir" && pass "$method: symmetry points in the plane, body rigid" \
        || fail "$method: point checks"
done

serial="$RBFQ_TEST_DIR/half_rigidMotionRbf"
parallel="$RBFQ_TEST_DIR/half_parallel"
if makeCase half_parallel rigidMotionRbf > /dev/null &&
    moveParallel "$parallel" log.moveDynamicMesh &&
    (cd "$parallel" && reconstructPar -latestTime > log.reconstructPar 2>&1)
then
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" "$parallel" <<'PYEOF' && pass "2 processors equal serial" || fail "parallel points"
import sys
from foamPoints import read_points, max_difference, max_norm
s = read_points(sys.argv[1] + '/10/polyMesh/points')
p = read_points(sys.argv[2] + '/10/polyMesh/points')
d = max_difference(s, p)/max_norm(s)
print('  max |serial - parallel| / scale = %.2e' % d)
assert d < 1e-9
PYEOF
else
    fail "parallel run (see $parallel)"
fi

# A wedge (axisymmetric) mesh, an annular sector of 5 degrees (blockMesh,
# vertices with 17 digits), its inner wall turning about the wedge's own
# axis: accepted, and no point moves (the spin changes no point's axial coordinate and radius; see
# wedgeAxisymmetric.sh for the wedge tests themselves)
wedge="$RBFQ_TEST_DIR/half_wedge"
rm -rf "$wedge"
cp -r "$RBFQ_TOP/tests/integration/cases/halfBox3D" "$wedge"
(
    cd "$wedge" || exit 1
    c=0.99904822158185776; s=0.043619387365336
    cat > system/blockMeshDict <<EOW
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices
(
    (0 $(awk "BEGIN{printf \"%.17g\", 0.5*$c}") $(awk "BEGIN{printf \"%.17g\", -0.5*$s}"))
    (1 $(awk "BEGIN{printf \"%.17g\", 0.5*$c}") $(awk "BEGIN{printf \"%.17g\", -0.5*$s}"))
    (1 $c -$s) (0 $c -$s)
    (0 $(awk "BEGIN{printf \"%.17g\", 0.5*$c}") $(awk "BEGIN{printf \"%.17g\", 0.5*$s}"))
    (1 $(awk "BEGIN{printf \"%.17g\", 0.5*$c}") $(awk "BEGIN{printf \"%.17g\", 0.5*$s}"))
    (1 $c $s) (0 $c $s)
);
blocks ( hex (0 1 2 3 4 5 6 7) (6 4 1) simpleGrading (1 1 1) );
boundary
(
    body   { type wall;  faces ((0 1 5 4)); }
    outer  { type patch; faces ((3 7 6 2) (0 4 7 3) (1 2 6 5)); }
    front  { type wedge; faces ((4 5 6 7)); }
    back   { type wedge; faces ((0 3 2 1)); }
);
EOW
    blockMesh > log.blockMesh 2>&1 || exit 1
    mkdir -p 0
    sed 's/symmetry { type symmetryPlane; }/front { type wedge; } back { type wedge; }/' \
        0.orig/pointDisplacement > 0/pointDisplacement
    foamDictionary -precision 17 -entry rbfQuaternionCoeffs/movingPatches/body/axis \
        -set "(1 0 0)" constant/dynamicMeshDict > /dev/null
    moveDynamicMesh > log.moveDynamicMesh 2>&1
)
if grep -q "axisymmetric (wedge) mesh: patches 'front' and 'back'" "$wedge/log.moveDynamicMesh" \
&& [ -d "$wedge/10" ] \
&& PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$wedge" <<'PYEOF'
import sys
from foamPoints import read_points, max_difference
s0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
s = read_points(sys.argv[1] + '/10/polyMesh/points')
d = max_difference(s0, s)
print('  wedge mesh, spin about its own axis: max point motion %.2e' % d)
assert d < 1e-12
PYEOF
then
    pass "wedge mesh: a spin about the wedge's axis moves no point"
else
    fail "wedge mesh with a spin about its axis (see $wedge/log.moveDynamicMesh)"
    grep -A4 "FATAL" "$wedge/log.moveDynamicMesh" | head -6
fi

finish
