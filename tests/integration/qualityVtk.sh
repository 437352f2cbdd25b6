#!/bin/bash
#------------------------------------------------------------------------------
# The core's shape metric against VTK's vtkMeshQuality shape measure
# (tests/integration/qualityVtk.py): triangles and tetrahedra must agree,
# quadrilaterals and hexahedra as that script says.  Builds a small command
# line tool of the quality core (qualityVtkCli.C) with g++ directly.
# Skips (exit 0, prints SKIP) when no python with the vtk module is found
# (Debian: apt-get install python3-vtk9).
#------------------------------------------------------------------------------
# shellcheck disable=SC1091
. "$(dirname "$0")/testFunctions"

here="$RBFQ_TOP/tests/integration"
core="$RBFQ_TOP/src/core"

# A python that has vtk: the one on the PATH, else Debian's own
py=""
for p in python3 /usr/bin/python3
do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c "import vtk" >/dev/null 2>&1
    then
        py="$p"; break
    fi
done
if [ -z "$py" ]
then
    echo "  SKIP: no python with the vtk module (apt-get install python3-vtk9)"
    exit 0
fi

dir="$RBFQ_TEST_DIR/qualityVtk"
rm -rf "$dir"; mkdir -p "$dir"

if g++ -std=c++11 -O2 -Wall -Wextra \
    -I"$core" -I"$core/quality" -isystem "$RBFQ_EIGEN_INC" \
    "$here/qualityVtkCli.C" "$core"/quality/*.C -o "$dir/qualityVtkCli" \
    > "$dir/log.build" 2>&1
then
    pass "qualityVtkCli built"
else
    fail "building qualityVtkCli (see $dir/log.build)"; cat "$dir/log.build"
    finish
fi

if "$py" "$here/qualityVtk.py" "$dir/qualityVtkCli"
then
    pass "shape metric agrees with vtkMeshQuality"
else
    fail "shape metric differs from vtkMeshQuality"
fi

finish
