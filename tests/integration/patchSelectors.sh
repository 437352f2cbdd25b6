#!/bin/bash
#------------------------------------------------------------------------------
# movingPatches and staticPatches take what OpenFOAM's own patch lists take:
# patch names, patch groups and quoted regular expressions. On the coarse
# sycamore leaf (hybrid, the tutorial's settings), 5 steps of 1 degree:
#   - the literal dictionary (movingPatches { leaf {...} }, staticPatches
#     (outer));
#   - patterns: movingPatches { "le.*" {...} } with staticPatches (".*"),
#     which takes in the moving leaf (it stays moving) and the empty front
#     and back (left out as constraint patches);
#   - a group: the leaf put in the group "body" in polyMesh/boundary,
#     movingPatches { body {...} } and no staticPatches (the default);
# give the same points at 5, to the bit, and the log names the leaf as the
# moving patch and the circle as the static one in each.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

mesh="$(leafMeshCase selectorMesh 3)" \
    && pass "leaf mesh (-meshScale 3)" || { fail "leaf mesh (see $RBFQ_TEST_DIR/selectorMesh)"; finish; }

# selectorCase name: a copy of the mesh case, to run 5 steps
selectorCase()
{
    local dir
    dir="$(copyCase "$mesh" "$1")" || { fail "could not copy $mesh"; return 1; }
    foamDictionary "$dir/system/controlDict" -entry endTime -set 5 >/dev/null \
        || { fail "could not set up $dir"; return 1; }
    echo "$dir"
}

literal="$(selectorCase selectorLiteral)" || finish
pattern="$(selectorCase selectorPattern)" || finish
group="$(selectorCase selectorGroup)" || finish

# Rename the leaf's entry of movingPatches: renameMoving dir newKey
renameMoving()
{
    /usr/bin/python3 - "$1/constant/dynamicMeshDict" "$2" <<'PYEOF'
import re, sys
path, key = sys.argv[1], sys.argv[2]
text = open(path).read()
new, n = re.subn(r'(movingPatches\s*\{\s*)leaf(\s*\{)', r'\g<1>' + key + r'\2', text)
assert n == 1, 'no leaf entry in movingPatches'
open(path, 'w').write(new)
PYEOF
}

d=constant/dynamicMeshDict
renameMoving "$pattern" '"le.*"' \
&& foamDictionary -precision 17 "$pattern/$d" -entry rbfQuaternionCoeffs/staticPatches \
       -set '(".*")' >/dev/null \
|| fail "could not write the patterns"

# The leaf in the group "body"
/usr/bin/python3 - "$group/constant/polyMesh/boundary" <<'PYEOF' || fail "could not group the leaf"
import re, sys
path = sys.argv[1]
text = open(path).read()
new, n = re.subn(r'(\n\s*leaf\s*\{\s*\n\s*type\s+wall;)',
                 r'\1\n        inGroups        List<word> 1(body);', text)
assert n == 1, 'no leaf patch'
open(path, 'w').write(new)
PYEOF
renameMoving "$group" body \
&& foamDictionary -precision 17 "$group/$d" -entry rbfQuaternionCoeffs/staticPatches \
       -remove >/dev/null \
|| fail "could not select the group"

for c in "$literal" "$pattern" "$group"
do
    name="${c##*/}"
    if (cd "$c" && moveDynamicMesh > log.moveDynamicMesh 2>&1) && [ -f "$c/5/polyMesh/points" ]
    then
        pass "$name: 5 steps"
    else
        fail "$name: moveDynamicMesh (see $c/log.moveDynamicMesh)"
        grep -A6 "FOAM FATAL" "$c/log.moveDynamicMesh" | head -8
    fi
done

set_up="$(grep -m1 "moving patches" "$literal/log.moveDynamicMesh")"
for c in "$pattern" "$group"
do
    name="${c##*/}"
    if cmp -s "$literal/5/polyMesh/points" "$c/5/polyMesh/points"
    then
        pass "$name: the literal dictionary's points at 5, to the bit"
    else
        fail "$name: the points at 5 differ from the literal dictionary's"
    fi
    if [ -n "$set_up" ] && [ "$(grep -m1 "moving patches" "$c/log.moveDynamicMesh")" = "$set_up" ]
    then
        pass "$name: the same patches in the log: ${set_up#*rbfQuaternion: }"
    else
        fail "$name: the log's patches differ: '$(grep -m1 "moving patches" "$c/log.moveDynamicMesh")'"
    fi
done

finish
