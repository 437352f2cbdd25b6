#!/bin/bash
#------------------------------------------------------------------------------
# A motion beyond what the settings can follow (plain RBF, Wendland C0 with a
# small support, the coarse leaf turned to 70 degrees) is never silent:
#   - checkMotion warn (default): a warning at every step whose mesh is
#     invalid, from the first step at which checkMesh fails;
#   - checkMotion stop: a FatalError at that same step, before the mesh is
#     moved, and no time directory written from then on.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

setCase()
{
    foamDictionary constant/dynamicMeshDict -entry "rbfQuaternionCoeffs/$1" \
        -set "$2" >/dev/null
}

warnCase="$(freshCase sycamoreLeaf leafInvalidWarn)"
stopCase="$(freshCase sycamoreLeaf leafInvalidStop)"

for c in "$warnCase" "$stopCase"
do
    (
        cd "$c" || exit 1
        setCase method rbf && setCase kernel WendlandC0 && setCase supportRadius 2
    ) || fail "could not edit $c"
done
(cd "$stopCase" && setCase checkMotion stop) || fail "could not set checkMotion"

# Allrun fails at its final checkMesh (warn) or in moveDynamicMesh (stop)
(cd "$warnCase" && ./Allrun -coarse -angle 70 > log.Allrun 2>&1)
first="$(grep -m1 -B30 "the motion gives an invalid mesh" "$warnCase/log.moveDynamicMesh" \
         | sed -n 's/^Time = \([0-9]*\)$/\1/p' | tail -1)"
if [ -n "$first" ]
then
    pass "warn: first invalid step at time $first"
else
    fail "warn: no warning for the invalid motion"; finish
fi
[ -d "$warnCase/70" ] && pass "warn: the run goes on to 70" || fail "warn: the run stopped"

(cd "$stopCase" && ./Allrun -coarse -angle 70 > log.Allrun 2>&1) \
    && fail "stop: Allrun succeeded"
log="$stopCase/log.moveDynamicMesh"
if grep -q "FOAM FATAL ERROR" "$log" \
&& grep -q "at time $first the motion gives an invalid mesh" "$log" \
&& grep -q "The mesh has not been moved" "$log"
then
    pass "stop: FatalError at time $first, mesh not moved"
else
    fail "stop: no FatalError at time $first"; grep -A6 "FATAL" "$log" | head -10
fi
last="$(cd "$stopCase" && foamListTimes -latestTime 2>/dev/null | tail -1)"
if [ -n "$last" ] && [ "$last" -lt "$first" ]
then
    pass "stop: last time written $last < $first"
else
    fail "stop: a time at or after $first was written (latest: '$last')"
fi

finish
