#!/bin/bash
#------------------------------------------------------------------------------
# Sliding (slip) walls: a square body in a channel (blockMesh,
# tests/integration/cases/slipChannel) moves 0.6 along it and 0.2 towards
# the top wall in 10 steps; top and bottom have slip in pointDisplacement.
#   - planar walls (2D): their points stay on their planes to round-off
#     (max distance reported, below 1e-12) and do slide, those also on the
#     static inlet and outlet do not move; checkMesh OK, as
#     with fixed walls; fixedNormalSlip (n normal to the wall) gives the
#     slip result; 2 processors give the serial points; a restart from
#     time 5 gives the uninterrupted run's points;
#   - a curved top wall (a circular arc, 2D, and a cylinder's part in 3D
#     between symmetryPlane front and back): its points stay on the
#     reference patch's faces (distance below 1e-10 of the channel height;
#     also reported: the distance from the true arc, below the chord's
#     sag), the 3D wall's points on the symmetry planes stay on both;
#     checkMesh OK; 2 processors equal serial;
#   - a fixedNormalSlip with a zero n, and a translational cyclic pair, are
#     refused with errors naming the patch (and its type and the
#     alternatives, or the file), and no time is written.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# makeCase name shape dims [cyclic] -> prints dir
makeCase()
{
    local dir="$RBFQ_TEST_DIR/slip_$1"
    rm -rf "$dir"
    cp -r "$RBFQ_TOP/tests/integration/cases/slipChannel" "$dir"
    (
        cd "$dir" || exit 1
        python3 makeBlockMesh.py "$2" "$3" "${4:-}" &&
        blockMesh > log.blockMesh 2>&1 &&
        cp -r 0.orig 0 &&
        if [ "$3" = 3D ]
        then
            sed -i 's/frontAndBack { type empty; }/front { type symmetryPlane; } back { type symmetryPlane; }/' \
                0/pointDisplacement
        fi &&
        if [ "${4:-}" = cyclic ]
        then
            sed -i 's/\(inlet\|outlet\) *{ type fixedValue; value uniform (0 0 0); }/\1 { type cyclic; }/' \
                0/pointDisplacement &&
            foamDictionary -entry rbfQuaternionCoeffs/staticPatches -remove \
                constant/dynamicMeshDict > /dev/null
        fi
    ) || { echo "  FAIL: mesh generation in $dir" 1>&2; return 1; }
    echo "$dir"
}

# checkWalls dir shape time: wall points on their surfaces
checkWalls()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$@" <<'PYEOF'
import math, re, sys
from foamPoints import read_points, patch_points
case, shape, time = sys.argv[1:4]
x0 = read_points(case + '/constant/polyMesh/points')
x = read_points(case + '/' + time + '/polyMesh/points')
bottom = patch_points(case, 'bottom')
top = patch_points(case, 'top')
held = set(patch_points(case, 'inlet')) | set(patch_points(case, 'outlet'))
slide = max(math.dist(x[i], x0[i]) for i in bottom + top if i not in held)
# Wall points also on the (static) inlet and outlet follow them
corners = [i for i in bottom + top if i in held]
heldMove = max(math.dist(x[i], x0[i]) for i in corners)
print('  %d wall points on the inlet or outlet: moved %.2e' % (len(corners), heldMove))
assert len(corners) >= 4 and heldMove == 0
dBottom = max(abs(x[i][1] + 1) for i in bottom)
if shape == 'planar':
    dTop = max(abs(x[i][1] - 1) for i in top)
    print('  planar walls: max distance of bottom points from y = -1 %.2e,'
          ' of top points from y = 1 %.2e; largest slide %.3f'
          % (dBottom, dTop, slide))
    assert dBottom < 1e-12 and dTop < 1e-12 and slide > 0.05
    sys.exit(0)

# Curved: the distance from the reference top patch's faces, each split in
# triangles about its vertex average (brute force)
mesh = case + '/constant/polyMesh/'
b = open(mesh + 'boundary').read()
m = re.search(r'\btop\s*\{([^}]*)\}', b)
n = int(re.search(r'nFaces\s+(\d+)', m.group(1)).group(1))
s = int(re.search(r'startFace\s+(\d+)', m.group(1)).group(1))
f = open(mesh + 'faces').read()
f = f[re.search(r'\n(\d+)\s*\n\(', f).end():]
faces = [[int(i) for i in face.split()]
         for face in re.findall(r'\d+\(([\d ]+)\)', f)[s:s + n]]
