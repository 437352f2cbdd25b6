#!/bin/bash
#------------------------------------------------------------------------------
# Benchmark: the cost of moving the aircraft tutorial's mesh (tutorials/
# aircraft: tetrahedra in a sphere, the aircraft pitching 1 degree per step)
# with rbfQuaternion against OpenFOAM's displacementLaplacian and against the
# floor, a solid-body motion of the whole mesh (what any motion costs: the
# new points and the mesh geometry), for several mesh sizes, on 1 and 2
# processors.  All runs of one invocation are made side by side, so that
# the ratios compare like with like on a shared machine (absolute times are
# noisy).  A benchmark, not a test: not run by tests/Alltest.
#
# Methods (-methods; all, in this order, by default):
#     floor               dynamicMotionSolverFvMesh, motionSolver solidBody:
#                         the whole mesh turns with the aircraft
#     laplacian           displacementLaplacian, quadratic inverseDistance
#                         (aircraft), the tutorial's dynamicMeshDict.laplacian
#                         and fvSolution (GAMG, tolerance 1e-10, relTol 0:
#                         its normalised residual is below 1e-16 after one
#                         V-cycle, so one cycle per step)
#     laplacianConverged  the same with minIter 30 (30 V-cycles per step; on
#                         the coarse mesh after 5 steps within 4e-7 of the
#                         displacement of 300 cycles, one cycle 2e-2)
#     rbfDense            method rbf, WendlandC2, supportRadius 40,
#                         reduction off: every boundary point a centre, a
#                         dense system (skipped above -denseMaxCells)
#     rbfReduced          the same with reduction on
#     rbfSparse           method rbf, WendlandC2, supportRadius
#                         -sparseRadius (3), reduction off: the sparse solver
#     rigidReduced        method rigidMotionRbf (the tutorial's), WendlandC2,
#                         supportRadius 40, reduction on
# rbfQuaternion runs with checkMotion none (the others check nothing
# either); every run checks its mesh once after the last step
# (moveMeshTimed -check).
#
# Each run: tests/benchmarks/moveMeshTimed (built here with wmake if
# missing or older than its source) over -steps steps of 1 degree:
# set-up (dynamicFvMesh::New: reading the mesh and the motion solver's
# set-up), the first step, the median of the others, peak RSS.
#
# Usage
#     tests/benchmarks/aircraftBenchmark.sh [OPTIONS]
#
#     -sizes "S ..."     meshScale values of aircraft.geo (default "3 1
#                        0.75": 21 thousand, 463 thousand, ~1 million cells)
#     -steps N           time steps (degrees) per run (default 5)
#     -np "N ..."        processor counts (default "1 2")
#     -methods "M ..."   methods, from the list above (default: all)
#     -denseMaxCells N   rbfDense only on meshes of at most N cells (default
#                        600000)
#     -sparseRadius R    rbfSparse's supportRadius (default 3)
#     -timeout S         a run taking longer is stopped, "timeout" in the
#                        table (default 3600)
#     -critical          also the critical pitch (the last step before
#                        the first invalid mesh) on the tutorial's mesh
#                        (meshScale 1; 3 with -quick): each of
#                        -criticalMethods, set up as above, pitched on
#                        to -criticalCap degrees by moveMeshTimed
#                        -stopAtInvalid (checkMesh's criterion, cell
#                        volumes and face pyramids, after every step: the
#                        same check for every solver)
#     -criticalCap N     at most N degrees (default 360)
#     -criticalMethods "M ..."
#                        (default "rigidReduced rigidReducedC0 rbfReduced
#                        laplacian"; rigidReducedC0: rigidReduced with
#                        kernel WendlandC0)
#     -quick             smoke test: -sizes 3 -np 1, all in
#                        build/benchmarks/aircraftBenchmarkQuick/ (the
#                        table and plot too, not in doc/)
#     -out DIR           where the table and plot go (default doc/)
#     -report            only write the table and plot again from the runs
#                        of the last invocation (of the last -quick one with
#                        -quick)
#     -help              print this and exit
#
# Writes DIR/aircraftBenchmark.md (the table: machine, date, load, every
# setting) and DIR/aircraftBenchmark.png (time per step against cells,
# log-log, a line per method; dashed: 2 processors).
#
# Where: the meshes are made once (the tutorial's gmsh, gmshToFoam,
# changeDictionary, checkMesh steps, written in binary) and cached in
# build/benchmarks/meshes/aircraft_s<S>_<md5 of aircraft.geo>; the runs are
# made in build/benchmarks/aircraftBenchmark/tutorials/<case>, a copy of
# tutorials/aircraft at the depth of the tutorials, beside a copy of
# tutorials/fourElementAirfoil and under an etc link to the project's etc,
# so that the relative paths of Allrun hold.  The runs of the
# last invocation are listed in build/benchmarks/aircraftBenchmark/runs, its
# settings in .../settings (the report is made from these two).
#
# Parallel runs: decomposePar (hierarchical, (N 1 1)), then mpirun
# --bind-to none --mca mpi_yield_when_idle 1 -np N: on a machine shared
# with other work, pinned processes that spin while they wait for each
# other lose whole time slices (np 2 of the coarse mesh was 3 times slower
# than np 1 without these two options).
#------------------------------------------------------------------------------
set -u
cmdline="tests/benchmarks/aircraftBenchmark.sh"
for a in "$@"
do
    case "$a" in
    *[!A-Za-z0-9._/+-]* | '') cmdline="$cmdline \"$a\"" ;;
    *) cmdline="$cmdline $a" ;;
    esac
