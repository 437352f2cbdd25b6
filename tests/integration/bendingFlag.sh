#!/bin/bash
#------------------------------------------------------------------------------
# tutorials/bendingFlag on its coarse mesh, in fresh copies: the flag's
# prescribed bending, handed to the motion solver by OpenFOAM's
# timeVaryingMappedFixedValue condition from the boundary data that
# flagMotion.py writes (no compiled code), 8 steps (tip deflection 0.04):
#   - rbf (the tutorial's setting) and displacementLaplacian (-laplacian):
#     the run succeeds, checkMesh at step 8 finds no invalid cell, every
#     point of the flag is where flagMotion.py's formula puts it (to 1e-12
#     of the flag's length), the cylinder's, the walls', the inlet's and the
#     outlet's points have not moved;
#   - the formula itself against a slow, obviously right form: the tip
#     centre's displacement by a 200000-interval midpoint sum of the bent
#     centreline's direction, and the tip face kept straight, 0.02 long
#     and turned by the tip slope;
#   - a method name the library does not know: Allrun passes it on, and the
#     solver's own error names it and the methods there are;
#   - rigidMotionRbf and hybrid on the same mesh: the flag where the
#     formula puts it; their rotationReach acts on a body that bends (the
#     points differ from a run with rotationReach 0); on 2 processors the
#     points equal the serial run's to 1e-12 of the flag's length;
#     rigidMotionRbf's checkMesh clean.  (The
#     parallel run starts in processor0 with -case ..: OpenFOAM v1912's
#     timeVaryingMappedFixedValue point condition reads its data from
#     ../constant relative to the working directory.)
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

steps=8

rbf="$(freshCase bendingFlag bendingFlagRbf)"
lap="$(freshCase bendingFlag bendingFlagLaplacian)"

if (cd "$rbf" && ./Allrun -coarse -steps "$steps" > log.Allrun 2>&1)
then
    pass "Allrun -coarse -steps $steps (rbf)"
else
    fail "Allrun -coarse -steps $steps (see $rbf/log.Allrun)"
    tail -20 "$rbf/log.Allrun"
fi

# The Laplacian on the same mesh (the mesh made once)
if mkdir -p "$lap/constant" && cp -r "$rbf/constant/polyMesh" "$lap/constant/" \
    && cp "$rbf/log.checkMesh" "$lap/" \
    && (cd "$lap" && ./Allrun -noMesh -laplacian -steps "$steps" > log.Allrun 2>&1)
then
    pass "Allrun -noMesh -laplacian -steps $steps"
else
    fail "Allrun -laplacian (see $lap/log.Allrun)"
    tail -20 "$lap/log.Allrun"
fi

for c in "$rbf" "$lap"
do
    log="$c/log.checkMesh.latestTime"
    if grep -q "^Time = $steps\$" "$log" 2> /dev/null \
        && ! grep -qE '\*\*\*(Zero or negative cell volume|Error in face pyramids)' "$log"
    then
        pass "$(basename "$c"): checkMesh at step $steps: no invalid cell"
    else
        fail "$(basename "$c"): checkMesh at step $steps (see $log)"
    fi
done

# The flag where the formula puts it, the other patches fixed
for c in "$rbf" "$lap"
do
    if PYTHONPATH="$RBFQ_TOP/tests/integration:$c" /usr/bin/python3 - "$c" "$steps" <<'PYEOF'
import sys
from foamPoints import read_points, patch_points
import flagMotion

case, steps = sys.argv[1], int(sys.argv[2])
p0 = read_points(case + '/constant/polyMesh/points')
p = read_points(case + '/%d/polyMesh/points' % steps)

flag = patch_points(case, 'flag')
frame = flagMotion.Frame([p0[i] for i in flag])
bending = flagMotion.Bending(frame.length, steps * 0.005)
err = moved = 0
for i in flag:
    d = bending.displacement(*frame.coordinates(p0[i]))
    err = max(err, abs(p0[i][0] + d[0] - p[i][0]), abs(p0[i][1] + d[1] - p[i][1]),
              abs(p0[i][2] - p[i][2]))
    moved = max(moved, abs(p[i][1] - p0[i][1]))
