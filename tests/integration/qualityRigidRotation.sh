#!/bin/bash
#------------------------------------------------------------------------------
# A rigid rotation of the whole mesh leaves every metric unchanged, through
# the function object in a run: moveDynamicMesh with a solidBody rotation
# of the whole mesh (a distorted, graded 3D hexahedral block about (1 1 1),
# and a one-cell-thick 2D block about z), 20 steps of 10 degrees.
# Every row of the table must equal the start time's (|difference| < 1e-9),
# with no inverted cell, and the fSizeShape field written at the last time
# must equal the one written at the first write time.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

top="$RBFQ_TEST_DIR/qualityRigidRotation"
rm -rf "$top"; mkdir -p "$top"

# Case files: name, rotation axis, z extent, number of z cells, front type
makeCase()
{
    local dir="$1" axis="$2" z="$3" nz="$4" front="$5"
    mkdir -p "$dir/system" "$dir/constant" "$dir/0"
    cd "$dir" || exit 1
    writeHexBlockMesh \
        "(0 0 0) (1 0 0) (1.3 1 0) (0.2 0.8 0)
         (0 0 $z) (1 0 $z) (1.3 1 $z) (0.2 0.8 $z)" \
        "(5 4 $nz) simpleGrading (2 0.5 1)" "$front"
    writeQualityControlDict moveDynamicMesh 2 0.1 5 15 <<'EOF'
        writePrecision  15;
        patches         (walls);
        distance        0.2;
EOF
    writeFvFiles
    cat > constant/dynamicMeshDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolver    solidBody;
solidBodyMotionFunction rotatingMotion;
origin          (0.3 0.2 0.1);
axis            $axis;
omega           1.7453292519943295;   // 10 degrees per step
EOF
}

# Every row equal to the first (columns 2..; the time column aside)
checkRows()
{
    local name="$1" table=postProcessing/quality/0/meshQualityMetrics.dat
    # The mesh did move
    if [ -f 2/polyMesh/points ] && ! cmp -s \
        <(sed -n '/^(/,$p' constant/polyMesh/points) \
        <(sed -n '/^(/,$p' 2/polyMesh/points)
    then
        pass "$name: the mesh rotated"
    else
        fail "$name: the mesh did not move"
    fi
    if awk '!/^#/ {
                n++
                if (n == 1) { for (i = 2; i <= NF; i++) r[i] = $i; nf = NF; next }
                if (NF != nf) bad++
                for (i = 2; i <= NF; i++)
                {
                    d = $i - r[i]; if (d < 0) d = -d
                    if (d > 1e-9) bad++
                }
            }
            END { exit !(n == 21 && bad == 0 && r[7] == 0) }' "$table"
    then
        pass "$name: 21 rows, all equal to the start's, no inverted cell"
    else
        fail "$name: rows differ under the rigid rotation (see $PWD/$table)"
    fi
    # fSizeShape at the first and the last write time: same values
    if [ -f 0.5/fSizeShape ] && [ -f 2/fSizeShape ] && python3 - <<'EOF'
import re, sys
def values(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\((.*?)\)",
                  text, re.S)
    return [float(v) for v in m.group(1).split()]
a, b = values("0.5/fSizeShape"), values("2/fSizeShape")
sys.exit(0 if len(a) == len(b) and max(abs(x - y) for x, y in zip(a, b)) < 1e-9
         else 1)
EOF
    then
        pass "$name: fSizeShape fields at times 0.5 and 2 are equal"
    else
        fail "$name: fSizeShape fields differ (or missing) at 0.5 and 2"
    fi
}

# Make, mesh, run and check a case: runCase name dir axis z nz frontType
runCase()
{
    local name="$1"
    makeCase "$2" "$3" "$4" "$5" "$6"
    blockMesh > log.blockMesh 2>&1 || { fail "$name: blockMesh"; finish; }
    if ! moveDynamicMesh > log.moveDynamicMesh 2>&1
    then
        fail "$name: moveDynamicMesh (see $PWD/log.moveDynamicMesh)"
        return 1
    fi
    checkRows "$name"
}

# 3D hexahedra, rotated about (1 1 1)
runCase "3D hexahedra" "$top/hex" "(1 1 1)" 0.7 3 wall

# 2D quadrilaterals, rotated in their plane (2D triangles: unit tests)
if runCase "2D quadrilaterals" "$top/quad2D" "(0 0 1)" 0.1 1 empty
then
    if grep -q "2D: 20 through their in-plane faces" log.moveDynamicMesh
    then
        pass "2D quadrilaterals: measured as 2D"
    else
        fail "2D quadrilaterals: not measured as 2D"
    fi
fi

finish