done

RBFQ_TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd -P)"
bench="$RBFQ_TOP/tests/benchmarks"
root="$RBFQ_TOP/build/benchmarks/aircraftBenchmark"

usage()
{
    sed -n '/^# Usage/,/^# Writes/{/^# Writes/d;s/^# \{0,1\}//;p}' "$0"
    exit "${1:-0}"
}

die()
{
    echo "aircraftBenchmark: $*" 1>&2
    exit 1
}

allMethods="floor laplacian laplacianConverged rbfDense rbfReduced rbfSparse"
allMethods="$allMethods rigidReduced"
# Only for -criticalMethods: rigidMotionRbf with Wendland C0 (the critical
# pitch's best kernel here; its steps cost more: more centres)
knownMethods="$allMethods rigidReducedC0"
sizes="3 1 0.75"
steps=5
nps="1 2"
methods="$allMethods"
denseMaxCells=600000
sparseRadius=3
timeoutS=3600
critical=false
quick=false
criticalScale=1
criticalCap=360
criticalMethods="rigidReduced rigidReducedC0 rbfReduced laplacian"
out="$RBFQ_TOP/doc"
reportOnly=false

while [ "$#" -gt 0 ]
do
    case "$1" in
    -sizes | -steps | -np | -methods | -denseMaxCells | -sparseRadius \
    | -timeout | -out)
        [ "$#" -ge 2 ] || die "$1 needs a value"
        case "$1" in
        -sizes) sizes="$2" ;;
        -steps) steps="$2" ;;
        -np) nps="$2" ;;
        -methods) methods="$2" ;;
        -denseMaxCells) denseMaxCells="$2" ;;
        -sparseRadius) sparseRadius="$2" ;;
        -timeout) timeoutS="$2" ;;
        -out) out="$(mkdir -p "$2" && cd "$2" && pwd -P)" || die "-out $2" ;;
        esac
        shift
        ;;
    -critical) critical=true ;;
    -criticalCap | -criticalMethods)
        [ "$#" -ge 2 ] || die "$1 needs a value"
        case "$1" in
        -criticalCap) criticalCap="$2" ;;
        -criticalMethods) criticalMethods="$2" ;;
        esac
        shift
        ;;
    -quick)
        quick=true
        ;;
    -report) reportOnly=true ;;
    -h | -help | --help) usage 0 ;;
    *)
        echo "aircraftBenchmark: unknown option '$1'" 1>&2
        usage 1 1>&2
        ;;
    esac
    shift
done

if [ "$quick" = true ]
then
    sizes=3
    nps=1
    criticalScale=3
    root="$root"Quick
    out="$root"
fi
mkdir -p "$out" || die "cannot make $out"

