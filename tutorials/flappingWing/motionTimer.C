/*---------------------------------------------------------------------------*\
    flappingWing: a stopwatch round the mesh motion of any dynamic-mesh
    solver, for Allcompare

    Every dynamic-mesh solver moves the mesh through
    dynamicMotionSolverFvMesh::update(): the motion solver (rbfQuaternion,
    displacementLaplacian, ...) and the new mesh geometry.  This library,
    preloaded (LD_PRELOAD), defines that member function itself, calls
    OpenFOAM's (the next definition, dlsym RTLD_NEXT) and prints its wall
    and CPU time to the log, one line per call:

        motionTimer: update wall 0.0412 s cpu 0.0405 s

    so that both motion solvers are timed by the same stopwatch, around
    the same call.  It needs no OpenFOAM header: only the member
    function's name, and libdynamicFvMesh.so exporting it (the vtable of
    dynamicMotionSolverFvMesh is bound to it at load time, so the
    preloaded definition is found first).

    Build (Allcompare does):
        g++ -O2 -shared -fPIC -o libmotionTimer.so motionTimer.C -ldl
\*---------------------------------------------------------------------------*/

#include <dlfcn.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace Foam
{
    // Only the name and the signature of OpenFOAM's class matter here
    class dynamicMotionSolverFvMesh
    {
    public:
        bool update();
    };
}

namespace
{
    double seconds(clockid_t clock)
    {
        timespec t;
        clock_gettime(clock, &t);
        return double(t.tv_sec) + 1e-9*double(t.tv_nsec);
    }
}

bool Foam::dynamicMotionSolverFvMesh::update()
{
    typedef bool (*Update)(Foam::dynamicMotionSolverFvMesh*);

    static Update openfoamUpdate = reinterpret_cast<Update>
    (
        dlsym(RTLD_NEXT, "_ZN4Foam25dynamicMotionSolverFvMesh6updateEv")
    );

    if (!openfoamUpdate)
    {
        std::fprintf
        (
            stderr,
            "motionTimer: OpenFOAM's dynamicMotionSolverFvMesh::update()"
            " not found (is libdynamicFvMesh.so loaded?)\n"
        );
        std::abort();
    }

    const double wall0 = seconds(CLOCK_MONOTONIC);
    const double cpu0 = seconds(CLOCK_PROCESS_CPUTIME_ID);

    const bool changed = openfoamUpdate(this);

    const double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0;
    const double wall = seconds(CLOCK_MONOTONIC) - wall0;

    // OpenFOAM's Info writes to std::cout: the same stream, so that this
    // line comes after the motion solver's own
    char line[128];
    std::snprintf
    (
        line, sizeof(line), "motionTimer: update wall %.6g s cpu %.6g s\n",
        wall, cpu
    );
    std::cout << line << std::flush;

    return changed;
}

// ************************************************************************* //
