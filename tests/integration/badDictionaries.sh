#!/bin/bash
#------------------------------------------------------------------------------
# Broken dynamicMeshDicts, one per error class: each run must stop with a
# FOAM FATAL error whose message names the problem (and, for names, lists
# the valid choices), exit non-zero, and write no time directory.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

case="$(freshCase sycamoreLeaf leafBadDicts)"
cd "$case" || exit 1

# The mesh, and one good step to show the case itself is fine
if ./Allrun -coarse -angle 1 > log.Allrun 2>&1
then
    pass "good dictionary runs"
else
    fail "good dictionary run (see $case/log.Allrun)"; tail -20 log.Allrun; finish
fi
cp constant/dynamicMeshDict dynamicMeshDict.good
coeffs=rbfQuaternionCoeffs

# badCase name "expected message (grep -E)" "entry|-set|value" "entry|-remove" ...
badCase()
{
    local name="$1" expect="$2"
    shift 2
    cp dynamicMeshDict.good constant/dynamicMeshDict
    rm -rf 1 processor*
    while [ "$#" -gt 0 ]
    do
        local entry op value
        IFS='|' read -r entry op value <<< "$1"
        if [ -n "$value" ]
        then
            foamDictionary constant/dynamicMeshDict -entry "$coeffs/$entry" \
                "$op" "$value" >/dev/null 2>&1
        else
            foamDictionary constant/dynamicMeshDict -entry "$coeffs/$entry" \
                "$op" >/dev/null 2>&1
        fi || { fail "$name: could not edit the dictionary ($1)"; return; }
        shift
    done
    moveDynamicMesh > "log.bad.$name" 2>&1
    local rc=$?
    if [ "$rc" -eq 0 ]
    then
        fail "$name: exit code 0"
    elif ! grep -q "FOAM FATAL" "log.bad.$name"
    then
        fail "$name: no FOAM FATAL error (rc $rc)"; tail -5 "log.bad.$name"
    elif ! grep -Eq "$expect" "log.bad.$name"
    then
        fail "$name: message lacks /$expect/"; grep -A8 "FOAM FATAL" "log.bad.$name"
    elif [ -d 1 ]
    then
        fail "$name: a time directory was written"
    else
        pass "$name: $(grep -Eo "$expect" "log.bad.$name" | head -1)"
    fi
}

badCase unknownKernel "Unknown kernel 'WendlandC3'.*|Valid choices for kernel.*WendlandC2" \
    "kernel|-set|WendlandC3"
grep -q "WendlandC2" log.bad.unknownKernel && grep -q "inverseQuadratic" log.bad.unknownKernel \
    && pass "unknownKernel lists the valid kernels" || fail "unknownKernel: valid kernels not listed"

badCase unknownWeight "Unknown weight 'gauss'" \
    "weight|-set|gauss"
grep -q "Gaussian" log.bad.unknownWeight && grep -q "WendlandC0" log.bad.unknownWeight \
    && pass "unknownWeight lists the valid weights" || fail "unknownWeight: valid weights not listed"

badCase unknownMethod "Unknown method 'quaternion'" \
    "method|-set|quaternion"

badCase unknownStaticPatch "unknown patch 'wing' in 'staticPatches'" \
    "staticPatches|-set|(outer wing)"
grep -q "leaf" log.bad.unknownStaticPatch && pass "unknown patch lists the patches" \
    || fail "unknown patch: patches not listed"

badCase unknownMovingPatch "unknown patch 'wing' in 'movingPatches'" \
    "movingPatches|-set|(wing)"

badCase unmatchedPattern "unknown patch 'wing.\*' in 'movingPatches'" \
    'movingPatches|-set|("wing.*")'
grep -q "Patch groups:" log.bad.unmatchedPattern && pass "unmatchedPattern lists the groups" \
    || fail "unmatchedPattern: groups not listed"

# A patch that two entries of movingPatches select: two motions
cp dynamicMeshDict.good constant/dynamicMeshDict
/usr/bin/python3 - constant/dynamicMeshDict <<'PYEOF' || fail "twoMotions: could not edit the dictionary"
import re, sys
text = open(sys.argv[1]).read()
new, n = re.subn(r'(movingPatches\s*\{)', r'\1\n        "l.*" {}', text)
assert n == 1
open(sys.argv[1], 'w').write(new)
PYEOF
rm -rf 1
if moveDynamicMesh > log.bad.twoMotions 2>&1
then
    fail "twoMotions: exit code 0"