sub = lambda a, b: [a[k] - b[k] for k in range(3)]
dot = lambda a, b: sum(a[k]*b[k] for k in range(3))
def closest(p, a, b, c):
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0: return a
    bp = sub(p, b); d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3: return b
    vc = d1*d4 - d3*d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        v = d1/(d1 - d3); return [a[k] + v*ab[k] for k in range(3)]
    cp = sub(p, c); d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6: return c
    vb = d5*d2 - d1*d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        w = d2/(d2 - d6); return [a[k] + w*ac[k] for k in range(3)]
    va = d3*d6 - d5*d4
    if va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        w = (d4 - d3)/((d4 - d3) + (d5 - d6))
        return [b[k] + w*(c[k] - b[k]) for k in range(3)]
    den = va + vb + vc; v, w = vb/den, vc/den
    return [a[k] + v*ab[k] + w*ac[k] for k in range(3)]
tris = []
for face in faces:
    c = [sum(x0[i][k] for i in face)/len(face) for k in range(3)]
    for j in range(len(face)):
        tris.append((x0[face[j]], x0[face[(j + 1) % len(face)]], c))
def dist(p):
    return min(math.dist(p, closest(p, *t)) for t in tris)
dFaces = max(dist(x[i]) for i in top)
cy = (1.69 - 10.0)/0.6
R = 1.3 - cy
dArc = max(abs(math.hypot(x[i][0], x[i][1] - cy) - R) for i in top)
sag = 1.1*R*(1 - math.cos(0.5*(2.75/24)/R))
zs = sorted({p[2] for p in x0})
zLo, zHi = zs[0], zs[-1]
onSym = [i for i in top if abs(x0[i][2] - zLo) < 1e-12 or abs(x0[i][2] - zHi) < 1e-12]
dSym = max(min(abs(x[i][2] - zLo), abs(x[i][2] - zHi)) for i in onSym)
print('  curved top wall: max distance of its points from the reference faces'
      ' %.2e (of the channel height 2), from the true arc %.2e (chord sag'
      ' %.2e); of the bottom points from y = -1 %.2e; on the end planes %.2e'
      ' (%d points); largest slide %.3f'
      % (dFaces, dArc, sag, dBottom, dSym, len(onSym), slide))
assert dFaces < 2e-10 and dArc < sag + 1e-12 and dBottom < 1e-12
assert dSym < 1e-12 and slide > 0.05
PYEOF
}

# sameAs dirA dirB time tolerance label
sameAs()
{
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$@" <<'PYEOF'
import sys
from foamPoints import read_points, max_difference, max_norm
a = read_points(sys.argv[1] + '/' + sys.argv[3] + '/polyMesh/points')
b = read_points(sys.argv[2] + '/' + sys.argv[3] + '/polyMesh/points')
d = max_difference(a, b)/max_norm(a)
print('  max |%s| / scale = %.2e' % (sys.argv[5], d))
assert d < float(sys.argv[4])
PYEOF
}

