#!/bin/bash
#------------------------------------------------------------------------------
# A dictionary that holds only movingPatches, and no 0/pointDisplacement
# (issue 19, item 4), on the coarse sycamore-leaf mesh (the leaf turns 1
# degree a step, 3 steps):
#   - it runs; the log prints the defaults chosen: kernel WendlandC2,
#     supportRadius the largest distance from a static boundary point to the
#     moving patches, in the plane, and the hybrid's weightShapeParameter 2
#     over the moving patches' extent (not logged for rbf or a Wendland
#     weight, which do not use it); both equal the same quantities
#     computed here from the mesh points (python, by brute force);
#   - pointDisplacement is written with every time: fixedValue on leaf and
#     outer, empty on frontAndBack; checkMesh is clean at the end;
#   - 2 processors give the serial points (relative 1e-9) and the same
#     radius (a pointDisplacement file on one processor only is a
#     FatalError); a restart from time 2 (it reads the written pointDisplacement)
#     gives the uninterrupted run's points and radius;
#   - without static patches (outer made a symmetry patch) the radius falls
#     back to the largest distance from any mesh point to the leaf, and
#     pointDisplacement takes the symmetry type there;
#   - bad input, each a FatalIOError with no time directory written: a moving
#     patch with {} (its motion from pointDisplacement) and no file, naming
#     the patch and the file; supportRadius 0 and -1; and an ill-conditioned
#     system (maxConditionNumber 10) with the default radius: the error says
#     the radius was the default and names the remedies.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

base="$(leafMeshCase minimalBase 3)" || { fail "leaf mesh"; finish; }

# A case from the leaf mesh with this rbfQuaternionCoeffs body, no
# 0/pointDisplacement, 3 steps written every step: minimalCase name body
minimalCase()
{
    local dir="$RBFQ_TEST_DIR/$1"
    rm -rf "$dir"
    mkdir -p "$dir/0"
    cp -r "$base/constant" "$base/system" "$dir"
    rm -rf "$dir/constant/polyMesh/points0"
    cat > "$dir/constant/dynamicMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh      dynamicMotionSolverFvMesh;
motionSolverLibs   ("librbfQuaternion.so");
motionSolver       rbfQuaternion;
rbfQuaternionCoeffs
{
$2
}
EOF
    foamDictionary "$dir/system/controlDict" -entry endTime -set 3 > /dev/null
    foamDictionary "$dir/system/controlDict" -entry writeInterval -set 1 > /dev/null
    echo "$dir"
}

turning='movingPatches
    {
        leaf
        {
            solidBodyMotionFunction rotatingMotion;
            origin (0 0 0);
            axis (0 0 1);
            omega 0.017453292519943295;
        }
    }'

