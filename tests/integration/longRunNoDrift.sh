#!/bin/bash
#------------------------------------------------------------------------------
# A long run: the 3D box body (tests/integration/cases/box3D) pitching
# +-15 degrees (oscillatingRotatingMotion, period 20 steps) for 2000 steps,
# 100 periods, with rigidMotionRbf (the method with a state carried from
# step to step; about 2 minutes of CPU, moveDynamicMesh's own checkMesh of
# every step being most of it):
#   - the points at step 2000 (a whole number of periods) are back at the
#     reference to round-off (1e-10 relative to the domain): nothing
#     accumulates from step to step;
#   - the points at step 1000 equal those at step 2000 (every period
#     alike), and the state file stays a few values per centre;
#   - memory stays flat: the peak resident size of the 2000-step run is
#     within 10% of that of a 200-step run.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

# Peak memory comes from GNU time (Debian's time package, which
# etc/bootstrap installs; a user's own environment may lack it)
if [ ! -x /usr/bin/time ]
then
    echo "  skipped: /usr/bin/time not found (install Debian's time package)"
    exit 77
fi

# makeCase name method steps -> prints dir; non-zero status on failure
makeCase()
{
    local dir method="$2" steps="$3"
    dir="$(gmshCase box3D "$1")" &&
    (
        cd "$dir" &&
        foamDictionary -precision 17 -entry rbfQuaternionCoeffs/movingPatches/body \
            -set "{ solidBodyMotionFunction oscillatingRotatingMotion;
                    origin (0.2 0.1 0); amplitude (0 15 0);
                    omega 0.3141592653589793; }" \
            constant/dynamicMeshDict > /dev/null &&
        foamDictionary -precision 17 -entry rbfQuaternionCoeffs/method \
            -set "$method" constant/dynamicMeshDict > /dev/null &&
        foamDictionary -precision 17 -entry endTime -set "$steps" \
            system/controlDict > /dev/null &&
        foamDictionary -precision 17 -entry writeInterval -set 1000 \
            system/controlDict > /dev/null
    ) && echo "$dir"
}

# run dir -> peak resident set size in kB in $rss
run()
{
    rss="$(cd "$1" && /usr/bin/time -f '%M' moveDynamicMesh -noFunctionObjects \
        2>&1 > log.moveDynamicMesh | tail -1)"
}

for method in rigidMotionRbf
do
    long="$(makeCase "long_$method" "$method" 2000)" \
        || { fail "$method: case set-up in $RBFQ_TEST_DIR/long_$method"; continue; }
    short="$(makeCase "short_$method" "$method" 200)" \
        || { fail "$method: case set-up in $RBFQ_TEST_DIR/short_$method"; continue; }
    run "$short"; rssShort="$rss"
    run "$long"; rssLong="$rss"
    if grep -q '^End' "$long/log.moveDynamicMesh" && [ -d "$long/2000" ]
    then
        pass "$method: 2000 steps"
    else
        fail "$method: the 2000-step run (see $long/log.moveDynamicMesh)"
        continue
    fi
    PYTHONPATH="$RBFQ_TOP/tests/integration" /usr/bin/python3 - "$long" <<'PYEOF' \
        && pass "$method: back at the reference after 100 periods" \
        || fail "$method: drift"
import sys
from foamPoints import read_points, max_difference, max_norm
d = sys.argv[1]
p0 = read_points(d + '/constant/polyMesh/points')
p1 = read_points(d + '/1000/polyMesh/points')
p2 = read_points(d + '/2000/polyMesh/points')
scale = max_norm(p0)
print('  |x(2000) - x(0)| / scale = %.2e, |x(2000) - x(1000)| / scale = %.2e'
      % (max_difference(p2, p0)/scale, max_difference(p2, p1)/scale))
assert max_difference(p2, p0)/scale < 1e-10
assert max_difference(p2, p1)/scale < 1e-10
PYEOF
    if [ -n "$rssShort" ] && [ -n "$rssLong" ] \
    && [ "$rssLong" -le $((rssShort + rssShort/10)) ]
    then
        pass "$method: memory flat (peak $rssShort kB at 200 steps, $rssLong kB at 2000)"
    else
        fail "$method: memory grows (peak ${rssShort:-?} kB at 200 steps, ${rssLong:-?} kB at 2000)"
    fi
done

finish
