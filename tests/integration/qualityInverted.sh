#!/bin/bash
#------------------------------------------------------------------------------
# The meshQualityMetrics function object's inverted-cell count agrees with
# checkMesh's "Zero or negative cell volume detected for N cells" on
# deliberately inverted meshes: tiny cases made here (blockMesh hexahedra,
# a one-cell-thick 2D blockMesh case, and, when gmsh is installed, a gmsh
# tetrahedral mesh and its polyDualMesh polyhedra), deformed with python3
# into time 1 (interior points moved far at random) and time 2 (a slab of
# the mesh mirrored: cells turned inside out, and tangled ones across the
# mirror plane); then at each time
#     checkMesh -time T      and      postProcess (the function object)
# must report the same, non-zero, number.  The undeformed mesh (time 0)
# must have none.  The wrongly oriented face pyramids too: checkMesh's
# "Error in face pyramids: N faces are incorrectly oriented" is the
# function object's wrongPyramids at every time.
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"
# shellcheck disable=SC1091
. "$(dirname "$0")/qualityFunctions"

top="$RBFQ_TEST_DIR/qualityInverted"
rm -rf "$top"; mkdir -p "$top"

# Case files shared by all cases: controlDict with the function object
writeSystem()
{
    mkdir -p system constant 0
    writeQualityControlDict postProcess 1 1 1 12 <<'EOF'
        writeFields     true;
EOF
    writeFvFiles
}

# Hexahedra on [0,1]^3 (3D) or a one-cell-thick square (2D)
writeBlockMesh()
{
    local nz="$1" z="$2" front="$3"
    writeHexBlockMesh \
        "(0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 $z) (1 0 $z) (1 1 $z) (0 1 $z)" \
        "(6 6 $nz) simpleGrading (1 1 1)" "$front"
}

# Deform the mesh of constant/polyMesh into <time>/polyMesh/points:
#   <time> random <planar> <seed> <n> <amplitude>: move n interior points at
#       random (planar: in x-y only, the points above each other together)
#   <time> mirror <planar> <x0>: reflect the points with x < x0 about the
#       plane x = x0: the cells there turn inside out, those across tangle
perturb()
{
    python3 - "$@" <<'EOF'
import os, random, re, sys
time, mode, planar = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
text = open("constant/polyMesh/points").read()
head, _, body = text.partition("\n(\n")
body, _, tail = body.rpartition("\n)\n")
pts = [list(map(float, re.findall(r"[-+0-9.eE]+", l))) for l in
       body.strip().splitlines()]
if mode == "mirror":
    x0 = float(sys.argv[4])
    for p in pts:
        if p[0] < x0:
            p[0] = 2 * x0 - p[0]
else:
    seed, n_move, amp = int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6])
    lo = [min(p[d] for p in pts) for d in range(3)]
    hi = [max(p[d] for p in pts) for d in range(3)]
    eps = 1e-9
    dims = 2 if planar else 3
    cand = [i for i, p in enumerate(pts)
            if all(lo[d] + eps < p[d] < hi[d] - eps for d in range(dims))]
    rng = random.Random(seed)
    if planar:
        cols = {}
        for i in cand:
            key = (round(pts[i][0], 9), round(pts[i][1], 9))
            cols.setdefault(key, []).append(i)
        keys = sorted(cols)
        for k in rng.sample(keys, min(n_move, len(keys))):
            dx, dy = rng.uniform(-amp, amp), rng.uniform(-amp, amp)
            for i in cols[k]:
                pts[i][0] += dx
                pts[i][1] += dy
    else:
        for i in rng.sample(cand, min(n_move, len(cand))):
            for d in range(3):
                pts[i][d] += rng.uniform(-amp, amp)
os.makedirs(time + "/polyMesh", exist_ok=True)
with open(time + "/polyMesh/points", "w") as f:
    f.write(re.sub(r'location\s+"[^"]*";', 'location    "%s/polyMesh";' % time,
                   head) + "\n(\n")
    for p in pts:
        f.write("(%.12g %.12g %.12g)\n" % tuple(p))
    f.write(")\n" + tail)
EOF
}

# checkMesh's count of zero or negative cell volumes at a time
checkMeshCount()
{
    checkMesh -time "$1" > "log.checkMesh.$1" 2>&1
    # "... detected for N cells." or "... Number of negative volume cells: N"
    local n
    n="$(sed -n \
        -e 's/.*Zero or negative cell volume detected for \([0-9]*\) cells.*/\1/p' \
        -e 's/.*Number of negative volume cells: \([0-9]*\).*/\1/p' \
        "log.checkMesh.$1" | head -1)"
    echo "${n:-0}"
}

# The function object's inverted count at a time (column 7 of the table)
functionObjectCount()
{
    awk -v t="$1" '!/^#/ && $1 == t { n = $7 } END { print (n == "" ? "none" : n) }' \
        postProcessing/quality/0/meshQualityMetrics.dat
}