case "$steps" in
'' | *[!0-9]* | 0 | 1) die "-steps: an integer of at least 2, not '$steps'" ;;
esac
# checkMethods OPTION "KNOWN" "GIVEN": every given method a known one
checkMethods()
{
    local m
    for m in $3
    do
        case " $2 " in
        *" $m "*) ;;
        *) die "$1: unknown method '$m' (known: $2)" ;;
        esac
    done
}
checkMethods -methods "$allMethods" "$methods"
checkMethods -criticalMethods "$knownMethods" "$criticalMethods"
case "$criticalCap" in
'' | *[!0-9]* | 0) die "-criticalCap: a positive integer, not '$criticalCap'" ;;
esac

# shellcheck disable=SC1091
. "$RBFQ_TOP/etc/bashrc" > /dev/null || die "cannot source etc/bashrc"

report()
{
    /usr/bin/python3 "$bench/aircraftBenchmarkReport.py" "$root" "$out" \
        || die "the report failed"
}

if [ "$reportOnly" = true ]
then
    report
    exit 0
fi

# Open MPI refuses to run as root (containers) unless told to
if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

#------------------------------------------------------------------------------
# The timing application

app="$FOAM_USER_APPBIN/moveMeshTimed"
if ! [ -x "$app" ] || [ "$bench/moveMeshTimed/moveMeshTimed.C" -nt "$app" ]
then
    echo "Building moveMeshTimed (log: $root/log.wmake)"
    mkdir -p "$root"
    (cd "$bench/moveMeshTimed" && wmake) > "$root/log.wmake" 2>&1
    if ! [ -x "$app" ] || [ "$bench/moveMeshTimed/moveMeshTimed.C" -nt "$app" ]
    then
        die "wmake of moveMeshTimed failed: see $root/log.wmake"
    fi
fi

#------------------------------------------------------------------------------
# The meshes: aircraftMesh S -> prints the cached case directory

aircraftMesh()
{
    local scale="$1" tut="$RBFQ_TOP/tutorials/aircraft"
    local hash dir
    hash="$(md5sum "$tut/aircraft.geo" | cut -c1-8)"
    dir="$RBFQ_TOP/build/benchmarks/meshes/aircraft_s${scale}_$hash"
    if [ -f "$dir/meshInfo" ]
    then
        echo "$dir"
        return 0
    fi
    rm -rf "$dir"
    mkdir -p "$dir/constant" || return 1
    cp -r "$tut/system" "$dir/" && cp "$tut/aircraft.geo" "$dir/" || return 1
    (
        cd "$dir" || exit 1
        foamDictionary -entry writeFormat -set binary system/controlDict \
            > /dev/null || exit 1
        gmsh -3 -format msh22 -setnumber meshScale "$scale" aircraft.geo \
            -o aircraft.msh > log.gmsh 2>&1 || exit 1
        ! grep -q '^Error' log.gmsh || exit 1
        gmshToFoam aircraft.msh > log.gmshToFoam 2>&1 || exit 1
        rm -f aircraft.msh
        changeDictionary > log.changeDictionary 2>&1 || exit 1
        checkMesh > log.checkMesh 2>&1 || exit 1
        grep -q '^Mesh OK\.' log.checkMesh || exit 1
        # meshInfo: cells points aircraftPoints outerPoints
        awk '$1 == "cells:" {c = $2} $1 == "points:" && !p {p = $2}
            $1 == "aircraft" && NF >= 3 {a = $3} $1 == "outer" && NF >= 3 {o = $3}
            END {if (c && p && a && o) print c, p, a, o; else exit 1}' \
            log.checkMesh > meshInfo.tmp && mv meshInfo.tmp meshInfo
    ) || { echo "meshScale $scale: the mesh failed: see $dir" 1>&2; return 1; }
    echo "$dir"
}

#------------------------------------------------------------------------------
# The cases

mkdir -p "$root/tutorials"
ln -sfn "$RBFQ_TOP/etc" "$root/etc"
rm -rf "$root/tutorials/fourElementAirfoil"
cp -r "$RBFQ_TOP/tutorials/fourElementAirfoil" "$root/tutorials/"

# foamDictionary on a case file, full precision: fdict FILE ENTRY VALUE
fdict()
{
    foamDictionary -precision 17 "$1" -entry "$2" -set "$3" > /dev/null \
        || die "cannot set $2 in $1"
}

