#!/bin/bash
#------------------------------------------------------------------------------
# The leaf study (tutorials/sycamoreLeaf/Allstudy) in its quick form: coarse
# mesh, a subset of the thesis's settings, up to 30 degrees.  Checks:
#   - ./Allstudy -quick ends with status 0 (its time is printed, not
#     checked: speed belongs in tests/benchmarks);
#   - the table has its rows: inverse quadratic eps 1 (refused by the library
#     with its message, then the nearest settings that solve, labelled as
#     such; or solved as stated), Wendland C2, the hybrid, the Laplacian
#     baseline, the thesis's figures beneath its settings;
#   - every f_ss triple in the table is in [0, 1], and the hybrid's row at 30
#     degrees is the function object's own row (generated, not typed);
#   - the two pictures exist and are PNG files; doc/ is left alone.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

case="$(freshCase sycamoreLeaf leafStudyQuick)"
cd "$case" || exit 1
rm -rf study/cases study/results        # runs copied from the source tree

t0=$SECONDS
if ./Allstudy -quick > log.Allstudy 2>&1
then
    pass "Allstudy -quick ran ($((SECONDS - t0)) s)"
else
    fail "Allstudy -quick failed (see $case/log.Allstudy)"
    tail -20 log.Allstudy
    finish
fi

table=study/results/table.md
if [ -s "$table" ]
then
    pass "table written: $table"
else
    fail "no table"; finish
fi

# The rows
missing=""
for row in \
    "| RBF, inverse quadratic, eps 1" \
    "| RBF, Wendland C2, Rs 11 |" \
    "| Hybrid (hybridBlend thesis), Wendland C2 Rs 11, Gaussian weight eps 1 |" \
    "| OpenFOAM displacementLaplacian, diffusivity " \
    "| ↳ *thesis, Table 5.1" \
    "| ↳ *thesis, Table 5.6" \
    "| ↳ *thesis, Table 5.8"
do
    grep -qF -- "$row" "$table" || missing="$missing [$row]"
done
[ -z "$missing" ] && pass "the expected rows" || fail "rows missing:$missing"

# Inverse quadratic eps 1: refused with the library's message and followed
# by labelled nearest settings, or solved as stated
if grep -qF "not solvable as stated" "$table"
then
    if grep -F "| RBF, inverse quadratic, eps 1 —" "$table" \
        | grep -q "condition number" \
    && grep -qF "(nearest that solves)" "$table" \
    && grep -qF "(nearest shape parameter that solves)" "$table"
    then
        pass "inverse quadratic eps 1: the library's message, then the nearest settings that solve"
    else
        fail "inverse quadratic eps 1 refused without message or fallbacks"
    fi
else
    grep -E "^\| RBF, inverse quadratic, eps 1 \|" "$table" | grep -q "[0-9]\.[0-9]" \
        && pass "inverse quadratic eps 1 solved as stated" \
        || fail "inverse quadratic eps 1: neither refused nor solved"
fi

# Every mean / std / min triple in [0, 1]; at least one per solved run and angle
if grep -oE "[-0-9.e+]+ / [-0-9.e+]+ / [-0-9.e+]+" "$table" | awk -F' / ' '
    { n++; for (i = 1; i <= 3; i++) if (!($i >= 0 && $i <= 1)) bad++ }
    END { print "  " n " triples"; exit !(n >= 16 && bad == 0) }'
then
    pass "every f_ss figure in [0, 1]"
else
    fail "f_ss figures outside [0, 1] or too few"
fi

# The hybrid's cell at 30 degrees is the function object's row at time 30
dat=study/cases/hyb-g1/postProcessing/quality/0/meshQualityMetrics.dat
expected="$(awk '!/^#/ && $1 == 30 { printf "%.3f / %.3f / %.3f", $4, $5, $6 }' "$dat" 2>/dev/null)"
row="$(grep -F "| Hybrid (hybridBlend thesis), Wendland C2 Rs 11, Gaussian weight eps 1 |" "$table" | head -1)"
if [ -n "$expected" ] && [ "$(echo "$row" | awk -F' \\| ' '{ print $3 }')" = "$expected" ]
then
    pass "hybrid at 30 degrees = the function object's row ($expected)"
else
    fail "hybrid at 30 degrees: table '$row', function object '$expected'"
fi

# The pictures
for png in study/results/quality_vs_angle.png study/results/fss_rbf_vs_hybrid.png
do
    if [ -s "$png" ] && [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
        && [ "$(stat -c %s "$png")" -gt 20000 ]
    then
        pass "$png ($(stat -c %s "$png") bytes)"
    else
        fail "$png missing, empty or not a PNG"
    fi
done

grep -q "Copied to doc/" log.Allstudy && fail "-quick wrote doc/" \
    || pass "-quick leaves doc/ alone"

finish