print('  flag: %d points, largest rise %.6f, largest error %.2e'
      % (len(flag), moved, err))
ok = moved > 0.035 and err < 1e-12 * frame.length

for name in ('cylinder', 'walls', 'inlet', 'outlet'):
    points = patch_points(case, name)
    worst = max(abs(a - b) for i in points for a, b in zip(p0[i], p[i]))
    print('  %s: %d points, largest displacement %.2e' % (name, len(points), worst))
    ok = ok and worst < 1e-15
sys.exit(0 if ok else 1)
PYEOF
    then
        pass "$(basename "$c"): flag points on the formula, other patches fixed"
    else
        fail "$(basename "$c"): flag points or fixed patches"
    fi
done

# The formula against a slow form of it
if PYTHONPATH="$rbf" /usr/bin/python3 - <<'PYEOF'
import math
import flagMotion

L, delta = 0.35, 0.2
b = flagMotion.Bending(L, delta)
n = 200000
dx = dy = 0.0
for k in range(n):
    s = (k + 0.5) * L / n
    u = 3 * delta * s * (2 * L - s) / (2 * L**3)     # w'(s)
    phi = math.atan(u)
    dx += (math.cos(phi) - 1) * L / n
    dy += math.sin(phi) * L / n
tx, ty = b.displacement(L, 0.0)
err = max(abs(tx - dx), abs(ty - dy))
# the tip face: its corners 0.02 apart, along the normal of the tip slope
lo = b.displacement(L, -0.01)
hi = b.displacement(L, 0.01)
ex, ey = hi[0] - lo[0], 0.02 + hi[1] - lo[1]
phiTip = math.atan(1.5 * delta / L)
face = max(abs(math.hypot(ex, ey) - 0.02),
           abs(ex + 0.02 * math.sin(phiTip)), abs(ey - 0.02 * math.cos(phiTip)))
root = max(map(abs, b.displacement(0.0, 0.01) + b.displacement(-1e-9, -0.01)))
print('  tip (%.9f %.9f), midpoint sum differs by %.1e; tip face %.1e, root %.1e'
      % (tx, ty, err, face, root))
assert err < 1e-9 and face < 1e-15 and root == 0 and ty < delta
PYEOF
then
    pass "flagMotion.py's formula: the tip against a midpoint sum, the tip face rigid"
else
    fail "flagMotion.py's formula"
fi

# Any method name reaches the solver, which refuses an unknown one itself
bad="$(freshCase bendingFlag bendingFlagUnknownMethod)"
mkdir -p "$bad/constant" && cp -r "$rbf/constant/polyMesh" "$bad/constant/" \
    && cp "$rbf/log.checkMesh" "$bad/"
if (cd "$bad" && ./Allrun -noMesh -steps 1 -method noSuchMethod > log.Allrun 2>&1)
then
    fail "Allrun -method noSuchMethod succeeded"
elif grep -q noSuchMethod "$bad/log.moveDynamicMesh" 2> /dev/null \
    && grep -q rigidMotionRbf "$bad/log.moveDynamicMesh"
then
    pass "-method noSuchMethod: the solver's error names it and the valid methods"
else
    fail "-method noSuchMethod: no solver error naming it (see $bad/log.Allrun)"
fi

# rigidMotionRbf and hybrid: their rotationReach acts on a bending body;
# parallel.  flagCase name method [rotationReach]: a copy of the rbf
# case's mesh with this method, run to step $steps
flagCase()
{
    local dir
    dir="$(freshCase bendingFlag "$1")"
    mkdir -p "$dir/constant" && cp -r "$rbf/constant/polyMesh" "$dir/constant/" \
        && cp "$rbf/log.checkMesh" "$dir/" || return 1
    (
        cd "$dir" || exit 1
        foamDictionary -entry rbfQuaternionCoeffs/method -set "$2" \
            constant/dynamicMeshDict > /dev/null &&
        if [ -n "${3:-}" ]
        then
            foamDictionary -entry rbfQuaternionCoeffs/rotationReach -add "$3" \
                constant/dynamicMeshDict > /dev/null
        fi &&
        ./Allrun -noMesh -steps "$steps" > log.Allrun 2>&1
    ) || return 1
    echo "$dir"
}

