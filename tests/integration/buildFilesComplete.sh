#!/bin/bash
#------------------------------------------------------------------------------
# The wmake build and the unit-test build compile the same core: every .C
# file under src/core (quality metrics aside: they go into the function-
# object library) and src/motionSolver is listed in Make/files, every file
# listed exists, and every core quality source is in src/functionObjects.
#------------------------------------------------------------------------------
cd "$(dirname "$0")/../.." || exit 1
status=0

listed="$(sed -n 's|^\$(core)|src/core|p; s|^\(src/[^ ]*\.C\)$|\1|p' Make/files | sort -u)"
present="$(find src/core src/motionSolver -name '*.C' ! -path 'src/core/quality/*' | sort)"

missing="$(comm -13 <(echo "$listed") <(echo "$present"))"
stale="$(comm -23 <(echo "$listed") <(echo "$present"))"
[ -z "$missing" ] || { echo "  not in Make/files: $missing"; status=1; }
[ -z "$stale" ] || { echo "  in Make/files but missing: $stale"; status=1; }

if [ -d src/core/quality ]
then
    for f in src/core/quality/*.C
    do
        grep -q "$(basename "$f")" src/functionObjects/Make/files \
            || { echo "  not in src/functionObjects/Make/files: $f"; status=1; }
    done
fi

[ "$status" -eq 0 ] && echo "  ok: Make/files complete ($(echo "$present" | wc -l) sources)"
exit "$status"
