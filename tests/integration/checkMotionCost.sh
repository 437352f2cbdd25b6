#!/bin/bash
#------------------------------------------------------------------------------
# The check of every step's moved mesh (checkMotion, the solver's own pass
# over all cells and faces, rbfQuaternionMotionSolverCheck.C): its verdict
# is polyMesh::checkMeshMotion's, its counts are checkMesh's, it costs a
# line in the log, and it works in 2D, in 3D and in parallel.
#
# 1. A 2D hexahedral O-grid around a square turning 1 degree per step
#    (method rbf, Wendland C0, supportRadius 0.5), to 50 degrees, every
#    step written, checkMotion warn, the class's debug switch on (every
#    step the solver runs polyMesh::checkMeshMotion as well, logs both
#    verdicts and stops if they differ):
#      - both verdicts agree at every step;
#      - at every time the warning's counts are checkMesh's: "Error in face
#        pyramids: N faces", "Number of negative volume cells: N", "Number
#        of non-orthogonality errors: N"; a time without a warning has none
#        of these;
#      - the first invalid time has wrongly oriented face pyramids and no
#        negative volume (the check does not wait for inverted cells);
#      - every step's log line gives the check's time, "(check X s)".
# 2. The same with checkMotion stop: a FatalError at that first invalid
#    time, with the counts, and no time written from then on.
# 3. checkMotion none: no check, no check time in the log line.
# 4. The O-grid on 2 processors: the same warnings at the same times; with
#    checkMotion stop both processors stop there, nothing written.
# 5. 3D, tetrahedra (cases/box3D, rbf, Wendland C0, supportRadius 1, 2
#    degrees per step): the counts are checkMesh's at the first invalid
#    time and at the last, the verdicts checkMeshMotion's at every step,
#    and 2 processors give the serial warnings.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

top="$RBFQ_TEST_DIR/checkMotionCost"
rm -rf "$top"; mkdir -p "$top"

# The O-grid case in directory $1 with checkMotion $2, to endTime $3
ogridCase()
{
    mkdir -p "$1/system" "$1/constant" "$1/0"
    (
        cd "$1" || exit 1
        writeFvFiles
        writeRotatingOGrid uniform
        cat > system/controlDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application     moveDynamicMesh;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         $3;
deltaT          0.1;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
libs            ("librbfQuaternion.so");
DebugSwitches   { rbfQuaternion 1; }
EOF
        cat > constant/dynamicMeshDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolverLibs ("librbfQuaternion.so");
motionSolver    rbfQuaternion;
rbfQuaternionCoeffs
{
    movingPatches   (inner);    // solidBodyMotionDisplacement, 10 deg/s
    staticPatches   (outer);
    method          rbf;
    kernel          WendlandC0;
    supportRadius   0.5;
    checkMotion     $2;
}
EOF
        cat > system/decomposeParDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
EOF
        blockMesh > log.blockMesh 2>&1
    ) || { fail "O-grid case $1"; return 1; }
}

# The warnings of a log, one line per time:
#   time invalidCells volumes pyramidCells pyramids areas nonOrthogonal
warnings()
{
    sed -n 's/.*rbfQuaternion: at time \([-0-9.e+]*\) the motion gives an invalid mesh: \([0-9]*\) invalid cells (\([0-9]*\) of zero or negative volume, \([0-9]*\) with wrongly oriented face pyramids), \([0-9]*\) wrongly oriented face pyramids, \([0-9]*\) faces of zero area, \([0-9]*\) faces more than 90 degrees non-orthogonal.*/\1 \2 \3 \4 \5 \6 \7/p' "$1"
}

# checkMesh's error counts at time $1 in the current case:
#   pyramids volumes nonOrthogonal
checkMeshErrors()
{
    checkMesh -time "$1" > "log.checkMesh.$1" 2>&1
    local p v o
    p="$(sed -n 's/.*Error in face pyramids: \([0-9]*\) faces.*/\1/p' "log.checkMesh.$1")"
    v="$(sed -n 's/.*Number of negative volume cells: \([0-9]*\).*/\1/p' "log.checkMesh.$1")"
    o="$(sed -n 's/.*Number of non-orthogonality errors: \([0-9]*\)\..*/\1/p' "log.checkMesh.$1")"
    echo "${p:-0} ${v:-0} ${o:-0}"
}

