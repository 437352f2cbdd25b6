#!/bin/bash
#------------------------------------------------------------------------------
# slatsAndFlaps -carried on the coarse mesh (flap2 carried by flap1: a
# multiMotion of flap1's turn about flap1's hinge and flap2's own turn
# about its hinge on flap1, constant/flap2Carried), to the setting (step
# 40), down and then up (-up negates the omegas inside the multiMotion):
#   - the run succeeds, checkMesh at step 40 says "Mesh OK.", and Allrun
#     puts the tutorial's dynamicMeshDict back unchanged;
#   - at every written step (10, 20, 30, 40) each point of flap2 is its
#     reference point turned about flap2's own hinge, then about flap1's
#     hinge, by the angles of constant/flap2Carried's omegas, to 1e-12 of
#     the chord; flap1 and the slat turned about their own hinges, the
#     main element fixed, to the same tolerance;
#   - the check can fail: at step 40 the two turns in the other order
#     (flap2's hinge fixed in space) and the tutorial's own flap2 motion
#     (about a fixed hinge) are both more than 1e-3 of the chord away;
#   - down: a restart from step 20 (startFrom latestTime, the carried
#     motion set as Allrun sets it) gives step 40's points of the
#     uninterrupted run to 1e-14 of the domain's extent, with the bodies'
#     rotations disagreeing, so that rigidMotionRbf's rotationReach acts
#     (its set-up line names it).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

slats="$(slatsCase slatsCarriedFlap)"
dict="$slats/constant/dynamicMeshDict"
cp "$dict" "$slats/../dynamicMeshDict.tutorial"

# value ENTRY FILE: an entry's value with all its digits, brackets dropped
value()
{
    foamDictionary -precision 17 -entry "$1" -value "$2" | tr -d '()'
}

# "name ox oy omega" for the slat, flap1, the tutorial's flap2 and the
# two turns of the carried flap2 (f2carrier, f2own)
motions=""
for part in slat flap1 flap2
do
    entry="rbfQuaternionCoeffs/movingPatches/$part"
    # shellcheck disable=SC2046
    motions="$motions $part $(set -- $(value "$entry/origin" "$dict"); \
        echo "$1 $2") $(value "$entry/omega" "$dict")"
done
for turn in flap1:f2carrier flap2:f2own
do
    entry="flap2/${turn%%:*}"
    # shellcheck disable=SC2046
    motions="$motions ${turn#*:} $(set -- $(value "$entry/origin" \
        "$slats/constant/flap2Carried"); echo "$1 $2") $(value \
        "$entry/omega" "$slats/constant/flap2Carried")"
done
# shellcheck disable=SC2086
set -- $motions
if [ "$#" -eq 20 ]
then
    pass "the motions of the parts and of the carried flap2 read"
else
    fail "the motions read: '$motions'"
    finish
fi

for direction in down up
do
    option=""
    [ "$direction" = up ] && option=-up
    (cd "$slats" && ./Allclean > /dev/null 2>&1)
    # shellcheck disable=SC2086
    if (cd "$slats" && ./Allrun -coarse -carried $option > log.Allrun 2>&1)
    then
        pass "$direction: Allrun -coarse -carried${option:+ $option}"
    else
        fail "$direction: Allrun -coarse -carried${option:+ $option} (see" \
            "$slats/log.Allrun)"
        tail -20 "$slats/log.Allrun"
        continue
    fi
    if grep -q "^flap2 carried by flap1" "$slats/log.Allrun" &&
        grep -q "multiMotion" "$slats/log.moveDynamicMesh"
    then
        pass "$direction: flap2 carried (multiMotion in the run)"
    else
        fail "$direction: the run does not carry flap2"
    fi
    if grep -q "^Mesh OK\." "$slats/log.checkMesh.latestTime" 2> /dev/null &&
        grep -q "^Time = 40$" "$slats/log.checkMesh.latestTime"
    then
        pass "$direction: checkMesh at step 40: Mesh OK."
    else
        fail "$direction: checkMesh at step 40"
    fi
    if cmp -s "$dict" "$slats/../dynamicMeshDict.tutorial"
    then
        pass "$direction: the tutorial's dynamicMeshDict put back"
    else
        fail "$direction: the tutorial's dynamicMeshDict changed"
    fi

    # shellcheck disable=SC2086
    if PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
        "$slats" "$direction" $motions <<'PYEOF'
import math, sys
from foamPoints import read_points, patch_points, rotated
case, direction = sys.argv[1:3]
m = sys.argv[3:]
m = {m[k]: ((float(m[k + 1]), float(m[k + 2]), 0.0), float(m[k + 3]))
     for k in range(0, len(m), 4)}