# parallelCase serialDir name: the serial case run again on 2 processors
# (simple decomposition), from processor0 (see above); prints the dir
parallelCase()
{
    local par="$RBFQ_TEST_DIR/$2"
    rm -rf "$par" && cp -r "$1" "$par" && rm -rf "${par:?}/$steps"
    cat > "$par/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
DICT
    foamDictionary -entry endTime -set "$steps" "$par/system/controlDict" \
        > /dev/null 2>&1
    (cd "$par" && decomposePar > log.decomposePar 2>&1) \
        && (cd "$par/processor0" && mpirun -np 2 --oversubscribe \
            moveDynamicMesh -parallel -case .. > ../log.moveParallel 2>&1) \
        && (cd "$par" && reconstructPar -time "$steps" > log.reconstructPar 2>&1) \
        && echo "$par"
}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

for method in rigidMotionRbf hybrid
do
    if one="$(flagCase "bendingFlag-$method" "$method")" &&
        none="$(flagCase "bendingFlag-$method-noReach" "$method" 0)"
    then
        pass "$method with and without rotationReach: $steps steps"
    else
        fail "$method runs (see $RBFQ_TEST_DIR/bendingFlag-$method*/log.Allrun)"
        continue
    fi
    [ "$method" = rigidMotionRbf ] && rigid="$one"
    grep -q "method $method.*rotation reach" "$one/log.moveDynamicMesh" \
        2> /dev/null \
        && pass "$method set-up line names its rotation reach" \
        || fail "$method set-up line lacks the rotation reach"
    if par="$(parallelCase "$one" "bendingFlag-$method-parallel")"
    then
        pass "$method on 2 processors: $steps steps"
    else
        fail "$method on 2 processors (see" \
            "$RBFQ_TEST_DIR/bendingFlag-$method-parallel/log.moveParallel)"
        continue
    fi

    if PYTHONPATH="$RBFQ_TOP/tests/integration:$one" /usr/bin/python3 - \
        "$one" "$none" "$par" "$steps" "$method" <<'PYEOF'
import sys
from foamPoints import read_points, patch_points, max_difference
import flagMotion

one, none, par, steps, method = sys.argv[1:6]
steps = int(steps)
p0 = read_points(one + '/constant/polyMesh/points')
at = lambda c: read_points('%s/%d/polyMesh/points' % (c, steps))
p, q, r = at(one), at(none), at(par)
flag = patch_points(one, 'flag')
frame = flagMotion.Frame([p0[i] for i in flag])
bending = flagMotion.Bending(frame.length, steps * 0.005)
err = 0
for i in flag:
    d = bending.displacement(*frame.coordinates(p0[i]))
    err = max(err, abs(p0[i][0] + d[0] - p[i][0]), abs(p0[i][1] + d[1] - p[i][1]))
reach = max_difference(p, q)
parallel = max_difference(p, r)
print('  %s: flag error %.2e; rotationReach changes points by up to %.2e;'
      ' 2 processors against serial %.2e' % (method, err, reach, parallel))
sys.exit(0 if err < 1e-12*frame.length and reach > 1e-5
         and parallel < 1e-12*frame.length else 1)
PYEOF
    then
        pass "$method: flag on the formula, rotationReach acts, parallel = serial"
    else
        fail "$method: flag, rotationReach or parallel"
    fi
done
log="$rigid/log.checkMesh.latestTime"
grep -q "^Time = $steps\$" "$log" 2> /dev/null \
    && ! grep -qE '\*\*\*(Zero or negative cell volume|Error in face pyramids)' "$log" \
    && pass "rigidMotionRbf: checkMesh at step $steps: no invalid cell" \
    || fail "rigidMotionRbf: checkMesh at step $steps (see $log)"

finish