# Both verdicts of every step agree (debug lines): prints the number of
# steps checked, fails on a FatalError of disagreement
verdictsAgree()
{
    if grep -q "disagree" "$1"
    then
        echo 0
        return
    fi
    awk '/rbfQuaternion: check at time/ {
            n++
            if ($7 != $13) bad++
         }
         END { print (bad ? 0 : n + 0) }' "$1"
}

# The case in the current directory on 2 processors (label $1, $2 steps):
# both verdicts agree at every step, and the warnings are those of the
# serial run in directory $3
parallelAgrees()
{
    local n
    if moveParallel "$PWD" log.moveDynamicMesh && grep -q "^End" log.moveDynamicMesh
    then
        n="$(verdictsAgree log.moveDynamicMesh)"
        warnings log.moveDynamicMesh > warnings.txt
        if [ "$n" -eq "$2" ] && [ -s warnings.txt ] \
            && cmp -s warnings.txt "$3/warnings.txt"
        then
            pass "$1, 2 processors: the serial warnings at the same times," \
                "verdicts checkMeshMotion's at all $n steps"
        else
            fail "$1, 2 processors: warnings differ from serial or verdicts" \
                "(agreeing steps $n of $2; see $PWD)"
            diff warnings.txt "$3/warnings.txt" | head -4
        fi
    else
        fail "$1, 2 processors: the run (see $PWD/log.*)"
    fi
}

#------------------------------------------------------------------------------
# 1. The O-grid, warn

warnCase="$top/ogridWarn"
ogridCase "$warnCase" warn 5 || finish
cd "$warnCase" || exit 1
if moveDynamicMesh > log.moveDynamicMesh 2>&1 && grep -q "^End" log.moveDynamicMesh
then
    pass "O-grid: the run to 50 degrees (checkMotion warn)"
else
    fail "O-grid: moveDynamicMesh (see $PWD/log.moveDynamicMesh)"; finish
fi

n="$(verdictsAgree log.moveDynamicMesh)"
if [ "$n" -eq 50 ]
then
    pass "O-grid: the verdict is checkMeshMotion's at all $n steps"
else
    fail "O-grid: verdicts differ or missing (agreeing steps: $n of 50)"
fi

warnings log.moveDynamicMesh > warnings.txt
nBad=0; nTimes=0; first=""
for t in $(foamListTimes 2>/dev/null)
do
    nTimes=$((nTimes + 1))
    read -r cp cv co <<< "$(checkMeshErrors "$t")"
    w="$(awk -v t="$t" '$1 == t' warnings.txt)"
    if [ -n "$w" ]
    then
        read -r _ cells vol pyrCells pyr area ortho <<< "$w"
        [ -n "$first" ] || { first="$t"; firstWarning="$w"; }
    else
        cells=0; vol=0; pyrCells=0; pyr=0; area=0; ortho=0
    fi
    if [ "$cp" != "$pyr" ] || [ "$cv" != "$vol" ] || [ "$co" != "$ortho" ] \
        || [ "$area" != 0 ] || [ "$cells" -lt "$pyrCells" ] || [ "$cells" -lt "$vol" ]
    then
        nBad=$((nBad + 1))
        echo "    time $t: checkMesh pyramids $cp volumes $cv non-orthogonal $co;" \
            "warning '${w:-none}'"
    fi
done
if [ "$nTimes" -eq 50 ] && [ "$nBad" -eq 0 ] && [ -n "$first" ]
then
    pass "O-grid: the warnings' counts are checkMesh's at all $nTimes times" \
        "(face pyramids, volumes, non-orthogonality)"
else
    fail "O-grid: counts differ at $nBad of $nTimes times (see $PWD)"
fi