# run dir label: moveDynamicMesh and checkMesh -latestTime
run()
{
    if (cd "$1" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    then
        pass "$2: run"
    else
        fail "$2: run"; grep -A8 "FATAL" "$1/log.moveDynamicMesh" | head -10
        return 1
    fi
    (cd "$1" && checkMesh -latestTime > log.checkMesh 2>&1)
    grep -q "Mesh OK." "$1/log.checkMesh" \
        && pass "$2: checkMesh OK ($(grep "non-orthogonality Max" "$1/log.checkMesh" | awk '{print "max non-orthogonality", $4}'))" \
        || fail "$2: checkMesh"
}

# runParallel dir label
runParallel()
{
    if moveParallel "$1" log.moveDynamicMesh &&
       (cd "$1" && reconstructPar -latestTime > log.reconstructPar 2>&1)
    then
        pass "$2: parallel run"
    else
        fail "$2: parallel run"; grep -A8 "FATAL" "$1/log.moveDynamicMesh" | head -10
        return 1
    fi
}

# Planar walls, 2D
planar="$(makeCase planar planar 2D)" && run "$planar" "planar slip" && {
    grep -q "sliding points: .* on bottom (slip, planar), .* on top (slip, planar)" \
        "$planar/log.moveDynamicMesh" \
        && pass "set-up logs the sliding points per patch" \
        || fail "no sliding points logged"
    checkWalls "$planar" planar 10 && pass "planar: wall points on their planes" \
        || fail "planar: wall points"
}

fixed="$(makeCase fixed planar 2D)" && {
    sed -i 's/\(top\|bottom\) *{ type slip; }/\1 { type fixedValue; value uniform (0 0 0); }/' \
        "$fixed/0/pointDisplacement"
    run "$fixed" "fixed walls (for comparison)"
}

normalSlip="$(makeCase normalSlip planar 2D)" && {
    sed -i 's/bottom *{ type slip; }/bottom { type fixedNormalSlip; n (0 -1 0); }/' \
        "$normalSlip/0/pointDisplacement"
    run "$normalSlip" "fixedNormalSlip bottom" &&
    sameAs "$planar" "$normalSlip" 10 1e-13 "slip - fixedNormalSlip" \
        && pass "fixedNormalSlip normal to the wall gives the slip result" \
        || fail "fixedNormalSlip differs from slip"
}

# A kernel whose system needs the polynomial (thinPlateSpline): the
# correction of the normal motion takes it too (it was refused before)
tps="$(makeCase tps planar 2D)" && {
    d="$tps/constant/dynamicMeshDict"
    foamDictionary "$d" -entry rbfQuaternionCoeffs/kernel -set thinPlateSpline > /dev/null &&
    foamDictionary "$d" -entry rbfQuaternionCoeffs/supportRadius -remove > /dev/null 2>&1
    run "$tps" "planar slip, thinPlateSpline" &&
    checkWalls "$tps" planar 10 && pass "thinPlateSpline: wall points on their planes" \
        || fail "thinPlateSpline: wall points"
}

planarPar="$(makeCase planarPar planar 2D)" && runParallel "$planarPar" "planar" &&
    sameAs "$planar" "$planarPar" 10 1e-9 "serial - parallel" \
        && pass "planar: 2 processors equal serial" \
        || fail "planar: parallel points"

# 3 processors in a row (simple 3 1 1): the middle one has two processor
# patches, the others one; and patches only some processors hold
planar3="$(makeCase planar3 planar 2D)" && {
    foamDictionary "$planar3/system/decomposeParDict" -entry numberOfSubdomains -set 3 > /dev/null &&
    foamDictionary "$planar3/system/decomposeParDict" -entry method -set simple > /dev/null &&
    foamDictionary "$planar3/system/decomposeParDict" -entry simpleCoeffs \
        -set "{ n (3 1 1); delta 0.001; }" > /dev/null &&
    runParallel "$planar3" "planar, 3 processors" &&
    sameAs "$planar" "$planar3" 10 1e-9 "serial - 3 processors" \
        && pass "planar: 3 processors equal serial" \
        || fail "planar: 3 processors points"
}

restart="$(makeCase restart planar 2D)" && (
    cd "$restart" &&
    foamDictionary -entry endTime -set 5 system/controlDict > /dev/null &&
    moveDynamicMesh > log.first 2>&1 &&
    foamDictionary -entry endTime -set 10 system/controlDict > /dev/null &&
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null &&
    moveDynamicMesh > log.restart 2>&1
) && sameAs "$planar" "$restart" 10 1e-12 "uninterrupted - restarted" \
    && pass "restart from time 5 gives the uninterrupted run" \
    || fail "restart"

# Curved top wall: 2D arc, 3D cylinder part between symmetry planes
for dims in 2D 3D
do
    curved="$(makeCase "curved$dims" curved "$dims")" || { fail "curved $dims: mesh"; continue; }
    run "$curved" "curved $dims" || continue
    grep -q "on top (slip, curved)" "$curved/log.moveDynamicMesh" \
        && pass "curved $dims: top wall found curved" \
        || fail "curved $dims: top wall not logged as curved"
    checkWalls "$curved" curved 10 && pass "curved $dims: wall points on the surface" \
        || fail "curved $dims: wall points"
done
curvedPar="$(makeCase curvedPar curved 3D)" && runParallel "$curvedPar" "curved 3D" &&
    sameAs "$RBFQ_TEST_DIR/slip_curved3D" "$curvedPar" 10 1e-9 "serial - parallel" \
        && pass "curved 3D: 2 processors equal serial" \
        || fail "curved 3D: parallel points"

# A fixedNormalSlip with a zero n is refused, naming the patch and file
zeroN="$(makeCase zeroN planar 2D)" && {
    sed -i 's/bottom *{ type slip; }/bottom { type fixedNormalSlip; n (0 0 0); }/' \
        "$zeroN/0/pointDisplacement"
    (cd "$zeroN" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    if grep -q "patch 'bottom': the fixedNormalSlip condition's n is zero" \
        "$zeroN/log.moveDynamicMesh" \
    && grep -q "0/pointDisplacement/boundaryField/bottom" "$zeroN/log.moveDynamicMesh" \
    && [ ! -d "$zeroN/1" ]
    then
        pass "fixedNormalSlip with n zero refused, naming the patch and file"
    else
        fail "fixedNormalSlip with n zero (see $zeroN/log.moveDynamicMesh)"
        grep -A6 "FATAL" "$zeroN/log.moveDynamicMesh" | head -8
    fi
}

# A cyclic pair is refused clearly, nothing written
cyclic="$(makeCase cyclic planar 2D cyclic)" && {
    (cd "$cyclic" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
    if grep -q "patch 'inlet' is of coupled type cyclic" "$cyclic/log.moveDynamicMesh" \
    && grep -q "slip" "$cyclic/log.moveDynamicMesh" \
    && [ ! -d "$cyclic/1" ] && [ ! -d "$cyclic/5" ]
    then
        pass "cyclic pair refused, naming the patch and type; nothing written"
    else
        fail "cyclic pair not refused clearly (see $cyclic/log.moveDynamicMesh)"
        grep -A6 "FATAL" "$cyclic/log.moveDynamicMesh" | head -8
    fi
}

finish
