#!/bin/bash
#------------------------------------------------------------------------------
# The meshQualityMetrics function object and checkMesh agree on the first
# invalid time on the project's own meshes, past the point where the motion
# breaks them (checkMotion warn, every step written):
#   1. the coarse sycamore leaf (gmsh triangles extruded: prisms), method
#      rbf, Wendland C2 supportRadius 3, turned in steps of 4 degrees;
#   2. the coarse wing in a channel (snappyHexMesh: hexahedra, polyhedra
#      and prisms), the thesis's hybrid (hybridBlend thesis), 1 degree per
#      step: it tears where the closest point switches to a wall.
# At every written time checkMesh -time T and the function object's row
# must give the same counts of wrongly oriented face pyramids and of
# non-positive volumes, and the first time either reports a failure must be
# the same, after at least one valid step.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

qualityObject="{ type meshQualityMetrics; libs (\"librbfQuaternionFunctionObjects.so\"); writeFields false; }"

# prepare dir endTime deltaT KEY=VALUE...: checkMotion warn, every step
# written, the function object, the given rbfQuaternionCoeffs entries
prepare()
{
    local dir="$1" endTime="$2" deltaT="$3" kv
    shift 3
    (
        cd "$dir" || exit 1
        local d=constant/dynamicMeshDict c=system/controlDict
        [ -d 0 ] || cp -r 0.orig 0 || exit 1
        foamDictionary "$c" -entry endTime -set "$endTime" &&
        foamDictionary "$c" -entry deltaT -set "$deltaT" &&
        foamDictionary "$c" -entry writeControl -set timeStep &&
        foamDictionary "$c" -entry writeInterval -set 1 &&
        { foamDictionary "$c" -entry functions -keywords ||
          foamDictionary "$c" -entry functions -add "{}"; } &&
        foamDictionary "$c" -entry functions/quality -set "$qualityObject" &&
        for kv in checkMotion=warn "$@"
        do
            foamDictionary -precision 17 "$d" \
                -entry "rbfQuaternionCoeffs/${kv%%=*}" -set "${kv#*=}" || exit 1
        done
    ) > /dev/null 2>&1
}

# agree dir name: the counts at every time, and the first invalid time
agree()
{
    local dir="$1" name="$2"
    (cd "$dir" && rm -f ABORT && moveDynamicMesh > log.moveDynamicMesh 2>&1) \
        || { fail "$name: moveDynamicMesh (see $dir/log.moveDynamicMesh)"; return; }
    cd "$dir" || return
    table=postProcessing/quality/0/meshQualityMetrics.dat
    compareTimes "$name"
    cd - > /dev/null || return
    [ "$nBad" -eq 0 ] \
        && pass "$name: counts agree at all $nTimes times" \
        || fail "$name: counts differ at $nBad of $nTimes times (see $dir)"
    if [ -n "$firstCheckMesh" ] && [ "$firstCheckMesh" = "$firstFunctionObject" ] \
    && [ "$firstCheckMesh" != 0 ] && [ "$firstCheckMesh" != "$(foamListTimes -dir "$dir" 2>/dev/null | head -1)" ]
    then
        pass "$name: first invalid time $firstCheckMesh for both ($firstCounts)"
    else
        fail "$name: first invalid time: checkMesh '${firstCheckMesh:-none}'," \
            "function object '${firstFunctionObject:-none}'"
    fi
}

# 1. The leaf
leaf="$(leafMeshCase qualityAgreeLeaf 2)" \
    && pass "leaf mesh (-meshScale 2)" || { fail "leaf mesh"; finish; }
prepare "$leaf" 160 4 method=rbf kernel=WendlandC2 supportRadius=3 \
    || fail "could not set up $leaf"
agree "$leaf" "leaf (rbf, WendlandC2 Rs 3)"

# 2. The wing in a channel
wing="$(freshCase wingChannel qualityAgreeWing)"
if (cd "$wing" && ./Allrun -coarse -meshOnly > log.Allrun.mesh 2>&1)
then
    pass "wing channel: coarse snappyHexMesh mesh, checkMesh OK"
    prepare "$wing" 8 1 method=hybrid hybridBlend=thesis \
        || fail "could not set up $wing"
    agree "$wing" "wing channel (thesis hybrid)"
else
    fail "wing channel mesh (see $wing/log.Allrun.mesh)"
fi

finish
