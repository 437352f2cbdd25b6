#!/bin/bash
#------------------------------------------------------------------------------
# The meshQualityMetrics function object in a moving-mesh run: a 2D O-grid
# around a square that rotates one degree per time step (moveDynamicMesh,
# displacementLaplacian, solidBody rotation of the inner wall), with
# stopAtInverted, omega, patches and distance.  Checks:
#   - the run ends cleanly (exit 0, "End") at the first inverted cells, long
#     before endTime, with the message, the last valid time and the critical
#     angle; the time of the inversion is not written;
#   - the table: a row per time step from the start, inverted 0 up to the
#     last row, > 0 there; the angle column is the critical angle; near-wall
#     columns with fewer cells;
#   - the fields at the write times;
#   - postProcess on the written times gives the run's rows again;
#   - in parallel (2 processors) the run stops the same way, and post-
#     processing it in parallel gives the serial rows.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

case="$RBFQ_TEST_DIR/qualityStopAtInverted"
rm -rf "$case"; mkdir -p "$case/system" "$case/constant" "$case/0"
cd "$case" || exit 1

cat > system/blockMeshDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices
(
    (-0.5 -0.5 0) (0.5 -0.5 0) (0.5 0.5 0) (-0.5 0.5 0)
    (-2 -2 0) (2 -2 0) (2 2 0) (-2 2 0)
    (-0.5 -0.5 0.1) (0.5 -0.5 0.1) (0.5 0.5 0.1) (-0.5 0.5 0.1)
    (-2 -2 0.1) (2 -2 0.1) (2 2 0.1) (-2 2 0.1)
);
blocks
(
    hex (4 5 1 0 12 13 9 8) (16 8 1) simpleGrading (1 0.3 1)
    hex (5 6 2 1 13 14 10 9) (16 8 1) simpleGrading (1 0.3 1)
    hex (6 7 3 2 14 15 11 10) (16 8 1) simpleGrading (1 0.3 1)
    hex (7 4 0 3 15 12 8 11) (16 8 1) simpleGrading (1 0.3 1)
);
boundary
(
    inner { type wall; faces ((0 8 9 1) (1 9 10 2) (2 10 11 3) (3 11 8 0)); }
    outer { type patch; faces ((4 5 13 12) (5 6 14 13) (6 7 15 14) (7 4 12 15)); }
    frontAndBack
    {
        type empty;
        faces ((4 5 1 0) (5 6 2 1) (6 7 3 2) (7 4 0 3)
               (12 13 9 8) (13 14 10 9) (14 15 11 10) (15 12 8 11));
    }
);
EOF
writeQualityControlDict moveDynamicMesh 30 0.1 25 10 \
    "runTimeModifiable false;" <<'EOF'
        patches         (inner);
        distance        0.3;
        stopAtInverted  true;
        omega           constant 0.17453292519943295;   // 10 deg/s
        writePrecision  10;
EOF
writeFvFiles
cat >> system/fvSolution <<'EOF'
solvers
{
    "cellDisplacement.*"
    { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
}
EOF
cat > system/decomposeParDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
EOF
cat > constant/dynamicMeshDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolverLibs ("libfvMotionSolvers.so");
motionSolver    displacementLaplacian;
displacementLaplacianCoeffs { diffusivity inverseDistance (inner); }
EOF
cat > 0/pointDisplacement <<'EOF'
FoamFile { version 2.0; format ascii; class pointVectorField; object pointDisplacement; }
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    inner
    {
        type            solidBodyMotionDisplacement;
        solidBodyMotionFunction rotatingMotion;
        origin          (0 0 0);
        axis            (0 0 1);
        omega           0.17453292519943295;
        value           uniform (0 0 0);
    }
    outer { type fixedValue; value uniform (0 0 0); }
    frontAndBack { type empty; }
}
EOF

blockMesh > log.blockMesh 2>&1 || { fail "blockMesh"; finish; }

table=postProcessing/quality/0/meshQualityMetrics.dat

# The run
if moveDynamicMesh > log.moveDynamicMesh 2>&1 && grep -q "^End" log.moveDynamicMesh
then
    pass "run ends cleanly (exit 0, End)"
else
    fail "run failed (see $case/log.moveDynamicMesh)"; tail -20 log.moveDynamicMesh
    finish
fi

