#!/bin/bash
#------------------------------------------------------------------------------
# The meshQualityMetrics function object's validity criterion is OpenFOAM's:
# a cell is invalid with a non-positive volume or a wrongly oriented face
# pyramid, as checkMesh and polyMesh::checkMeshMotion count failures.
#
# 1. A hexahedral O-grid around a square that rotates one degree per time
#    step (moveDynamicMesh, OpenFOAM's displacementLaplacian), every step
#    written, past the first invalid mesh.  At every written time
#        checkMesh -time T      and      the function object's row
#    must agree: "Error in face pyramids: N faces are incorrectly oriented"
#    = wrongPyramids, "Zero or negative cell volume detected for N cells" =
#    inverted; and the first time checkMesh reports either is the first
#    time with invalid cells, the one where the run with stopAtInverted
#    stops.  On this mesh the face pyramids turn over before any volume:
#    the first invalid time has wrongPyramids > 0 and inverted = 0.
# 2. Snapped hexahedra: a unit cube whose corner (1, 1, 1) is moved onto
#    the plane of its three neighbours (a flat corner) and beyond it (a
#    concave corner): checkMesh accepts the mesh, and the function object
#    gives a positive f_shape (its corner metric alone would give 0).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

top="$RBFQ_TEST_DIR/qualityFacePyramids"
rm -rf "$top"; mkdir -p "$top/ogrid/system" "$top/ogrid/constant" "$top/ogrid/0"
cd "$top/ogrid" || exit 1

# One degree per step (omega 10 deg/s, deltaT 0.1), every step written
writeQualityControlDict moveDynamicMesh 4 0.1 1 12 \
    "runTimeModifiable false;" <<'EOF'
        writeFields     false;
        omega           constant 0.17453292519943295;   // 10 deg/s
        writePrecision  12;
EOF
writeFvFiles
# The O-grid of qualityStopAtInverted.sh, uniform diffusivity
writeRotatingOGrid uniform

blockMesh > log.blockMesh 2>&1 || { fail "blockMesh"; finish; }

table=postProcessing/quality/0/meshQualityMetrics.dat

if moveDynamicMesh > log.moveDynamicMesh 2>&1 && grep -q "^End" log.moveDynamicMesh
then
    pass "O-grid: the run to 40 degrees"
else
    fail "O-grid: moveDynamicMesh (see $PWD/log.moveDynamicMesh)"; finish
fi

# Every written time: the counts agree; the first invalid times agree
compareTimes

if [ "$nTimes" -ge 30 ] && [ "$nBad" -eq 0 ]
then
    pass "O-grid: checkMesh and the function object agree at all $nTimes times" \
        "(face pyramids and volumes)"
else
    fail "O-grid: counts differ at $nBad of $nTimes times (see $PWD)"
fi
if [ -n "$firstCheckMesh" ] && [ "$firstCheckMesh" = "$firstFunctionObject" ]
then
    pass "O-grid: first invalid time $firstCheckMesh for both" \
        "(checkMesh: $firstCounts; table: $firstRow)"
else
    fail "O-grid: first invalid time: checkMesh '${firstCheckMesh:-none}'," \
        "function object '${firstFunctionObject:-none}'"
fi
if [ -n "$firstCheckMesh" ] \
    && [ "$(column inverted "$firstCheckMesh")" = 0 ] \
    && [ "$(column wrongPyramids "$firstCheckMesh")" -gt 0 ]
then
    pass "O-grid: face pyramids turn over first (no negative volume then)"
else
    fail "O-grid: expected face-pyramid errors without negative volumes first"
fi
# The first negative volume, for the record
firstVolume="$(awk '
    /^#/ { sub(/^#/, ""); if ($1 == "Time") for (i = 1; i <= NF; i++) col[$i] = i; next }
    $(col["inverted"]) > 0 { print $1; exit }' "$table")"
echo "    (first wrong face pyramids at time $firstCheckMesh," \
    "first negative volume at ${firstVolume:-none: not within 40 degrees})"

# stopAtInverted stops at that time, its message gives both kinds
mkdir -p ../stop && cp -r system constant 0 ../stop/ && cd ../stop || exit 1
sed -i 's/writeFields     false;/writeFields     false; stopAtInverted true;/' \
    system/controlDict
sed -i 's/^writeInterval .*/writeInterval   1000;/' system/controlDict
blockMesh > log.blockMesh 2>&1
moveDynamicMesh > log.moveDynamicMesh 2>&1
stopTime="$(awk '!/^#/ { t = $1 } END { print t }' "$table")"
if grep -q "FIRST INVERTED CELLS" log.moveDynamicMesh \
    && grep -q "wrongly oriented face pyramids" log.moveDynamicMesh \
    && [ "$stopTime" = "$firstCheckMesh" ]
then
    pass "stopAtInverted: stops at time $stopTime, the first invalid time"
else
    fail "stopAtInverted: stopped at '$stopTime', checkMesh's first invalid" \
        "time '$firstCheckMesh' (see $PWD/log.moveDynamicMesh)"
fi

# 2. Snapped hexahedra: a flat corner (t = 2/3) and a concave one (0.55)
for t in 0.666666666667 0.55
do
    mkdir -p "$top/snapped$t/system" "$top/snapped$t/constant" && cd "$top/snapped$t" || exit 1
    writeQualityControlDict postProcess 0 1 1 12 <<'EOF'
        writeFields     true;
EOF
    writeFvFiles
    writeHexBlockMesh \
        "(0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) ($t $t $t) (0 1 1)" \
        "(1 1 1) simpleGrading (1 1 1)" patch
    blockMesh > log.blockMesh 2>&1 || { fail "snapped $t: blockMesh"; continue; }
    checkMesh > log.checkMesh 2>&1
    postProcess -time 0 > log.postProcess 2>&1
    shape="$(column 'min(fShape)' 0)"
    invalid="$(column invalid 0)"
    if grep -q "Mesh OK" log.checkMesh && [ "$invalid" = 0 ] \
        && awk -v s="$shape" 'BEGIN { exit !(s > 0.1) }'
    then
        pass "snapped hexahedron (corner at $t): checkMesh OK, valid, f_shape $shape"
    else
        fail "snapped hexahedron (corner at $t): checkMesh" \
            "'$(grep -c 'Mesh OK' log.checkMesh)', invalid '$invalid', f_shape '$shape' (see $PWD)"
    fi
done

finish
