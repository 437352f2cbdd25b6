#!/bin/bash
#------------------------------------------------------------------------------
# The coupling contract (doc/couplingContract.md): a patch listed in
# movingPatches without a motion follows its condition in
# 0/pointDisplacement.  Case tests/integration/cases/couplingBox: a unit
# cube of 8^3 hexahedra whose top (lid) moves while its sides (walls) and
# bottom stay; the lid's edges are points of the walls too.
#   a. uniformFixedValue with a table (libfvMotionSolvers.so loaded; without
#      it the type is unknown): after each step the lid's points are the
#      reference points plus the table's value (1e-12 of the displacement),
#      time 4 gives time 1's points again (a displacement from points0, not
#      from the last step), the interior moves; 2 processors give the serial
#      points;
#   b. a codedFixedValue condition (OpenFOAM's dynamicCode; as root, which
#      OpenFOAM refuses coded code, the same code built from OpenFOAM's own
#      template by codedPointPatch.py): the lid turned rigidly, its points
#      the exact rotation (1e-12), the solver's log line at every step;
#   c. the same condition gives NaN at time 4: FatalError naming the patch
#      and the time, no time 4 written; again on 2 processors with infinite
#      values on one processor's copies of points the other processor has
#      too (values the merge of the processors' copies would drop);
#   d. the lid's edge points (also wall points) move with the lid whether
#      the lid comes before or after the walls in constant/polyMesh/boundary;
#      the walls' other points do not move.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

export PYTHONPATH="$RBFQ_TOP/tests/integration"

# makeCase name [lidLast] -> prints dir; the lid's patch first in the
# boundary (or last), the table condition in 0/pointDisplacement
makeCase()
{
    local dir="$RBFQ_TEST_DIR/$1"
    rm -rf "$dir"
    cp -r "$RBFQ_TOP/tests/integration/cases/couplingBox" "$dir"
    (
        cd "$dir" || exit 1
        if [ "${2:-}" = lidLast ]
        then
            # The lid's line moved to the end of the boundary list
            sed -i -e '/^    lid /{h;d}' -e '/^);$/{x;/./p;x}' system/blockMeshDict
        fi
        blockMesh > log.blockMesh 2>&1 &&
        mkdir -p 0 && cp 0.orig/pointDisplacement 0/
    ) || { fail "mesh generation in $dir"; return 1; }
    echo "$dir"
}

# moveReconstruct dir -> 2 processors (log.moveDynamicMesh.parallel), the
# last time reconstructed; the status is the run's, or reconstructPar's
# failure
moveReconstruct()
{
    moveParallel "$1" log.moveDynamicMesh.parallel
    local rc=$?
    (cd "$1" && reconstructPar -latestTime > log.reconstructPar 2>&1) || return 1
    return $rc
}

# keepSerial dir time... -> the serial run's times moved to dir/serial
keepSerial()
{
    local dir="$1" t
    shift
    mkdir -p "$dir/serial"
    for t in "$@"; do mv "$dir/$t" "$dir/serial/$t"; done
}

# sameAsSerial dir time: the reconstructed points of that time are the
# serial run's
sameAsSerial()
{
    /usr/bin/python3 - "$1" "$2" <<'PYEOF'
import sys
from foamPoints import read_points, max_difference
c, t = sys.argv[1:3]
dif = max_difference(read_points(c + '/serial/%s/polyMesh/points' % t),
                     read_points(c + '/%s/polyMesh/points' % t))
print('  serial against parallel, time %s: %.1e' % (t, dif))
sys.exit(0 if dif < 1e-12 else 1)
PYEOF
}

first="$(makeCase couplingTable)" || finish
last="$(makeCase couplingTableLidLast lidLast)" || finish
grep -A4 "^boundary" "$last/system/blockMeshDict" | tail -1 | grep -q "^    lid " \
    || fail "the lid is not the last patch in $last"

# a. The type is in libfvMotionSolvers.so
(
    cd "$first" &&
    cp constant/dynamicMeshDict dynamicMeshDict.withLib &&
    sed -i 's/ "libfvMotionSolvers.so"//' constant/dynamicMeshDict &&
    moveDynamicMesh > log.moveDynamicMesh.noLib 2>&1
    mv dynamicMeshDict.withLib constant/dynamicMeshDict
)
grep -q "Unknown patchField type uniformFixedValue" "$first/log.moveDynamicMesh.noLib" &&
    [ ! -d "$first/1" ] &&
    pass "without libfvMotionSolvers.so: uniformFixedValue unknown, nothing written" ||
    fail "uniformFixedValue without libfvMotionSolvers.so (see $first/log.moveDynamicMesh.noLib)"