stopTime="$(awk '!/^#/ { t = $1 } END { print t }' "$table")"
critical="$(sed -n 's/.*critical angle: \([-0-9.e+]*\) deg.*/\1/p' log.moveDynamicMesh)"
if grep -q "FIRST INVERTED CELLS" log.moveDynamicMesh && [ -n "$critical" ] \
    && grep -q "stopAtInverted: ending the run" log.moveDynamicMesh
then
    pass "inversion reported at time $stopTime, critical angle $critical deg"
else
    fail "no inversion message or critical angle"
fi

if awk -v t="$stopTime" 'BEGIN { exit !(t > 0.5 && t < 29) }'
then
    pass "stopped at time $stopTime, before endTime 30"
else
    fail "did not stop early (last row at $stopTime)"
fi

# Table: a row per step from 0; inverted (column 8, after time and angle)
# 0 up to the last row, positive there; near cells fewer than all cells
if awk -v crit="$critical" '
    !/^#/ {
        n++; t[n] = $1; a[n] = $2; inv[n] = $8; cells = $3; near = $9
    }
    END {
        ok = (t[1] == 0) && (inv[n] > 0) && (near > 0) && (near < cells)
        for (i = 1; i < n; i++) ok = ok && (inv[i] == 0)
        for (i = 2; i <= n; i++)
            ok = ok && ((t[i] - t[i-1] - 0.1)^2 < 1e-12)
        ok = ok && ((a[n-1] - crit)^2 < 1e-12)
        exit !ok
    }' "$table"
then
    pass "table: one row per step, inverted only in the last row, critical angle"
else
    fail "table content (see $case/$table)"
fi

if [ -d "$stopTime" ]
then
    echo "  (time $stopTime is a regular write time: written by the solver)"
else
    pass "the inverted time $stopTime is not written"
fi

if [ -f 2.5/fSize ] && [ -f 2.5/fShape ] && [ -f 2.5/fSizeShape ] \
    && [ -f 5/fSizeShape ]
then
    pass "fields at the write times"
else
    fail "fields fSize, fShape, fSizeShape missing in 2.5 or 5"
fi

# Post-processing the written times gives the run's rows again
cp "$table" run.dat
rm -rf postProcessing
postProcess > log.postProcess 2>&1 || fail "postProcess (see log.postProcess)"
cp "$table" serial.dat
# (the written points are rounded to writePrecision 10: relative 1e-7)
if awk 'NR == FNR { if (!/^#/) row[$1] = $0; next }
        !/^#/ {
            n++
            m = split(row[$1], r)
            if (m != NF) { bad++; next }
            for (i = 1; i <= NF; i++)
            {
                d = $i - r[i]; if (d < 0) d = -d
                s = (r[i] < 0 ? -r[i] : r[i])
                if (d > 1e-7*(s > 1 ? s : 1)) bad++
            }
        }
        END { exit !(n >= 3 && bad == 0) }' run.dat serial.dat
then
    pass "postProcess reproduces the run's rows at the written times"
else
    fail "postProcess rows differ from the run's (run.dat, serial.dat)"
fi

# In parallel: the run stops the same way, and post-processing its
# processor directories gives the rows of its reconstructed times
mkdir -p parallel
cp -r system constant 0 parallel/
cd parallel || exit 1
if decomposePar > log.decomposePar 2>&1 \
    && mpirun --allow-run-as-root -np 2 moveDynamicMesh -parallel \
        > log.moveDynamicMesh 2>&1 \
    && grep -q "FIRST INVERTED CELLS" log.moveDynamicMesh
then
    pass "parallel run (2 processors) stops at the inversion, exit 0"
else
    fail "parallel run (see $case/parallel/log.*)"
fi
rm -rf postProcessing
mpirun --allow-run-as-root -np 2 postProcess -parallel \
    > log.postProcess.parallel 2>&1
cp "$table" parallel.dat
rm -rf postProcessing
reconstructPar > log.reconstructPar 2>&1
postProcess > log.postProcess 2>&1
cp "$table" serial.dat
if [ "$(grep -vc '^#' serial.dat)" -ge 3 ] && diff -q parallel.dat serial.dat >/dev/null
then
    pass "parallel postProcess = serial postProcess of the reconstructed times"
else
    fail "parallel rows differ from serial ($case/parallel/parallel.dat, serial.dat)"
    diff parallel.dat serial.dat | head -6
fi
cd .. || exit 1

finish
