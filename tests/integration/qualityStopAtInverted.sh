#!/bin/bash
#------------------------------------------------------------------------------
# The meshQualityMetrics function object in a moving-mesh run: a 2D O-grid
# around a square that rotates one degree per time step (moveDynamicMesh,
# displacementLaplacian, solidBody rotation of the inner wall), with
# stopAtInverted, omega, patches and distance.  Checks:
#   - the run ends cleanly (exit 0, "End") at the first invalid cells
#     (OpenFOAM's criterion: a non-positive volume or a wrongly oriented
#     face pyramid; here the face pyramids turn over first), long before
#     endTime, with the message, the last valid time and the critical
#     angle; the time of the inversion is not written;
#   - the table: a row per time step from the start, invalid 0 up to the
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

writeQualityControlDict moveDynamicMesh 30 0.1 10 10 \
    "runTimeModifiable false;" <<'EOF'
        patches         (inner);
        distance        0.3;
        stopAtInverted  true;
        omega           constant 0.17453292519943295;   // 10 deg/s
        writePrecision  10;
EOF
writeFvFiles
writeRotatingOGrid 'inverseDistance (inner)'
cat > system/decomposeParDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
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

# Table: a row per step from 0; invalid (found by its header name: the
# validity columns come after the near-wall ones) 0 up to the last row,
# positive there; near cells fewer than all cells
if awk -v crit="$critical" '
    /^#/ {
        sub(/^#/, "")
        if ($1 == "Time") for (i = 1; i <= NF; i++) col[$i] = i
        next
    }
    {
        n++; t[n] = $1; a[n] = $(col["angle"]); inv[n] = $(col["invalid"])
        cells = $(col["cells"]); near = $(col["near:cells"])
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
    pass "table: one row per step, invalid only in the last row, critical angle"
else
    fail "table content (see $case/$table)"
fi

if [ -d "$stopTime" ]
then
    echo "  (time $stopTime is a regular write time: written by the solver)"
else
    pass "the inverted time $stopTime is not written"
fi

if [ -f 1/fSize ] && [ -f 1/fShape ] && [ -f 1/fSizeShape ] \
    && [ -f 2/fSizeShape ]
then
    pass "fields at the write times"
else
    fail "fields fSize, fShape, fSizeShape missing in 1 or 2"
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
if moveParallel "$PWD" log.moveDynamicMesh \
    && grep -q "FIRST INVERTED CELLS" log.moveDynamicMesh
then
    pass "parallel run (2 processors) stops at the inversion, exit 0"
else
    fail "parallel run (see $case/parallel/log.*)"
fi
rm -rf postProcessing
parallelRun "$PWD" log.postProcess.parallel postProcess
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