serial="$(minimalCase minimalSerial "$turning")"
if (cd "$serial" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
&& grep -q "rbfQuaternion: step 3 " "$serial/log.moveDynamicMesh"
then
    pass "movingPatches only, no 0/pointDisplacement: 3 steps"
else
    fail "the minimal dictionary's run (see $serial/log.moveDynamicMesh)"
    tail -20 "$serial/log.moveDynamicMesh"
fi
grep "rbfQuaternion: kernel\|pointDisplacement built" "$serial/log.moveDynamicMesh" | sed 's/^/  | /'
(cd "$serial" && checkMesh -latestTime 2>&1 | grep -q "Mesh OK.") \
    && pass "checkMesh clean at 3 degrees" || fail "checkMesh at 3 degrees"

# The defaults in the log against the geometry, and the written field
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" <<'PYEOF' && pass "defaults equal the geometry (radius, weight); pointDisplacement written with the expected types" || fail "defaults or written pointDisplacement"
import math, os, re, sys
from foamPoints import read_points, patch_points
case = sys.argv[1]
log = open(case + '/log.moveDynamicMesh').read()
m = re.search(r'rbfQuaternion: kernel WendlandC2 \(default\), supportRadius ([0-9.eE+-]+) '
              r'\(default: the largest distance from a static boundary point to the moving '
              r'patches, in the plane\), weightShapeParameter ([0-9.eE+-]+) \(default: 2 over '
              r"the moving patches' extent ([0-9.eE+-]+)\)", log)
assert m, 'no log line of the defaults'
rs, eps = float(m.group(1)), float(m.group(2))
pts = read_points(case + '/constant/polyMesh/points')
plane = lambda i: (pts[i][0], pts[i][1])
leaf = sorted({plane(i) for i in patch_points(case, 'leaf')})
outer = sorted({plane(i) for i in patch_points(case, 'outer')})
dms = max(min(math.hypot(a[0] - b[0], a[1] - b[1]) for b in leaf) for a in outer)
xs, ys = [p[0] for p in leaf], [p[1] for p in leaf]
lb = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
print('  supportRadius %.6g (log) against %.9g (mesh); weightShapeParameter %.6g against 2/%.6g'
      % (rs, dms, eps, lb))
assert abs(rs - dms) <= 1e-5*dms, 'supportRadius is not the largest static-to-moving distance'
assert abs(eps*lb - 2) <= 1e-5, 'weightShapeParameter is not 2 over the extent'
assert 10 < rs < 12, 'the leaf in its circle of radius 12'
# pointDisplacement written with every time, with the expected types
for t in ('1', '2', '3'):
    txt = open(case + '/' + t + '/pointDisplacement').read()
    types = dict(re.findall(r'\n\s*(\w+)\s*\{\s*type\s+(\w+);', txt))
    assert types == {'leaf': 'fixedValue', 'outer': 'fixedValue', 'frontAndBack': 'empty'}, (t, types)
assert not os.path.exists(case + '/0/pointDisplacement'), 'the start time was written to'
PYEOF

# 2 processors
parallel="$(minimalCase minimalParallel "$turning")"
if (cd "$parallel" && decomposePar > log.decomposePar 2>&1) \
&& moveParallel "$parallel" log.moveDynamicMesh \
&& (cd "$parallel" && reconstructPar > log.reconstructPar 2>&1) \
&& [ -f "$parallel/processor1/3/pointDisplacement" ] \
&& [ -f "$parallel/3/pointDisplacement" ]
then
    pass "2 processors: run, pointDisplacement written and reconstructed"
else
    fail "parallel run (see $parallel/log.*)"; tail -20 "$parallel/log.moveDynamicMesh"
fi

# pointDisplacement on one processor only: a FatalError, nothing written
partial="$(minimalCase minimalPartial "$turning")"
if (cd "$partial" && decomposePar > log.decomposePar 2>&1) \
&& mkdir -p "$partial/processor0/0" \
&& cp "$parallel/processor0/1/pointDisplacement" "$partial/processor0/0/" \
&& ! moveParallel "$partial" log.moveDynamicMesh \
&& grep -q "pointDisplacement\" is missing on this processor but present on others" "$partial/log.moveDynamicMesh" \
&& ! ls -d "$partial"/processor*/[1-9]* > /dev/null 2>&1
then
    pass "pointDisplacement on one processor only: FatalError, no time directory"
else
    fail "pointDisplacement on one processor only (see $partial/log.moveDynamicMesh)"
    grep -A4 "FOAM FATAL" "$partial/log.moveDynamicMesh" | head -8
fi

# Restart from time 2, which has the written pointDisplacement
restart="$RBFQ_TEST_DIR/minimalRestart"
rm -rf "$restart"
cp -r "$serial" "$restart"
rm -rf "$restart/3"
foamDictionary "$restart/system/controlDict" -entry startFrom -set latestTime > /dev/null
(cd "$restart" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
&& [ -d "$restart/3" ] \
    && pass "restart from time 2" || { fail "restart (see $restart/log.moveDynamicMesh)"; tail -20 "$restart/log.moveDynamicMesh"; }

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" "$parallel" "$restart" <<'PYEOF' && pass "parallel and restart give the serial points (rel 1e-9) and radius" || fail "parallel or restart against serial"
import re, sys
from foamPoints import read_points, max_difference, max_norm
s = read_points(sys.argv[1] + '/3/polyMesh/points')
def radius(case):
    m = re.search(r'supportRadius ([0-9.eE+-]+) \(default', open(case + '/log.moveDynamicMesh').read())
    return m.group(1)
for case in sys.argv[2:]:
    p = read_points(case + '/3/polyMesh/points')
    err = max_difference(s, p)/max_norm(s)
    print('  %s: max |difference| / scale %.3e, radius %s (serial %s)'
          % (case.split('/')[-1], err, radius(case), radius(sys.argv[1])))
    assert err < 1e-9
    assert radius(case) == radius(sys.argv[1])
assert max_difference(read_points(sys.argv[1] + '/constant/polyMesh/points'), s) > 0.05
PYEOF

# No static patch: outer made a symmetry patch; the radius falls back to the
# largest distance from a mesh point to the leaf
noStatic="$(minimalCase minimalNoStatic "$turning")"
foamDictionary "$noStatic/system/controlDict" -entry endTime -set 1 > /dev/null
sed -i '/^ *outer *$/,/}/s/type .*;/type symmetry;/' "$noStatic/constant/polyMesh/boundary"
(cd "$noStatic" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
grep "rbfQuaternion: kernel" "$noStatic/log.moveDynamicMesh" | sed 's/^/  | /'
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$noStatic" <<'PYEOF' && pass "no static patch: radius from the farthest mesh point; symmetry type in pointDisplacement" || { fail "no static patch (see $noStatic/log.moveDynamicMesh)"; tail -20 "$noStatic/log.moveDynamicMesh"; }
import math, re, sys
from foamPoints import read_points, patch_points
case = sys.argv[1]
log = open(case + '/log.moveDynamicMesh').read()
m = re.search(r'supportRadius ([0-9.eE+-]+) \(default: the largest distance from a mesh point '
              r'\(there are no static patches\) to the moving patches, in the plane\)', log)
assert m, 'no fallback radius in the log'
rs = float(m.group(1))
pts = read_points(case + '/constant/polyMesh/points')
leafIds = set(patch_points(case, 'leaf'))
leaf = sorted({(pts[i][0], pts[i][1]) for i in leafIds})
others = sorted({(p[0], p[1]) for i, p in enumerate(pts) if i not in leafIds})
d = max(min(math.hypot(a[0] - b[0], a[1] - b[1]) for b in leaf) for a in others)
print('  fallback supportRadius %.6g (log) against %.9g (mesh)' % (rs, d))
assert abs(rs - d) <= 1e-5*d
txt = open(case + '/1/pointDisplacement').read()
types = dict(re.findall(r'\n\s*(\w+)\s*\{\s*type\s+(\w+);', txt))
assert types == {'leaf': 'fixedValue', 'outer': 'symmetry', 'frontAndBack': 'empty'}, types
PYEOF

# The weight's default is logged only where it is used: not for rbf, nor
# for a Wendland weight (scaled by the largest wall distance)
for extra in "method rbf;" "weight WendlandC0;"
do
    name="minimalNoWeight$(echo "$extra" | tr -dc 'A-Za-z0-9')"
    dir="$(minimalCase "$name" "$turning
    $extra")"
    foamDictionary "$dir/system/controlDict" -entry endTime -set 1 > /dev/null
    if (cd "$dir" && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
    && grep -q "rbfQuaternion: kernel WendlandC2 (default), supportRadius 11.20" "$dir/log.moveDynamicMesh" \
    && ! grep -q "weightShapeParameter" "$dir/log.moveDynamicMesh"
    then
        pass "$extra: defaults logged without a weightShapeParameter"
    else
        fail "$extra: the defaults' log line (see $dir/log.moveDynamicMesh)"
        grep "rbfQuaternion: kernel" "$dir/log.moveDynamicMesh"
    fi
done

# Bad input: a FatalIOError, no time directory
badCase()
{
    local name="$1" body="$2" pattern="$3" dir
    dir="$(minimalCase "$name" "$body")"
    if (cd "$dir" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    then
        fail "$name: no error"
    elif grep -q "FOAM FATAL IO ERROR" "$dir/log.moveDynamicMesh" \
      && grep -q -- "$pattern" "$dir/log.moveDynamicMesh" \
      && ! ls -d "$dir"/[1-9]* > /dev/null 2>&1
    then
        pass "$name: FatalIOError ($pattern), no time directory"
    else
        fail "$name: not the expected error (see $dir/log.moveDynamicMesh)"
        grep -A6 "FOAM FATAL" "$dir/log.moveDynamicMesh" | head -12
    fi
}
badCase minimalBraces "movingPatches { leaf {} }" \
    "moving patch 'leaf' takes its motion from pointDisplacement .* no file .*0/pointDisplacement"
badCase minimalList "movingPatches (leaf);" \
    "moving patch 'leaf' takes its motion from pointDisplacement"
badCase minimalRadius0 "$turning
    supportRadius 0;" "supportRadius"
badCase minimalRadiusNegative "$turning
    supportRadius -1;" "supportRadius"

# An ill-conditioned system with the default radius: the error says so and
# names the remedies
illCase="$(minimalCase minimalIllConditioned "$turning
    reduction off;
    maxConditionNumber 10;")"
if (cd "$illCase" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
then
    fail "maxConditionNumber 10: no error"
elif grep -q "FOAM FATAL ERROR" "$illCase/log.moveDynamicMesh" \
  && grep -q "supportRadius was not given: it is the default 11.20" "$illCase/log.moveDynamicMesh" \
  && grep -q "raise maxConditionNumber.*reduction on" "$illCase/log.moveDynamicMesh" \
  && ! ls -d "$illCase"/[1-9]* > /dev/null 2>&1
then
    pass "ill-conditioned with the default radius: the error names it and the remedies"
else
    fail "ill-conditioned error (see $illCase/log.moveDynamicMesh)"
    grep -A8 "FOAM FATAL" "$illCase/log.moveDynamicMesh" | head -12
fi

finish