read -r _ cells vol pyrCells pyr area ortho <<< "$firstWarning"
if [ -n "$first" ] && [ "$vol" = 0 ] && [ "$pyr" -gt 0 ]
then
    pass "O-grid: first invalid time $first: $pyr wrong face pyramids in" \
        "$pyrCells cells, no negative volume"
else
    fail "O-grid: expected wrong face pyramids without negative volumes first" \
        "(time '$first': '$firstWarning')"
fi
lastVol="$(awk 'END { print $3 }' warnings.txt)"
[ "${lastVol:-0}" -gt 0 ] && echo "    (negative volumes too by 50 degrees: $lastVol cells)"

nSteps="$(grep -c "rbfQuaternion: step" log.moveDynamicMesh)"
nTimed="$(grep -c "rbfQuaternion: step .*, total [0-9.e+-]* s (check [0-9.e+-]* s), max" log.moveDynamicMesh)"
if [ "$nSteps" -eq 50 ] && [ "$nTimed" -eq 50 ]
then
    pass "O-grid: every step's log line gives the check's time" \
        "($(grep -m1 -o "(check [^)]*)" log.moveDynamicMesh | head -1) at step 1)"
else
    fail "O-grid: check time in $nTimed of $nSteps step lines"
fi

#------------------------------------------------------------------------------
# 2. The O-grid, stop

stopCase="$top/ogridStop"
ogridCase "$stopCase" stop 5 || finish
cd "$stopCase" || exit 1
foamDictionary system/controlDict -entry DebugSwitches -remove > /dev/null 2>&1
moveDynamicMesh > log.moveDynamicMesh 2>&1 && fail "stop: moveDynamicMesh succeeded"
stopWarning="$(warnings log.moveDynamicMesh)"
if grep -q "FOAM FATAL ERROR" log.moveDynamicMesh \
    && grep -q "The mesh has not been moved" log.moveDynamicMesh \
    && [ "$stopWarning" = "$firstWarning" ]
then
    pass "stop: FatalError at time $first with the counts of the warning"
else
    fail "stop: expected a FatalError at $first with '$firstWarning', got" \
        "'$stopWarning' (see $PWD/log.moveDynamicMesh)"
fi
latest="$(foamListTimes -latestTime 2>/dev/null | tail -1)"
if [ -n "$latest" ] && awk -v l="$latest" -v f="$first" \
    'BEGIN { exit !(f - l > 0.05 && f - l < 0.15) }'
then
    pass "stop: last time written $latest, the step before $first"
else
    fail "stop: latest time '$latest' (first invalid $first)"
fi

#------------------------------------------------------------------------------
# 3. The O-grid, none

noneCase="$top/ogridNone"
ogridCase "$noneCase" none 2 || finish
cd "$noneCase" || exit 1
foamDictionary system/controlDict -entry DebugSwitches -remove > /dev/null 2>&1
foamDictionary system/controlDict -entry writeInterval -set 100 > /dev/null
if moveDynamicMesh > log.moveDynamicMesh 2>&1 \
    && ! grep -q "invalid mesh" log.moveDynamicMesh \
    && ! grep -q "(check " log.moveDynamicMesh \
    && [ "$(grep -c "rbfQuaternion: step" log.moveDynamicMesh)" -eq 20 ]
then
    pass "none: 20 steps past the first invalid mesh, no check, no check time"
else
    fail "none: (see $PWD/log.moveDynamicMesh)"
fi

#------------------------------------------------------------------------------
# 4. The O-grid on 2 processors

parCase="$top/ogridParallel"
ogridCase "$parCase" warn 5 || finish
cd "$parCase" || exit 1
parallelAgrees O-grid 50 "$warnCase"

# checkMotion stop on 2 processors: every processor stops at that time
# with the global counts, and none writes it
parStop="$top/ogridParallelStop"
ogridCase "$parStop" stop 5 || finish
cd "$parStop" || exit 1
foamDictionary system/controlDict -entry DebugSwitches -remove > /dev/null 2>&1
moveParallel "$parStop" log.moveDynamicMesh \
    && fail "stop, 2 processors: moveDynamicMesh succeeded"