for c in "$first" "$last"
do
    if (cd "$c" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -d "$c/4" ]
    then
        pass "table run $(basename "$c") to time 4"
    else
        fail "table run $(basename "$c")"; grep -A4 "FATAL" "$c/log.moveDynamicMesh" | head -6
    fi
done

/usr/bin/python3 - "$first" "$last" <<'PYEOF' && pass "a, d: lid points are reference + table value at times 1-4, edges move with the lid in either patch order, other wall points fixed, interior moved" || fail "table checks"
import sys
from foamPoints import read_points, patch_points, max_difference
first, last = sys.argv[1:3]
table = {1: (0.01, 0, 0.02), 2: (0.02, 0.01, 0.05), 3: (0.03, 0.02, 0.06),
         4: (0.01, 0, 0.02)}
x0 = read_points(first + '/constant/polyMesh/points')
lid = patch_points(first, 'lid')
walls = set(patch_points(first, 'walls'))
bottom = set(patch_points(first, 'bottom'))
edges = [i for i in lid if i in walls]
wallOnly = [i for i in walls | bottom if i not in set(lid)]
interior = [i for i in range(len(x0)) if i not in walls | bottom | set(lid)]
ok = len(lid) == 81 and len(edges) == 32
print('  lid points %d (%d on the walls too), other wall points %d, interior %d'
      % (len(lid), len(edges), len(wallOnly), len(interior)))
for case in (first, last):
    name = case.rsplit('/', 1)[-1]
    # The same mesh, the same point numbering (blockMesh numbers points by
    # block, not by patch)
    assert read_points(case + '/constant/polyMesh/points') == x0
    for t, d in sorted(table.items()):
        x = read_points(case + '/%d/polyMesh/points' % t)
        scale = max(abs(c) for c in d)
        errLid = max(abs(x[i][k] - (x0[i][k] + d[k]))
                     for i in lid for k in range(3))/scale
        errEdge = max(abs(x[i][k] - (x0[i][k] + d[k]))
                      for i in edges for k in range(3))/scale
        still = max(abs(x[i][k] - x0[i][k]) for i in wallOnly for k in range(3))
        moved = max(max(abs(x[i][k] - x0[i][k]) for k in range(3))
                    for i in interior)
        print('  %s time %d: lid error %.1e, edge error %.1e (of %.2f), wall'
              ' points moved %.1e, interior moved up to %.4f'
              % (name, t, errLid, errEdge, scale, still, moved))
        ok = ok and errLid < 1e-12 and errEdge < 1e-12 and still == 0 \
            and moved > 0.1*scale
    # Time 4 has time 1's displacement: the same points
    same = max_difference(read_points(case + '/1/polyMesh/points'),
                          read_points(case + '/4/polyMesh/points'))
    print('  %s: |points(4) - points(1)| = %.1e' % (name, same))
    ok = ok and same < 1e-12*0.02
# The order of the patches does not matter
dif = max_difference(read_points(first + '/3/polyMesh/points'),
                     read_points(last + '/3/polyMesh/points'))
print('  lid first against lid last, time 3: %.1e' % dif)
sys.exit(0 if ok and dif < 1e-12*0.06 else 1)
PYEOF

# a. Parallel: each processor's condition sets its own patch points
keepSerial "$first" 1 2 3 4
if moveReconstruct "$first" && [ -d "$first/4" ]
then
    sameAsSerial "$first" 4 && pass "a: 2 processors give the serial points" ||
        fail "parallel table run differs from serial"
else
    fail "parallel table run (see $first/log.moveDynamicMesh.parallel)"
fi

# b, c. The coded condition, compiled once, for the serial and parallel runs
coded="$(makeCase couplingCoded)" || finish
cp "$coded/0.orig/pointDisplacement.coded" "$coded/0/pointDisplacement"
if [ "$(id -u)" -eq 0 ]
then
    echo "  (root: OpenFOAM refuses codedFixedValue; the code is built from"
    echo "   OpenFOAM's template by codedPointPatch.py and loaded with libs)"
    (
        cd "$coded" || exit 1
        name="$(/usr/bin/python3 "$RBFQ_TOP/tests/integration/codedPointPatch.py" \
            0/pointDisplacement lid "$PWD")" &&
        (cd "dynamicCode/$name" && wmake libso > log.wmake 2>&1) &&
        foamDictionary 0/pointDisplacement -entry boundaryField/lid/type \
            -set "$name" > /dev/null &&
        foamDictionary system/controlDict -entry libs \
            -set "(\"$PWD/dynamicCode/platforms/$WM_OPTIONS/lib/lib$name.so\")" \
            > /dev/null
    ) || fail "building the coded condition (see $coded/dynamicCode)"
