#!/bin/bash
#------------------------------------------------------------------------------
# A motion beyond what the settings can follow (plain RBF, Wendland C0 with a
# small support, the coarse leaf turned to 70 degrees) is never silent:
#   - checkMotion warn (default): a warning at every step whose mesh is
#     invalid, from the first step at which checkMesh fails;
#   - checkMotion stop: a FatalError at that same step, before the mesh is
#     moved, and no time directory written from then on;
#   - the message says where the worst invalid cell is: its volume ratio and
#     centre are those of the most shrunk cell of the written mesh (front
#     plane triangles, time before and at the first invalid step), its
#     distances to the leaf and the circle (in the plane) those of the
#     written points;
#   - a cell already invalid before the step (warn went on) is named as such,
#     not given a volume ratio against a non-positive volume;
#   - on 2 processors the stop message is the serial one, word for word.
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
parCase="$(freshCase sycamoreLeaf leafInvalidStopParallel)"

for c in "$warnCase" "$stopCase" "$parCase"
do
    (
        cd "$c" || exit 1
        setCase method rbf && setCase kernel WendlandC0 && setCase supportRadius 2
    ) || fail "could not edit $c"
done
(cd "$stopCase" && setCase checkMotion stop) || fail "could not set checkMotion"
(cd "$parCase" && setCase checkMotion stop) || fail "could not set checkMotion"
# every step written, for the check of where the worst cell is
foamDictionary "$warnCase/system/controlDict" -entry writeInterval -set 1 \
    >/dev/null || fail "could not set writeInterval"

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
# A cell invalid at the step before has no volume ratio: the message says so
# (it divided by VSMALL before, a garbage ratio or an overflow)
next="$(grep -m1 "at time $((first + 1)) the motion gives an invalid mesh" \
        "$warnCase/log.moveDynamicMesh")"
case "$next" in
    *"the worst cell (invalid before the step already)"*)
        pass "warn: at time $((first + 1)) the worst cell is one invalid before the step" ;;
    *) fail "warn: time $((first + 1)): '$next'" ;;
esac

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
# Where: the message's worst cell against the written meshes
worst="$(grep -m1 "at time $first the motion gives an invalid mesh" \
         "$warnCase/log.moveDynamicMesh")"
PYTHONPATH="$RBFQ_TOP/tutorials/sycamoreLeaf/study" /usr/bin/python3 - \
    "$warnCase" "$first" "$worst" <<'PYEOF' \
    && pass "where: the worst cell's volume ratio, centre and distances are those of the written mesh" \
    || fail "where: the message's worst cell is not the written mesh's"
import re, sys
import numpy as np
from leafStudy import Mesh2D, read_points
case, first, line = sys.argv[1], sys.argv[2], sys.argv[3]
m = re.search(r"the worst cell \(moved volume ([-0-9.e+]+) of its volume before"
              r" the step\) is centred at \(([-0-9.e+]+) ([-0-9.e+]+) [-0-9.e+]+\),"
              r" ([0-9.e+-]+) from moving patch leaf and ([0-9.e+-]+) from static"
              r" patch outer", line)
assert m, "no worst cell in: " + line
ratio, cx, cy, dleaf, douter = map(float, m.groups())
mesh = Mesh2D(case)
def plane(t):
    P = read_points("%s/%s/polyMesh/points" % (case, t))
    T = np.array(mesh.tri_faces)
    a, b, c = P[T[:, 0], :2], P[T[:, 1], :2], P[T[:, 2], :2]
    area = 0.5*((b - a)[:, 0]*(c - a)[:, 1] - (b - a)[:, 1]*(c - a)[:, 0])
    return P, area, (a + b + c)/3
P0, A0, _ = plane(int(first) - 1)
P1, A1, C1 = plane(first)
r = A1/A0
i = int(np.argmin(r))
print("  worst written cell: ratio %.4g at (%.4g %.4g); message: %.4g at (%.4g %.4g)"
      % (r[i], C1[i, 0], C1[i, 1], ratio, cx, cy))
assert r[i] < 0 and abs(r[i] - ratio) <= 2e-3*abs(ratio), "ratio"
assert np.hypot(C1[i, 0] - cx, C1[i, 1] - cy) < 1e-3, "centre"
# the distances: to the patches' moved points, in the plane
c = np.array([cx, cy])
def patch_dist(name):
    s, n = mesh.patches[name]
    from leafStudy import read_faces
    faces = read_faces(case + "/constant/polyMesh/faces")
    pts = sorted({p for f in faces[s:s + n] for p in f})
    return float(np.sqrt(((P1[pts, :2] - c)**2).sum(axis=1)).min())
for name, d in (("leaf", dleaf), ("outer", douter)):
    e = patch_dist(name)
    print("  distance to %s: %.4g written, %.3g in the message" % (name, e, d))
    assert abs(e - d) <= 6e-3*d, name
PYEOF

# 2 processors: the same message
(cd "$parCase" && ./Allrun -coarse -parallel -angle 70 > log.Allrun 2>&1) \
    && fail "stop, 2 processors: Allrun succeeded"
serialMsg="$(grep -h -m1 "the motion gives an invalid mesh" "$log")"
# (a parallel FatalError's lines begin with the processors' numbers)
parMsg="$(grep -h -m1 "the motion gives an invalid mesh" "$parCase"/log.moveDynamicMesh* \
          | sed 's/^\(\[[0-9]*\] \)*//')"
if [ -n "$serialMsg" ] && [ "$serialMsg" = "$parMsg" ]
then
    pass "stop, 2 processors: the serial message"
else
    fail "stop, 2 processors: '$parMsg' is not the serial '$serialMsg'"
fi

last="$(cd "$stopCase" && foamListTimes -latestTime 2>/dev/null | tail -1)"
if [ -n "$last" ] && [ "$last" -lt "$first" ]
then
    pass "stop: last time written $last < $first"
else
    fail "stop: a time at or after $first was written (latest: '$last')"
fi

finish