# checkMesh's count of wrongly oriented face pyramids at a time (after
# checkMeshCount has run there)
checkMeshPyramids()
{
    local n
    n="$(sed -n 's/.*Error in face pyramids: \([0-9]*\) faces.*/\1/p' \
        "log.checkMesh.$1" | head -1)"
    echo "${n:-0}"
}

# The function object's wrongPyramids at a time (by the column's name)
functionObjectPyramids()
{
    awk -v t="$1" '
        /^#/ { sub(/^#/, ""); if ($1 == "Time") for (i = 1; i <= NF; i++) col[$i] = i; next }
        $1 == t { n = $(col["wrongPyramids"]) }
        END { print (n == "" ? "none" : n) }' \
        postProcessing/quality/0/meshQualityMetrics.dat
}

# Run one case: its mesh in constant/polyMesh, deformed ones in 1 and 2
compareCounts()
{
    local name="$1"
    rm -rf postProcessing
    if ! postProcess -time '0:2' > log.postProcess 2>&1
    then
        fail "$name: postProcess failed (see $PWD/log.postProcess)"
        tail -20 log.postProcess
        return
    fi
    local c f t
    c="$(checkMeshCount 0)"; f="$(functionObjectCount 0)"
    if [ "$c" = 0 ] && [ "$f" = 0 ]
    then
        pass "$name: undeformed mesh: no inverted cell"
    else
        fail "$name: undeformed mesh: checkMesh $c, function object $f"
    fi
    for t in 1 2
    do
        c="$(checkMeshCount $t)"; f="$(functionObjectCount $t)"
        if [ "$c" -gt 0 ] 2>/dev/null && [ "$f" = "$c" ]
        then
            pass "$name: deformed mesh $t: $f inverted cells, as checkMesh"
        else
            fail "$name: deformed mesh $t: checkMesh $c, function object $f (see $PWD)"
        fi
        c="$(checkMeshPyramids $t)"; f="$(functionObjectPyramids $t)"
        if [ "$c" -gt 0 ] 2>/dev/null && [ "$f" = "$c" ]
        then
            pass "$name: deformed mesh $t: $f wrong face pyramids, as checkMesh"
        else
            fail "$name: deformed mesh $t: wrong face pyramids: checkMesh $c," \
                "function object $f (see $PWD)"
        fi
    done
    if [ -f 1/fSizeShape ] && [ -f 1/fShape ] && [ -f 1/fSize ]
    then
        pass "$name: fields written"
    else
        fail "$name: fields fSize, fShape, fSizeShape not written to 1/"
    fi
}

# Deform the case's mesh at random into time 1 and mirrored about x = 0.35
# into time 2, and compare the counts:
#   deformAndCompare name planar seed n amplitude
deformAndCompare()
{
    perturb 1 random "$2" "$3" "$4" "$5"
    perturb 2 mirror "$2" 0.35
    compareCounts "$1"
}

# A blockMesh case: blockCase name dir nz z frontType planar seed n amplitude
blockCase()
{
    mkdir -p "$2" && cd "$2" || exit 1
    writeSystem; writeBlockMesh "$3" "$4" "$5"
    blockMesh > log.blockMesh 2>&1 || { fail "$1: blockMesh"; finish; }
    deformAndCompare "$1" "$6" "$7" "$8" "$9"
}

# 3D hexahedra
blockCase "hexahedra" "$top/hex" 6 1 patch 0 1 12 0.25

# 2D quadrilaterals, one cell thick
blockCase "2D quadrilaterals" "$top/quad2D" 1 0.1 empty 1 2 6 0.3
if grep -q "2D: 36 through their in-plane faces" log.postProcess
then
    pass "2D quadrilaterals: measured through the in-plane faces"
else
    fail "2D quadrilaterals: not measured as 2D (see $PWD/log.postProcess)"
fi

# gmsh tetrahedra, and their dual polyhedra
if command -v gmsh >/dev/null 2>&1 && command -v gmshToFoam >/dev/null 2>&1
then
    mkdir -p "$top/tet" && cd "$top/tet" || exit 1
    writeSystem
    cat > box.geo <<'EOF'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMax = 0.25;
Physical Surface("walls") = {1, 2, 3, 4, 5, 6};
Physical Volume("box") = {1};
EOF
    if gmsh -3 -format msh2 -o box.msh box.geo > log.gmsh 2>&1 \
        && gmshToFoam box.msh > log.gmshToFoam 2>&1
    then
        deformAndCompare "tetrahedra" 0 3 6 0.2

        mkdir -p "$top/poly" && cd "$top/poly" || exit 1
        writeSystem
        cp -r ../tet/constant .
        if polyDualMesh 80 -overwrite > log.polyDualMesh 2>&1
        then
            deformAndCompare "polyhedra (polyDualMesh)" 0 4 40 0.3
        else
            fail "polyDualMesh (see $PWD/log.polyDualMesh)"
        fi
    else
        fail "gmsh tetrahedral mesh (see $top/tet/log.gmsh*)"
    fi
else
    echo "  SKIP: gmsh not found, no tetrahedral or polyhedral case"
fi

finish
