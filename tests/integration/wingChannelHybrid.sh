#!/bin/bash
#------------------------------------------------------------------------------
# The hybrid next to a fixed wall (tutorials/wingChannel, coarse mesh): a
# wing pitching about its quarter chord in a channel whose walls are one
# chord away, Wendland C2 Rs 3, Gaussian weight 1, checkMotion stop.
#   - plain RBF: its critical angle, capped at 40 degrees (A);
#   - the repaired hybrid (hybridBlend gapAware, the default), explicitly
#     and with no hybridBlend keyword: at least 25 degrees (the thesis's
#     blend: 3); whether it reaches A is reported;
#   - the thesis's blend (hybridBlend thesis): stops before A, with
#     checkMesh confirming its critical angle (valid there, invalid one
#     degree further).
# A method or keyword missing from the built library is a failure, not a
# skip.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

cap=40
case="$(freshCase wingChannel wingChannelHybrid)"
cd "$case" || exit 1

t0=$SECONDS
if ./Allrun -coarse -meshOnly > log.Allrun.mesh 2>&1
then
    pass "coarse mesh: $(sed -n 's/^ *cells: *//p' log.checkMesh | head -1) cells, checkMesh OK"
else
    fail "the coarse mesh failed (see $case/log.Allrun.mesh)"
    finish
fi

lib="$FOAM_USER_LIBBIN/librbfQuaternion.so"
missing=""
for word in hybridBlend gapAware
do
    grep -qF "$word" "$lib" || missing="$missing '$word'"
done
if [ -n "$missing" ]
then
    fail "the built library has no$missing ($lib)"
    finish
fi

# run NAME [Allrun options]: the critical angle (or the angle reached) and
# the Allrun status, in $reached and $status; the run's files in run.NAME
run()
{
    local name="$1"
    shift
    ./Allrun -noMesh "$@" > "log.Allrun.$name" 2>&1
    status=$?
    reached="$(sed -n 's/^reached //p' log.result 2> /dev/null)"
    rm -rf "run.$name"
    mkdir "run.$name" && cp log.* "run.$name"/ 2> /dev/null
    if [ "$status" -eq 1 ] || [ -z "$reached" ]
    then
        fail "$name: Allrun failed (status $status, see $case/run.$name)"
        grep -A4 "FOAM FATAL" log.moveDynamicMesh | head -6
        return 1
    fi
    return 0
}

# Plain RBF: the reference angle A
run rbf -method rbf -angle "$cap" -noConfirm || finish
angle="$reached"
pass "rbf: critical angle $([ "$status" -eq 0 ] && echo "at least ")$angle (cap $cap)"

# The repaired hybrid, explicitly and as the default: far beyond the
# thesis's blend (which fails at 3 degrees on this mesh) -- at least 25
# degrees (measured: 35).  It does not reach plain RBF's angle yet (issue
# 6, item 2): that is reported, not asserted.
for blend in gapAware default
do
    settings=()
    [ "$blend" = default ] || settings=(-setting hybridBlend="$blend")
    if run "hybrid-$blend" -method hybrid "${settings[@]}" -angle "$angle" -noConfirm
    then
        if [ "$status" -eq 0 ] && [ "$reached" -eq "$angle" ]
        then
            pass "hybrid $blend: valid to $angle degrees (rbf's angle)"
        elif [ "$reached" -ge 25 ]
        then
            pass "hybrid $blend: valid to $reached degrees (at least 25; rbf's angle $angle not reached)"
        else
            fail "hybrid $blend: first invalid mesh at $((reached + 1)) degrees (below 25)"
        fi
    fi
done

# The thesis's blend: stops before A, the critical angle confirmed
if run hybrid-thesis -method hybrid -setting hybridBlend=thesis -angle "$angle"
then
    if [ "$status" -eq 2 ] && [ "$reached" -lt "$angle" ]
    then
        pass "hybrid thesis: critical angle $reached < $angle (as in the thesis, the blend tears next to the wall)"
        if grep -q "^confirmed yes" log.result
        then
            pass "hybrid thesis: checkMesh valid at $reached, invalid at $((reached + 1)) ($(sed -n 's/^failedChecks //p' log.result))"
        else
            fail "hybrid thesis: checkMesh does not confirm the critical angle $reached (see $case/run.hybrid-thesis)"
        fi
    else
        fail "hybrid thesis: reached $reached degrees (status $status): no longer fails before rbf's $angle"
    fi
fi

# The time taken, for information only: speed belongs in tests/benchmarks
echo "  (mesh and runs: $((SECONDS - t0)) s)"

finish
