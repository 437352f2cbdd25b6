#!/bin/bash
#------------------------------------------------------------------------------
# The halfWing tutorial on its coarse snapped mesh (hexahedra and polyhedra,
# the wing 0.35 chords above a floor wall, a symmetryPlane through its
# root), pitched 10 degrees with method rbf:
#   - Allrun -coarse -angle 10 succeeds and checkMesh at 10 says "Mesh OK.";
#   - every wing point is its reference point turned by 10 degrees about
#     (0.25 0 0.35), axis (0 -1 0) (1e-9); the floor's and the far field's
#     points have not moved; every point of the symmetry plane is still in
#     it (|y| < 1e-12);
#   - on 2 processors (the cut across the wing) the serial points
#     (relative 1e-9).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

serial="$(freshCase halfWing halfWingSerial)"
parallel="$(freshCase halfWing halfWingParallel)"
for c in "$serial" "$parallel"
do
    foamDictionary "$c/system/controlDict" -entry writeFormat -set ascii \
        > /dev/null || fail "could not set writeFormat in $c"
done

for run in "$serial:" "$parallel:-parallel"
do
    dir="${run%%:*}"
    opt="${run#*:}"
    # shellcheck disable=SC2086
    if (cd "$dir" && ./Allrun -coarse -angle 10 $opt > log.Allrun 2>&1) \
    && grep -q "^Mesh OK\." "$dir/log.checkMesh.latestTime"
    then
        pass "Allrun -coarse -angle 10 $opt: Mesh OK at 10"
    else
        fail "Allrun -coarse -angle 10 $opt (see $dir/log.Allrun)"; tail -5 "$dir/log.Allrun"
    fi
done
grep -q "moving patches 1(wing), static patches 2(floor farField)" \
    "$serial/log.moveDynamicMesh" \
    && pass "the patterns select the wing, the floor and the far field" \
    || fail "the log does not list the wing, floor and far field"

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$serial" "$parallel" <<'PYEOF' \
    && pass "wing turned by 10 degrees (1e-9), floor and far field fixed, symmetry points in the plane, 2 processors equal serial (1e-9)" \
    || fail "point checks"
import math, sys
from foamPoints import read_points, patch_points, max_difference, max_norm
serial, parallel = sys.argv[1], sys.argv[2]
p0 = read_points(serial + '/constant/polyMesh/points')
p = read_points(serial + '/10/polyMesh/points')
a = math.radians(10)
ox, oz = 0.25, 0.35
def turned(x):
    # rotation by a about -y: x' = cos a x - sin a z, z' = sin a x + cos a z
    dx, dz = x[0] - ox, x[2] - oz
    return (ox + math.cos(a)*dx - math.sin(a)*dz, x[1],
            oz + math.sin(a)*dx + math.cos(a)*dz)
err = max(max(abs(u - v) for u, v in zip(p[i], turned(p0[i])))
          for i in patch_points(serial, 'wing'))
print('  wing: largest deviation from the rigid turn %.2e' % err)
assert err < 1e-9
for name in ('floor', 'farField'):
    moved = max(max(abs(u - v) for u, v in zip(p[i], p0[i]))
                for i in patch_points(serial, name))
    print('  %s: largest displacement %.2e' % (name, moved))
    assert moved == 0
sym = patch_points(serial, 'symmetry')
off = max(abs(p[i][1]) for i in sym)
moved = max(math.hypot(p[i][0] - p0[i][0], p[i][2] - p0[i][2]) for i in sym)
print('  symmetry plane: %d points, largest |y| %.2e, largest in-plane move %.3g'
      % (len(sym), off, moved))
assert off < 1e-12 and moved > 1e-3
q = read_points(parallel + '/10/polyMesh/points')
d = max_difference(p, q)/max_norm(p)
print('  2 processors: largest difference from serial %.2e (relative)' % d)
assert d < 1e-9
PYEOF

finish
