#!/bin/bash
#------------------------------------------------------------------------------
# Every tutorial script that documents its options prints its Usage block
# with -help, whether it is run from its own directory, from the top of the
# project (a relative path) or from elsewhere (an absolute path), and exits
# with status 0; an unknown option is refused with a non-zero status.  The
# scripts change to their own directory first, so they must read their own
# text by their file name, not by the path they were called with.
#------------------------------------------------------------------------------
cd "$(dirname "$0")/../.." || exit 1
top="$(pwd -P)"

status=0
n=0
for f in $(grep -l '^# Usage' tutorials/*/All* | sort)
do
    n=$((n + 1))
    name="${f##*/}"
    for how in relative absolute own
    do
        case "$how" in
            relative) out="$(cd "$top" && "./$f" -help 2>&1)" ;;
            absolute) out="$(cd / && "$top/$f" -help 2>&1)" ;;
            own) out="$(cd "$top/${f%/*}" && "./$name" -help 2>&1)" ;;
        esac
        rc=$?
        if [ "$rc" -ne 0 ] || ! printf '%s\n' "$out" | grep -q "^Usage"
        then
            echo "  $f -help ($how path): status $rc, no Usage block"
            printf '%s\n' "$out" | head -3 | sed 's/^/    /'
            status=1
        fi
    done
    if (cd / && "$top/$f" -noSuchOption >/dev/null 2>&1)
    then
        echo "  $f accepted -noSuchOption"
        status=1
    fi
done
[ "$n" -gt 0 ] || { echo "  no tutorial scripts with a Usage block"; exit 1; }
[ "$status" -eq 0 ] && echo "  $n scripts print their usage from any directory"
exit $status