fi

(cd "$coded" && moveDynamicMesh > log.moveDynamicMesh 2>&1)
rc=$?
log="$coded/log.moveDynamicMesh"
[ "$rc" -ne 0 ] && [ -d "$coded/3" ] && [ ! -d "$coded/4" ] &&
    pass "c: the run stops at time 4 (status $rc), times 1-3 written, no time 4" ||
    fail "c: status $rc, time directories: $(cd "$coded" && ls -d [0-9]* | tr '\n' ' ')"
grep -q "FOAM FATAL ERROR" "$log" &&
    grep -q "at time 4 the displacement of moving patch 'lid' is not finite" "$log" &&
    pass "c: FatalError naming the patch and the time" ||
    { fail "c: no FatalError naming lid and time 4"; grep -A3 "FATAL" "$log" | head -5; }
[ "$(grep -c "^rbfQuaternion: step [123] time [123]: solve" "$log")" -eq 3 ] &&
    ! grep -q "^rbfQuaternion: step 4" "$log" &&
    pass "b: the solver's log line at steps 1-3, none at 4" ||
    fail "b: log lines (see $log)"

/usr/bin/python3 - "$coded" "$log" <<'PYEOF' && pass "b: the lid rigidly rotated by the coded condition, edges with it, interior moved" || fail "coded rotation checks"
import math, re, sys
from foamPoints import read_points, patch_points, rotated
c, log = sys.argv[1:3]
x0 = read_points(c + '/constant/polyMesh/points')
lid = patch_points(c, 'lid')
boundary = set(lid) | set(patch_points(c, 'walls')) | set(patch_points(c, 'bottom'))
ok = True
for t in (1, 2, 3):
    x = read_points(c + '/%d/polyMesh/points' % t)
    exp = {i: rotated(x0[i], (0, 0, 1), 2*t, (0.5, 0.5, 1)) for i in lid}
    scale = max(max(abs(exp[i][k] - x0[i][k]) for k in range(3)) for i in lid)
    err = max(abs(x[i][k] - exp[i][k]) for i in lid for k in range(3))/scale
    moved = max(max(abs(x[i][k] - x0[i][k]) for k in range(3))
                for i in range(len(x0)) if i not in boundary)
    # The log's largest boundary displacement: a corner, radius sqrt(1/2)
    logged = float(re.search(r'step %d time %d:.*max boundary displacement (\S+)'
                             % (t, t), open(log).read()).group(1))
    corner = 2*math.sqrt(0.5)*math.sin(math.radians(t))
    print('  time %d (%d degrees): lid error %.1e (of %.3f), interior moved up'
          ' to %.4f, logged max displacement %g (corner %.6f)'
          % (t, 2*t, err, scale, moved, logged, corner))
    ok = ok and err < 1e-12 and moved > 0.1*scale \
        and abs(logged - corner) < 1e-5*corner
sys.exit(0 if ok else 1)
PYEOF

# c. Parallel: infinite values on the last processor's copies of the points
# of x = 0.5 only (the other processor has them too, finite)
keepSerial "$coded" 1 2 3
moveReconstruct "$coded"
rc=$?
plog="$coded/log.moveDynamicMesh.parallel"
[ "$rc" -ne 0 ] && [ -d "$coded/processor1/3" ] &&
    [ ! -d "$coded/processor0/4" ] && [ ! -d "$coded/processor1/4" ] &&
    grep -q "at time 4 the displacement of moving patch 'lid' is not finite" "$plog" &&
    pass "c: 2 processors, infinite values on one processor's copies only: FatalError at time 4, no time 4" ||
    { fail "c: parallel NaN run (status $rc, see $plog)"; grep -B2 -A3 "FATAL\|sigFpe" "$plog" | head -8; }
sameAsSerial "$coded" 3 && pass "b: 2 processors give the serial points" ||
    fail "parallel coded run differs from serial"

finish