# newCase NAME MESHDIR METHOD -> prints the case directory
newCase()
{
    local dir="$root/tutorials/$1" mesh="$2" method="$3" f motion
    local tut="$RBFQ_TOP/tutorials/aircraft"
    rm -rf "$dir"
    mkdir -p "$dir/constant"
    cp -r "$tut/system" "$tut/0.orig" "$tut/Allrun" "$tut/Allclean" \
        "$tut/aircraft.geo" "$dir/"
    cp "$tut"/constant/dynamicMeshDict* "$dir/constant/"
    cp -r "$mesh/constant/polyMesh" "$dir/constant/"
    cp -r "$dir/0.orig" "$dir/0"
    f="$dir/system/controlDict"
    fdict "$f" endTime "$steps"
    fdict "$f" writeInterval 1000000
    fdict "$f" writeFormat binary
    f="$dir/constant/dynamicMeshDict"
    motion="$(foamDictionary -precision 17 -value "$f" \
        -entry rbfQuaternionCoeffs/movingPatches/aircraft)" \
        || die "no aircraft motion in $f"
    case "$method" in
    floor)
        cat > "$f" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
// The floor: the whole mesh turns with the aircraft (aircraftBenchmark.sh)
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolver    solidBody;
solidBodyCoeffs
$motion
EOF
        ;;
    laplacian*)
        # As the tutorial's Allrun -laplacian
        fdict "$dir/0/pointDisplacement" boundaryField/aircraft \
            "{ type solidBodyMotionDisplacement; ${motion#*\{}"
        cp "$dir/constant/dynamicMeshDict.laplacian" "$f"
        if [ "$method" = laplacianConverged ]
        then
            fdict "$dir/system/fvSolution" \
                'solvers/"cellDisplacement.*"/minIter' 30
        fi
        ;;
    *)
        local c=rbfQuaternionCoeffs
        case "$method" in
        rigid*) fdict "$f" $c/method rigidMotionRbf ;;
        *) fdict "$f" $c/method rbf ;;
        esac
        case "$method" in
        rbfSparse) fdict "$f" $c/supportRadius "$sparseRadius" ;;
        *) fdict "$f" $c/supportRadius 40 ;;
        esac
        case "$method" in
        *Reduced | *ReducedC0) fdict "$f" $c/reduction on ;;
        *) fdict "$f" $c/reduction off ;;
        esac
        case "$method" in
        *C0) fdict "$f" $c/kernel WendlandC0 ;;
        *) fdict "$f" $c/kernel WendlandC2 ;;
        esac
        fdict "$f" $c/checkMotion none
        ;;
    esac
    echo "$dir"
}

# decompose DIR NP: hierarchical (NP 1 1), as the tutorial's (2 1 1)
decompose()
{
    local d="$1/system/decomposeParDict"
    fdict "$d" numberOfSubdomains "$2"
    fdict "$d" coeffs/n "($2 1 1)"
    (cd "$1" && decomposePar -force > log.decomposePar 2>&1)
}

# A run: one line to $root/runs, tab separated:
# scale meshDir method np status log [note]
record()
{
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >> "$root/runs"
}

# run SCALE MESHDIR METHOD NP
run()
{
    local scale="$1" mesh="$2" method="$3" np="$4" dir log status rc
    dir="$root/tutorials/s${scale}_$method"
    log="$dir/log.moveMeshTimed.np$np"
    read -r cells _ < "$mesh/meshInfo"
    if [ "$method" = rbfDense ] && [ "$cells" -gt "$denseMaxCells" ]
    then
        record "$scale" "$mesh" "$method" "$np" skipped - \
            "dense system above $denseMaxCells cells"
        return
    fi
    [ -d "$dir" ] || newCase "s${scale}_$method" "$mesh" "$method" > /dev/null
    printf '  %-20s np %s  %s ... ' "$method" "$np" "$(date +%H:%M:%S)"
    if [ "$np" -gt 1 ]
    then
        decompose "$dir" "$np" || { echo "decomposePar failed";
            record "$scale" "$mesh" "$method" "$np" failed \
                "$dir/log.decomposePar" "decomposePar failed"; return; }
        (cd "$dir" && timeout "$timeoutS" mpirun --bind-to none \
            --mca mpi_yield_when_idle 1 -np "$np" "$app" -parallel -check \
            > "$log" 2>&1)
    else
        (cd "$dir" && timeout "$timeoutS" "$app" -check > "$log" 2>&1)
    fi
    rc=$?
    if [ "$rc" -eq 124 ]
    then
        status=timeout
    elif [ "$rc" -ne 0 ] || ! grep -q '^moveMeshTimed: ' "$log"
    then
        status=failed
    else
        status=ok
    fi
    echo "$status $(sed -n \
        's/^moveMeshTimed: .* median \([^ ]*\) .*/median \1 s/p' "$log")"
    record "$scale" "$mesh" "$method" "$np" "$status" "$log" ""
}

