#!/bin/bash
#------------------------------------------------------------------------------
# The four-element airfoil tutorials on their coarse mesh, in fresh copies:
#   - fourElementAirfoil -angle 30 (rigidMotionRbf): the run succeeds,
#     checkMesh at 30 degrees says "Mesh OK.", and every point of the four
#     elements is its reference point turned by 30 degrees about the origin
#     (to 1e-9);
#   - slatsAndFlaps (rigidMotionRbf, its rotations tapered near the main
#     element), the high-lift setting downwards (step 40): the
#     run succeeds, checkMesh at step 40 says "Mesh OK.", the main element's
#     points have not moved, the slat's and the flaps' are their reference
#     points turned about their hinges by their settings (to 1e-9);
#   - slatsAndFlaps -parallel (2 processors, the rotation taper active
#     across the processor boundary): the serial points at step 40
#     (relative 1e-9).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

# The two cases side by side, as in tutorials/: slatsAndFlaps runs
# ../fourElementAirfoil/airfoil.py
airfoilDir="$RBFQ_TEST_DIR/airfoilTutorials"
rm -rf "$airfoilDir"
mkdir -p "$airfoilDir"
RBFQ_TEST_DIR="$airfoilDir"
four="$(freshCase fourElementAirfoil fourElementAirfoil)"
slats="$(freshCase slatsAndFlaps slatsAndFlaps)"

# runAllrun dir what options...: the tutorial's Allrun, then its checkMesh
runAllrun()
{
    local dir="$1" what="$2"
    shift 2
    if (cd "$dir" && ./Allrun "$@" > log.Allrun 2>&1)
    then
        pass "$what: Allrun $*"
    else
        fail "$what: Allrun $* (see $dir/log.Allrun)"
        tail -20 "$dir/log.Allrun"
    fi
    grep -q "^Mesh OK\." "$dir/log.checkMesh.latestTime" 2> /dev/null \
        && pass "$what: checkMesh at the last time: Mesh OK." \
        || fail "$what: checkMesh at the last time"
}

runAllrun "$four" fourElementAirfoil -coarse -angle 30
grep -q "method rigidMotionRbf" "$four/log.moveDynamicMesh" \
    && pass "fourElementAirfoil: method rigidMotionRbf" \
    || fail "fourElementAirfoil: not method rigidMotionRbf"

runAllrun "$slats" slatsAndFlaps -coarse
grep -q "method rigidMotionRbf,.*rotation taper" "$slats/log.moveDynamicMesh" \
    && pass "slatsAndFlaps: method rigidMotionRbf, rotations tapered" \
    || fail "slatsAndFlaps: not method rigidMotionRbf with its rotation taper"

# "part hingeX hingeY omega" of slatsAndFlaps's parts, from its dictionary
hinges=""
for part in slat flap1 flap2
do
    entry="rbfQuaternionCoeffs/movingPatches/$part"
    origin="$(foamDictionary -precision 17 -entry "$entry/origin" -value \
        "$slats/constant/dynamicMeshDict" | tr -d '()')"
    omega="$(foamDictionary -precision 17 -entry "$entry/omega" -value \
        "$slats/constant/dynamicMeshDict")"
    # shellcheck disable=SC2086
    hinges="$hinges $part $(set -- $origin; echo "$1 $2") $omega"
done

# shellcheck disable=SC2086
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$four" "$slats" $hinges <<'PYEOF' && pass "the elements turned by 30 degrees; the main element fixed, slat and flaps turned about their hinges (1e-9)" || fail "point checks"
import math, sys
from foamPoints import read_points, patch_points
four, slats = sys.argv[1:3]
hinges = sys.argv[3:]
hinges = {hinges[k]: tuple(map(float, hinges[k + 1:k + 4]))
          for k in range(0, len(hinges), 4)}

def turn_error(x0, x, pts, o, angle):
    """Largest error of the points x against x0 turned about o (z axis)."""
    c, s = math.cos(angle), math.sin(angle)
    return max(max(abs(o[0] + (x0[i][0] - o[0])*c - (x0[i][1] - o[1])*s - x[i][0]),
                   abs(o[1] + (x0[i][0] - o[0])*s + (x0[i][1] - o[1])*c - x[i][1]),
                   abs(x0[i][2] - x[i][2])) for i in pts)
ok = True

# fourElementAirfoil: the four elements turned rigidly about z by 30 degrees
x0 = read_points(four + '/constant/polyMesh/points')
x = read_points(four + '/30/polyMesh/points')
for part in ('slat', 'main', 'flap1', 'flap2'):
    pts = patch_points(four, part)
    e = turn_error(x0, x, pts, (0, 0), math.radians(30))
    print('  fourElementAirfoil %-5s %4d points, max error against the'
          ' reference turned by 30 degrees %.2e' % (part, len(pts), e))
    ok &= len(pts) > 20 and e < 1e-9

# slatsAndFlaps at step 40 (time 40): the main element fixed, the others
# turned about their hinges by omega*40
x0 = read_points(slats + '/constant/polyMesh/points')
x = read_points(slats + '/40/polyMesh/points')
pts = patch_points(slats, 'main')
d = max(max(abs(u - v) for u, v in zip(x0[i], x[i])) for i in pts)
print('  slatsAndFlaps main %4d points, max displacement %.1e' % (len(pts), d))
ok &= len(pts) > 20 and d == 0
for part, (ox, oy, omega) in sorted(hinges.items()):
    pts = patch_points(slats, part)
    angle = 40*omega
    e = turn_error(x0, x, pts, (ox, oy), angle)
    print('  slatsAndFlaps %-5s %4d points, turned %6.2f degrees about'
          ' (%g %g): max error %.2e'
          % (part, len(pts), math.degrees(angle), ox, oy, e))
    ok &= len(pts) > 20 and abs(math.degrees(angle)) > 10 and e < 1e-9
sys.exit(0 if ok else 1)
PYEOF

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
slatsPar="$(freshCase slatsAndFlaps slatsAndFlapsParallel)"
runAllrun "$slatsPar" "slatsAndFlaps -parallel" -coarse -parallel
PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$slats" "$slatsPar" <<'PYEOF' && pass "slatsAndFlaps: 2 processors give the serial points at step 40 (relative 1e-9)" || fail "slatsAndFlaps: serial and parallel points differ"
import sys
from foamPoints import read_points
a = read_points(sys.argv[1] + '/40/polyMesh/points')
b = read_points(sys.argv[2] + '/40/polyMesh/points')
x0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
scale = max(max(abs(u - v) for u, v in zip(p, q)) for p, q in zip(a, x0))
e = max(max(abs(u - v) for u, v in zip(p, q)) for p, q in zip(a, b))
print('  slatsAndFlaps serial vs 2 processors: %d points, largest difference'
      ' %.2e of the largest displacement %.3f' % (len(a), e/scale, scale))
sys.exit(0 if len(a) == len(b) and scale > 0.05 and e <= 1e-9*scale else 1)
PYEOF

finish
