#!/bin/bash
#------------------------------------------------------------------------------
# shapeRepair in 3D: the halfWing tutorial's coarse snapped mesh (19,416
# hexahedra and polyhedra), method rbf, pitched to 50 degrees, past its
# last valid step without the repair (47: a wrongly oriented face pyramid
# at 48, which checkMesh and the motion check find from OpenFOAM's own
# face and cell centres):
#   - without shapeRepair, checkMotion stop ends the run at 48 with the
#     invalid-mesh error;
#   - with shapeRepair { minQuality 0.2; layers 3; }, the run reaches 50,
#     the log reports the repair at 48 (applied), checkMesh at 50 says
#     "Mesh OK.";
#   - on 2 processors (the cut across the wing) the points at 50 are the
#     serial ones to the bit.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

T=50
repairDir="$RBFQ_TEST_DIR/halfWingShapeRepair"
rm -rf "$repairDir"
mkdir -p "$repairDir"
RBFQ_TEST_DIR="$repairDir"
base="$(freshCase halfWing halfWing)"

# The mesh (the tutorial's run to 1 degree, its time removed)
if (cd "$base" && ./Allrun -coarse -angle 1 > log.Allrun 2>&1 &&
    rm -rf 1 log.moveDynamicMesh log.checkMesh.latestTime)
then
    pass "halfWing coarse mesh"
else
    fail "halfWing -coarse (see $base/log.Allrun)"; finish
fi

# variant name repair(yes|no) -> prints dir
variant()
{
    local dir
    dir="$(copyCase "$base" "$1")" || return 1
    (
        cd "$dir" &&
        printf 'endTime %s;\nwriteInterval %s;\n' "$T" "$T" \
            > system/runSettings &&
        # ascii to the last bit, for the comparison
        foamDictionary system/controlDict -entry writeFormat -set ascii &&
        foamDictionary system/controlDict -entry writePrecision -set 17 &&
        foamDictionary constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/checkMotion -set stop &&
        if [ "$2" = yes ]
        then
            foamDictionary constant/dynamicMeshDict \
                -entry rbfQuaternionCoeffs/shapeRepair \
                -set '{ minQuality 0.2; layers 3; }'
        fi
    ) > /dev/null 2>&1 && echo "$dir"
}

none="$(variant noRepair no)" || { fail "noRepair set-up"; finish; }
repaired="$(variant repair yes)" || { fail "repair set-up"; finish; }
parallel="$(variant repairParallel yes)" || { fail "repairParallel set-up"; finish; }

stopsWithoutRepair "$none" 48 "$T" angle
reachesWithRepair "$repaired" "$T" angle 48

parallelWithRepair "$parallel" "$T" angle

PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
    "$repaired" "$parallel" "$T" <<'PYEOF' \
    && pass "2 processors give the serial points bitwise" \
    || fail "serial and parallel points differ"
import sys
from foamPoints import read_points
rep, par, t = sys.argv[1:4]
a = read_points('%s/%s/polyMesh/points' % (rep, t))
p = read_points('%s/%s/polyMesh/points' % (par, t))
d = max(max(abs(u - v) for u, v in zip(a[i], p[i])) for i in range(len(a)))
print('  %d points; serial vs 2 processors: largest difference %.1e' % (len(a), d))
sys.exit(0 if len(a) == len(p) and len(a) > 10000 and d == 0 else 1)
PYEOF

finish
