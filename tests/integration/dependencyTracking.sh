#!/bin/bash
#------------------------------------------------------------------------------
# wmake rebuilds a source when a header it includes changes only if its
# dependency scanner (wmkdepend) reads every header to the end.  wmkdepend
# gives up on a comment longer than its 16 KiB buffer ("buffer full"), and
# the sources that include that header then miss every header after it in
# their dependency lists: an edited core header would leave stale objects.
# This runs wmkdepend over every source and header of the project, with the
# project's include folders, and checks that it completes, and that each
# adapter source's dependencies name the core headers it includes.
#------------------------------------------------------------------------------
cd "$(dirname "$0")/../.." || exit 1
[ -n "$WM_PROJECT_DIR" ] || { echo "  OpenFOAM environment not set"; exit 1; }

dep="$(ls "$WM_PROJECT_DIR"/platforms/tools/*/wmkdepend \
    "$WM_PROJECT_DIR"/wmake/platforms/*/wmkdepend 2>/dev/null | head -1)"
[ -x "$dep" ] || { echo "  skip: no wmkdepend in this OpenFOAM"; exit 77; }

includes=()
while IFS= read -r d
do
    includes+=("-I$d")
done < <(find src -type d ! -name lnInclude ! -path '*/Make*' | sort)
includes+=("-I$WM_PROJECT_DIR/src/OpenFOAM/lnInclude")
includes+=("-I$WM_PROJECT_DIR/src/finiteVolume/lnInclude")

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
n=0
for f in $(find src \( -name '*.C' -o -name '*.H' \) ! -path '*/lnInclude/*' | sort)
do
    n=$((n + 1))
    "$dep" -o"$tmp/out.dep" "${includes[@]}" "$f" 2>"$tmp/err" >/dev/null
    if grep -q "buffer full" "$tmp/err"
    then
        echo "  wmkdepend gave up on: $(grep 'buffer full' "$tmp/err" | sort -u)"
        status=1
        continue
    fi
    case "$f" in
    src/motionSolver/*.C | src/functionObjects/*.C)
        # every project header this file includes directly is listed
        for h in $(sed -n 's/^#include "\([^"]*\.H\)".*/\1/p' "$f")
        do
            [ -n "$(find src -name "$h" ! -path '*/lnInclude/*' | head -1)" ] \
                || continue
            grep -q "/$h \\\\\$\|^$h \\\\\$\|/$h\$" "$tmp/out.dep" \
                || { echo "  $f: $h missing from its dependencies"; status=1; }
        done
        ;;
    esac
done
[ "$status" -eq 0 ] && echo "  ok: wmkdepend reads all $n sources and headers to the end"
exit "$status"