latest="$(foamListTimes -processor -latestTime 2>/dev/null | tail -1)"
if [ "$(warnings log.moveDynamicMesh | sort -u)" = "$firstWarning" ] \
    && [ "$(grep -c "The mesh has not been moved" log.moveDynamicMesh)" -eq 2 ] \
    && awk -v l="$latest" -v f="$first" 'BEGIN { exit !(f - l > 0.05 && f - l < 0.15) }'
then
    pass "stop, 2 processors: both stop at $first with the serial counts," \
        "last time written $latest"
else
    fail "stop, 2 processors: (see $PWD/log.moveDynamicMesh; latest time '$latest')"
fi

#------------------------------------------------------------------------------
# 5. 3D: tetrahedra

# The box case $top/$1: rbf, Wendland C0, supportRadius 1, checkMotion
# warn, 18 steps, every step written, the debug switch on
boxCase()
{
    gmshCase box3D "$(basename "$top")/$1" > /dev/null \
        || { fail "3D mesh $top/$1"; return 1; }
    (
        cd "$top/$1" || exit 1
        for setting in "method rbf" "kernel WendlandC0" "supportRadius 1" \
            "checkMotion warn" "weight" "weightShapeParameter"
        do
            read -r key value <<< "$setting"
            if [ -n "$value" ]; then action=(-set "$value"); else action=(-remove); fi
            foamDictionary constant/dynamicMeshDict \
                -entry "rbfQuaternionCoeffs/$key" "${action[@]}" || exit 1
        done &&
        foamDictionary system/controlDict -entry endTime -set 18 &&
        foamDictionary system/controlDict -entry writeInterval -set 1 &&
        printf 'libs ("librbfQuaternion.so");\nDebugSwitches { rbfQuaternion 1; }\n' \
            >> system/controlDict
    ) > /dev/null 2>&1 || { fail "3D case $top/$1"; return 1; }
}

box="$top/box3D"
boxCase box3D || finish
cd "$box" || exit 1
if moveDynamicMesh > log.moveDynamicMesh 2>&1 && grep -q "^End" log.moveDynamicMesh
then
    n="$(verdictsAgree log.moveDynamicMesh)"
    warnings log.moveDynamicMesh > warnings.txt
    boxFirst="$(awk 'NR == 1 { print $1 }' warnings.txt)"
    boxLast="$(awk 'END { print $1 }' warnings.txt)"
    nBad=0
    for t in $boxFirst $boxLast
    do
        read -r cp cv co <<< "$(checkMeshErrors "$t")"
        read -r _ cells vol pyrCells pyr area ortho <<< "$(awk -v t="$t" '$1 == t' warnings.txt)"
        if [ "$cp" != "$pyr" ] || [ "$cv" != "$vol" ] || [ "$co" != "$ortho" ]
        then
            nBad=$((nBad + 1))
            echo "    time $t: checkMesh pyramids $cp volumes $cv non-orthogonal $co;" \
                "warning: pyramids $pyr volumes $vol non-orthogonal $ortho"
        fi
    done
    prev=$((boxFirst - 1))
    if [ "$n" -eq 18 ] && [ -n "$boxFirst" ] && [ "$nBad" -eq 0 ] \
        && [ "$(checkMeshErrors "$prev")" = "0 0 0" ]
    then
        pass "3D: verdicts checkMeshMotion's at all 18 steps; counts checkMesh's" \
            "at the first invalid time $boxFirst and at $boxLast, none at $prev"
    else
        fail "3D: agreeing steps $n of 18, first invalid '$boxFirst'," \
            "$nBad times with other counts (see $PWD)"
    fi
else
    fail "3D: moveDynamicMesh (see $PWD/log.moveDynamicMesh)"
fi

boxPar="$top/box3DParallel"
boxCase box3DParallel || finish
cd "$boxPar" || exit 1
parallelAgrees 3D 18 "$box"

finish