sign = -1 if direction == 'up' else 1
z = (0, 0, 1)

def turn(x, name, t):
    """x turned about name's hinge by its omega (this direction) * t."""
    origin, omega = m[name]
    return rotated(x, z, math.degrees(sign*omega*t), origin)

def error(x0, x, pts, motion):
    return max(max(abs(u - v) for u, v in zip(motion(x0[i]), x[i]))
               for i in pts)

x0 = read_points(case + '/constant/polyMesh/points')
walls = {p: patch_points(case, p) for p in ('slat', 'main', 'flap1', 'flap2')}
xs = [x0[i][0] for p in walls.values() for i in p]
chord = max(xs) - min(xs)
tol = 1e-12*chord
ok = chord > 0.9 and all(len(p) > 20 for p in walls.values())
for t in (10, 20, 30, 40):
    x = read_points('%s/%d/polyMesh/points' % (case, t))
    carried = error(x0, x, walls['flap2'],
                    lambda p: turn(turn(p, 'f2own', t), 'f2carrier', t))
    reversed_ = error(x0, x, walls['flap2'],
                      lambda p: turn(turn(p, 'f2carrier', t), 'f2own', t))
    fixed = error(x0, x, walls['flap2'], lambda p: turn(p, 'flap2', t))
    others = max(error(x0, x, walls[p], lambda q, p=p: turn(q, p, t))
                 for p in ('slat', 'flap1'))
    main = error(x0, x, walls['main'], lambda p: p)
    print('  %s step %d: flap2 (%d points) against the composed motion'
          ' %.1e, the other order %.1e, the fixed hinge %.1e; slat and'
          ' flap1 %.1e, main %.1e (chord %.3f)'
          % (direction, t, len(walls['flap2']), carried, reversed_, fixed,
             others, main, chord))
    ok &= carried <= tol and others <= tol and main == 0
    if t == 40:
        ok &= reversed_ > 1e-3*chord and fixed > 1e-3*chord
sys.exit(0 if ok else 1)
PYEOF
    then
        pass "$direction: flap2 follows the composed motion, flap1 and" \
            "the slat their turns, main fixed (1e-12 of the chord)"
    else
        fail "$direction: point checks"
    fi
    [ "$direction" = down ] || continue

    # A restart from step 20 to 40, with the carried motion set in the
    # dictionary as Allrun sets it (Allrun put the tutorial's back)
    cp "$slats/40/polyMesh/points" "$slats/../points40.uninterrupted"
    if (
        cd "$slats" &&
        foamListTimes -rm -time '21:' &&
        foamDictionary -precision 17 constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/movingPatches/flap2 -set \
            "$(foamDictionary -precision 17 -entry flap2 -value \
                constant/flap2Carried)" &&
        foamDictionary system/controlDict -entry startFrom -set latestTime &&
        foamDictionary system/controlDict -entry endTime -set 40
    ) > /dev/null 2>&1 &&
        (cd "$slats" && moveDynamicMesh > log.restart 2>&1) &&
        [ -f "$slats/40/polyMesh/points" ]
    then
        pass "down: restart from step 20 to 40"
    else
        fail "down: restart from step 20 (see $slats/log.restart)"
        grep -A6 "FATAL" "$slats/log.restart" | head -10
    fi
    cp "$slats/../dynamicMeshDict.tutorial" "$dict"
    grep -q "^Time = 21$" "$slats/log.restart" &&
        ! grep -q "^Time = 20$" "$slats/log.restart" &&
        grep -q "rotation reach" "$slats/log.restart" \
        && pass "down: the restart began at 21, with the rotation reach" \
        || fail "down: the restart did not begin at 21 with rotationReach"
    if PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - \
        "$slats/../points40.uninterrupted" "$slats/40/polyMesh/points" \
        "$slats/constant/polyMesh/points" <<'PYEOF'
import sys
from foamPoints import read_points
a, b, x0 = (read_points(p) for p in sys.argv[1:4])
xs = [p[0] for p in x0]
extent = max(xs) - min(xs)
d = max(max(abs(u - v) for u, v in zip(p, q)) for p, q in zip(a, b))
moved = max(max(abs(u - v) for u, v in zip(p, q)) for p, q in zip(a, x0))
print('  down: restart against the uninterrupted run at step 40: %.1e'
      ' (%d points, largest displacement %.3f, extent %.3f)'
      % (d, len(a), moved, extent))
sys.exit(0 if len(a) == len(b) and d <= 1e-14*extent and moved > 0.005*extent
         else 1)
PYEOF
    then
        pass "down: the restart gives the uninterrupted run's points"
    else
        fail "down: the restart's points differ"
    fi
done

finish