#------------------------------------------------------------------------------
# The runs

rm -rf "$root"/tutorials/s*_*
{
    echo "command $cmdline"
    echo "date $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "load $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "sizes $sizes"
    echo "steps $steps"
    echo "np $nps"
    echo "methods $methods"
    echo "denseMaxCells $denseMaxCells"
    echo "sparseRadius $sparseRadius"
    echo "timeout $timeoutS"
    echo "critical $critical"
    echo "criticalCap $criticalCap"
    echo "criticalMethods $criticalMethods"
    printf 'commit %s%s\n' "$(git -C "$RBFQ_TOP" rev-parse --short HEAD)" \
        "$(git -C "$RBFQ_TOP" diff --quiet HEAD -- src || echo ' (src changed)')"
    echo "library $(date -u -r "$FOAM_USER_LIBBIN/librbfQuaternion.so" \
        '+%Y-%m-%d %H:%M UTC')"
    echo "openfoam $WM_PROJECT_VERSION $(dpkg-query -W -f='${Version}' \
        openfoam 2> /dev/null)"
    echo "gmsh $(gmsh --version 2>&1 | tail -1)"
    echo "mpirun $(mpirun --version 2>&1 | head -1)"
    echo "cpu $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
    echo "memory $(awk '/MemTotal/ {printf "%.1f GiB", $2/1048576}' /proc/meminfo)"
    echo "host $(hostname)"
} > "$root/settings"
: > "$root/runs"
cat "$root/settings"

for scale in $sizes
do
    echo "meshScale $scale: mesh $(date +%H:%M:%S)"
    mesh="$(aircraftMesh "$scale")" || {
        record "$scale" - - - failed - "mesh failed"; continue; }
    echo "meshScale $scale: $(cat "$mesh/meshInfo") (cells points aircraft outer)"
    for np in $nps
    do
        for method in $methods
        do
            run "$scale" "$mesh" "$method" "$np"
        done
    done
    report > /dev/null      # what there is so far
done

#------------------------------------------------------------------------------
# The critical pitch: the same cases, pitched on to -criticalCap degrees,
# moveMeshTimed -stopAtInvalid (checkMesh's criterion after every step, the
# same check for every motion solver)

if [ "$critical" = true ]
then
    echo "meshScale $criticalScale: critical pitch $(date +%H:%M:%S)"
    mesh="$(aircraftMesh "$criticalScale")" || die "meshScale $criticalScale: no mesh"
    for m in $criticalMethods
    do
        dir="$(newCase "critical_$m" "$mesh" "$m")" || die "no case critical_$m"
        fdict "$dir/system/controlDict" endTime "$criticalCap"
        log="$dir/log.moveMeshTimed"
        printf '  critical pitch %-16s %s ... ' "$m" "$(date +%H:%M:%S)"
        (cd "$dir" && timeout "$timeoutS" "$app" -stopAtInvalid > "$log" 2>&1)
        rc=$?
        first="$(sed -n 's/^moveMeshTimed: .* firstInvalid \([^ ]*\) .*/\1/p' "$log")"
        if [ "$rc" -eq 124 ]
        then
            status=timeout
        elif [ "$rc" -ne 0 ] || [ -z "$first" ]
        then
            status=failed
        else
            status=ok
        fi
        echo "$status, first invalid mesh: ${first:-?}"
        record "$criticalScale" "$mesh" "critical_$m" 1 "$status" "$log" \
            "${first:-}"
    done
fi

echo "loadEnd $(cut -d' ' -f1-3 /proc/loadavg)" >> "$root/settings"
report
echo "written: $out/aircraftBenchmark.md, $out/aircraftBenchmark.png"

#------------------------------------------------------------------------------