elif grep -q "FOAM FATAL IO ERROR" log.bad.twoMotions \
  && grep -q "patch 'leaf' is selected by both 'l.\*' and 'leaf'" log.bad.twoMotions \
  && [ ! -d 1 ]
then
    pass "twoMotions: patch 'leaf' is selected by both 'l.*' and 'leaf'"
else
    fail "twoMotions: no such error"; grep -A6 "FOAM FATAL" log.bad.twoMotions | head -8
fi

# kernel and supportRadius have defaults (minimalDictionary.sh); a global
# kernel's shapeParameter has none
badCase missingShapeParameter "shapeParameter.*not found|not found.*shapeParameter" \
    "kernel|-set|inverseMultiquadric" \
    "supportRadius|-remove"

badCase missingMovingPatches "'movingPatches' is missing" \
    "movingPatches|-remove"

badCase misspelledKeyword "unknown keyword 'supportRadus'" \
    "supportRadus|-add|11"

badCase negativeRadius "supportRadius" \
    "supportRadius|-set|-2"
grep -Eq "positive|> 0|must be" log.bad.negativeRadius && pass "negativeRadius says it must be positive" \
    || fail "negativeRadius: no 'positive' in the message"

badCase zeroShape "shapeParameter" \
    "kernel|-set|inverseMultiquadric" \
    "supportRadius|-remove" \
    "shapeParameter|-add|0"

badCase negativeWeightShape "weightShapeParameter" \
    "weightShapeParameter|-set|-1"

badCase negativeEvaluationCache "evaluationCache \\(MiB\\) must be >= 0" \
    "evaluationCache|-add|-1"

badCase shapeRepairQuality "shapeRepair keyword 'minQuality' must lie between 0 and 1" \
    "shapeRepair|-add|{ minQuality 1.5; }"

badCase shapeRepairKeyword "unknown keyword 'layer' in shapeRepair.*|Valid keywords.*maxCells" \
    "shapeRepair|-add|{ layer 2; }"

badCase shapeRepairNotDict "'shapeRepair' must be a dictionary" \
    "shapeRepair|-add|on"

badCase singularSystem "condition" \
    "kernel|-set|Gaussian" \
    "supportRadius|-remove" \
    "shapeParameter|-add|0.001"
grep -q "Gaussian" log.bad.singularSystem && grep -q "regularization" log.bad.singularSystem \
    && grep -q "The mesh has not been moved" log.bad.singularSystem \
    && pass "singularSystem names the kernel and the remedies" \
    || fail "singularSystem: kernel or remedies missing"

badCase negativeRotationTaper "rotationTaper must be >= 0" \
    "method|-set|rigidMotionRbf" \
    "rotationTaper|-add|-0.1"

badCase unknownMotionFunction "solidBodyMotionFunction|Unknown" \
    "movingPatches/leaf/solidBodyMotionFunction|-set|spinningMotion"

# A moving patch whose motion should come from pointDisplacement, but whose
# condition there sets none
cp 0/pointDisplacement pointDisplacement.good
foamDictionary 0/pointDisplacement -entry boundaryField/leaf/type \
    -set zeroGradient >/dev/null 2>&1
badCase motionlessCondition "condition in pointDisplacement is 'zeroGradient'" \
    "movingPatches|-set|(leaf)"
cp pointDisplacement.good 0/pointDisplacement

badCase unknownHybridBlend "Unknown hybridBlend 'gapaware'" \
    "hybridBlend|-add|gapaware"
grep "Valid choices for hybridBlend" log.bad.unknownHybridBlend | grep -qw gapAware \
    && grep "Valid choices for hybridBlend" log.bad.unknownHybridBlend | grep -qw thesis \
    && pass "unknownHybridBlend lists gapAware and thesis" \
    || fail "unknownHybridBlend: gapAware and thesis not listed"

badCase unknownMethodChoices "Unknown method 'rigidMotion'" \
    "method|-set|rigidMotion"
methods="$(grep "Valid choices for method" log.bad.unknownMethodChoices)"
grep -qw rbf <<< "$methods" && grep -qw hybrid <<< "$methods" \
    && grep -qw rigidMotionRbf <<< "$methods" \
    && pass "unknownMethodChoices lists rbf, hybrid and rigidMotionRbf" \
    || fail "unknownMethodChoices: rbf, hybrid, rigidMotionRbf not all listed"

cp dynamicMeshDict.good constant/dynamicMeshDict
finish
