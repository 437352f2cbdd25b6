#!/bin/bash
#------------------------------------------------------------------------------
# The motion solver inside a flow solver: pimpleFoam on the coarse leaf
# (laminar, closed domain, the leaf turning 10 degrees per unit time), five
# steps.  The run completes, every step logs the solver's line, the mesh
# moved by the rotation and checkMesh on the last time is clean.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

case="$(freshCase sycamoreLeaf leafPimple)"
cd "$case" || exit 1

# The mesh from the tutorial, then the flow set-up over it
./Allrun -coarse -angle 1 > log.Allrun 2>&1 || { fail "mesh (see $case/log.Allrun)"; finish; }
rm -rf 0 1 log.moveDynamicMesh log.checkMesh*
cp -r "$RBFQ_TOP"/tests/integration/cases/leafPimple/. .
mkdir -p 0 && cp 0.orig/* 0/
foamDictionary constant/dynamicMeshDict -precision 17 \
    -entry rbfQuaternionCoeffs/movingPatches/leaf/omega \
    -set 0.17453292519943295 >/dev/null || fail "could not set omega"

if pimpleFoam > log.pimpleFoam 2>&1
then
    pass "pimpleFoam ran 5 steps with the rbfQuaternion mesh motion"
else
    fail "pimpleFoam (see $case/log.pimpleFoam)"; grep -A8 "FATAL" log.pimpleFoam | head -10
fi
n="$(grep -c "rbfQuaternion: step" log.pimpleFoam)"
[ "$n" -eq 5 ] && pass "5 motion-solver log lines" || fail "$n motion-solver log lines, expected 5"
grep -q "max boundary displacement 0.0[0-9]" log.pimpleFoam \
    && pass "the leaf moved" || fail "no boundary displacement logged"
checkMesh -latestTime > log.checkMesh.pimple 2>&1
grep -q "Mesh OK." log.checkMesh.pimple && pass "checkMesh clean after the flow run" \
    || fail "checkMesh after the flow run"

finish
