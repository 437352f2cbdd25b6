#!/bin/bash
#------------------------------------------------------------------------------
# Benchmark: time per step of the rbfQuaternion solver on the sycamore leaf,
# for several mesh sizes, rbf against hybrid and rigidMotionRbf, serial
# against 2 processors.
# All runs are made side by side in one invocation, so the ratios compare
# like with like on a shared machine (absolute times are noisy).
#
# Usage
#     tests/benchmarks/leafStepTime.sh [meshScale ...]   (default: 2 1 0.6)
#
# Prints a table and writes it to build/benchmarks/leafStepTime.md.
# Not part of tests/Alltest (timings are not assertions).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/../integration/testFunctions"

scales=("$@")
[ "${#scales[@]}" -gt 0 ] || scales=(2 1 0.6)
out="$RBFQ_TOP/build/benchmarks"
mkdir -p "$out"
table="$out/leafStepTime.md"
steps=10

# run caseName meshScale method [-parallel]  -> prints the log's averages
run()
{
    local name="$1" scale="$2" method="$3" par="${4:-}"
    local dir
    dir="$(freshCase sycamoreLeaf "bench_$name")"
    (
        cd "$dir" || exit 1
        foamDictionary constant/dynamicMeshDict \
            -entry rbfQuaternionCoeffs/method -set "$method" >/dev/null
        # shellcheck disable=SC2086
        ./Allrun -meshScale "$scale" -angle "$steps" $par > log.Allrun 2>&1
    ) || { echo "| $name | failed (see $dir/log.Allrun) |" ; return; }
    /usr/bin/python3 - "$dir/log.moveDynamicMesh" "$name" "$scale" "$method" "${par:--}" <<'PYEOF'
import re, sys
log, name, scale, method, par = sys.argv[1:]
txt = open(log).read()
setup = re.search(r'set-up: (\d+) centres.*?(\d+) positions evaluated.*?set-up time ([0-9.eE+-]+) s', txt)
steps = re.findall(r'step \d+ time \S+: solve ([0-9.eE+-]+) s, evaluate ([0-9.eE+-]+) s, blend ([0-9.eE+-]+) s, total ([0-9.eE+-]+) s', txt)
vals = [list(map(float, s)) for s in steps[1:]]   # the first step warms up
avg = [sum(v[i] for v in vals)/len(vals) for i in range(4)]
print('| %s | %s | %s | %s | %s | %s | %.3g | %.3g | %.3g | %.3g |' % (
    scale, method, par.replace('-parallel', '2 procs').replace('-', '1 proc'),
    setup.group(1), setup.group(2), setup.group(3), avg[0], avg[1], avg[2], avg[3]))
PYEOF
}

{
    echo "# Time per step, sycamore leaf, $(date -u +%Y-%m-%d), $(nproc) cores"
    echo
    echo "Averages over steps 2 to $steps (seconds). positions: points evaluated (one per 2D column)."
    echo
    echo "| meshScale | method | processors | centres | positions | set-up | solve | evaluate | blend | total |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    for s in "${scales[@]}"
    do
        run "rbf_$s" "$s" rbf
        run "hybrid_$s" "$s" hybrid
        run "rigidMotionRbf_$s" "$s" rigidMotionRbf
    done
    mid="${scales[$(( ${#scales[@]} / 2 ))]}"
    run "hybrid_par_$mid" "$mid" hybrid -parallel
    run "rigidMotionRbf_par_$mid" "$mid" rigidMotionRbf -parallel
} | tee "$table"
echo "written: $table"
