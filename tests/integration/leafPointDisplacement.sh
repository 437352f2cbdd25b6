#!/bin/bash
#------------------------------------------------------------------------------
# Patch motion from 0/pointDisplacement: the leaf's rotation given as a
# solidBodyMotionDisplacement condition (movingPatches (leaf);) must move the
# mesh as the same rotation given in dynamicMeshDict does (to the precision
# of OpenFOAM's own condition, see below).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

dict="$(freshCase sycamoreLeaf leafMotionDict)"
bc="$(freshCase sycamoreLeaf leafMotionBC)"

(
    cd "$bc" || exit 1
    foamDictionary 0.orig/pointDisplacement -entry boundaryField/leaf -set \
        "{ type solidBodyMotionDisplacement; solidBodyMotionFunction rotatingMotion; origin (0 0 0); axis (0 0 1); omega 0.017453292519943295; value uniform (0 0 0); }" \
        >/dev/null &&
    foamDictionary constant/dynamicMeshDict \
        -entry rbfQuaternionCoeffs/movingPatches -set "(leaf)" >/dev/null
) || fail "could not edit the case"

for c in "$dict" "$bc"
do
    if (cd "$c" && ./Allrun -coarse -angle 8 > log.Allrun 2>&1)
    then
        pass "run $(basename "$c")"
    else
        fail "run $(basename "$c") (see $c/log.Allrun)"; tail -20 "$c/log.Allrun"
    fi
done

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$dict" "$bc" <<'PYEOF' && pass "same mesh from either source of motion" || fail "meshes differ"
import re, sys
from foamPoints import read_points, max_difference, max_norm
a = read_points(sys.argv[1] + '/8/polyMesh/points')
b = read_points(sys.argv[2] + '/8/polyMesh/points')
a0 = read_points(sys.argv[1] + '/constant/polyMesh/points')
err = max_difference(a, b)
moved = max_difference(a0, a)
print('  max difference %.3e, max displacement %.3f' % (err, moved))
# OpenFOAM's solidBodyMotionDisplacement places the leaf points within ~1e-8
# of the exact rotation (the dictionary path: ~1e-16), so the two agree to
# that, amplified a little by the interpolation
assert moved > 0.05 and err < 1e-5 * moved
PYEOF

finish
