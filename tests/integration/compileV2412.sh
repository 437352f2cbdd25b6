#!/bin/bash
#------------------------------------------------------------------------------
# Every OpenFOAM-facing source of the project (the motion solver and the
# function object: every .C file of Make/files and src/functionObjects/
# Make/files outside src/core) compiles against ESI OpenFOAM v2412's
# headers, with v2412's own compiler flags (C++17, its warnings), taken
# from its wmake/rules by make itself.  Compiled with -fsyntax-only: not
# linked and not run, since no v2412 library is built here.
#
# Fails on any error; lists the warnings.  Skipped (exit 77) when the v2412
# source tarball is not there (a clone without ../shared).
#
#     RBFQ_V2412_TARBALL   the tarball (default: ../shared/openfoam-v2412/
#                          openfoam-v2412-src.tar.xz beside the project)
#------------------------------------------------------------------------------
top="$(cd "$(dirname "$0")/../.." && pwd -P)"
cd "$top" || exit 1

tarball="${RBFQ_V2412_TARBALL:-$top/../shared/openfoam-v2412/openfoam-v2412-src.tar.xz}"
if [ ! -f "$tarball" ]
then
    echo "  skipped: no OpenFOAM v2412 sources ($tarball not found)"
    exit 77
fi

export RBFQ_PROJECT_DIR="${RBFQ_PROJECT_DIR:-$top}"
export RBFQ_EIGEN_INC="${RBFQ_EIGEN_INC:-/usr/include/eigen3}"
export RBFQ_NANOFLANN_INC="${RBFQ_NANOFLANN_INC:-/usr/include}"

# Unpacked once into the build folder, with v2412's own lnInclude folders.
# Under a folder named noLink: wmake links every header and source below
# the project into the project's own lnInclude, except below such folders,
# and v2412's headers there would be found before v1912's by the build
rm -rf "$top/build/v2412"           # where an earlier version unpacked it
work="$top/build/noLink/v2412"
stamp="$work/.ready"
if [ ! -f "$stamp" ] || [ "$tarball" -nt "$stamp" ]
then
    rm -rf "$work"; mkdir -p "$work"
    tar -xJf "$tarball" -C "$work" || { echo "  FAIL: cannot unpack $tarball"; exit 1; }
    of="$(find "$work" -mindepth 1 -maxdepth 1 -type d | head -1)"
    (
        cd "$of" || exit 1
        for lib in src/OpenFOAM src/OSspecific/POSIX src/finiteVolume \
                   src/meshTools src/dynamicMesh src/fvMotionSolver \
                   src/dynamicFvMesh
        do
            [ -d "$lib" ] || continue
            WM_PROJECT_DIR="$of" wmake/wmakeLnInclude -u "$lib" >/dev/null 2>&1 \
                || { echo "  FAIL: wmakeLnInclude $lib"; exit 1; }
        done
    ) || exit 1
    touch "$stamp"
fi
of="$(find "$work" -mindepth 1 -maxdepth 1 -type d | head -1)"
api="$(sed -n 's/^api=//p' "$of/META-INFO/api-info" 2>/dev/null)"

# The compiler command of v2412's rules (linux64 Gcc, DP, 32-bit labels,
# Opt), with a Make/options' include directories as wmake puts them
compileCommand()
{
    make -s -f - print <<EOF
WM_PROJECT_DIR      := $of
WM_DIR              := $of/wmake
WM_PROJECT          := OpenFOAM
WM_ARCH             := linux64
WM_COMPILER         := Gcc
WM_COMPILE_OPTION   := Opt
WM_PRECISION_OPTION := DP
WM_LABEL_SIZE       := 32
WM_OSTYPE           := POSIX
LIB_SRC             := $of/src
GENERAL_RULES       := \$(WM_DIR)/rules/General
include \$(GENERAL_RULES)/general
include $1/Make/options
LIB_HEADER_DIRS = \$(EXE_INC) -iquote. -IlnInclude \
    -I\$(LIB_SRC)/OpenFOAM/lnInclude -I\$(LIB_SRC)/OSspecific/POSIX/lnInclude
print:
	@echo \$(CC) \$(c++FLAGS)
EOF
}

nErr=0
nWarn=0
nSrc=0
log="$work/compile.log"
: > "$log"

# Each library's OpenFOAM-facing sources, compiled from the library's folder
# as wmake does
for libDir in "$top" "$top/src/functionObjects"
do
    [ -f "$libDir/Make/files" ] || continue
    cmd="$(compileCommand "$libDir")" || { echo "  FAIL: no compile command for $libDir"; exit 1; }
    case "$cmd" in *OPENFOAM=2412*) ;; *)
        echo "  FAIL: v2412's rules did not give its version macro: $cmd"; exit 1 ;;
    esac
    sources="$(sed -n 's/^[[:space:]]*\([^$#/*][^ ]*\.C\)[[:space:]]*$/\1/p' "$libDir/Make/files")"
    for src in $sources
    do
        nSrc=$((nSrc + 1))
        out="$(cd "$libDir" && $cmd -fsyntax-only "$src" 2>&1)"
        rc=$?
        { echo "== $src"; echo "$out"; } >> "$log"
        w="$(echo "$out" | grep -c "warning:")"
        nWarn=$((nWarn + w))
        if [ "$rc" -ne 0 ]
        then
            nErr=$((nErr + 1))
            echo "  FAIL: $src does not compile against v$api:"
            echo "$out" | grep -E "error:" | head -10 | sed 's/^/      /'
        else
            echo "  ok: $src compiles against v$api ($w warnings)"
        fi
        [ "$w" -gt 0 ] && echo "$out" | grep "warning:" | sort -u | head -10 | sed 's/^/      /'
    done
done

[ "$nSrc" -gt 0 ] || { echo "  FAIL: no OpenFOAM-facing source found"; exit 1; }
echo "  $nSrc sources, $nErr with errors, $nWarn warnings (log: $log)"
[ "$nErr" -eq 0 ]
