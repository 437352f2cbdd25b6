/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rbfQuaternion: RBF/quaternion mesh motion
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rbfQuaternion, an add-on library for OpenFOAM.

    rbfQuaternion is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

Application
    moveMeshTimed

Description
    Times a dynamic mesh's motion, for benchmarks
    (tests/benchmarks/aircraftBenchmark.sh): moveDynamicMesh without its
    mesh check after every step.  Creates the dynamicFvMesh of
    constant/dynamicMeshDict, steps the time to endTime and moves the mesh
    (mesh.update()) at each step; writes nothing unless asked to.

    Timed by the wall clock (the slowest processor's, in parallel):
      - setUp: dynamicFvMesh::New, i.e. reading the mesh and constructing
        the motion solver (its set-up);
      - firstStep: the first update (a solver may do work there that it
        does once, e.g. rbfQuaternion's choice of the reduced centres);
      - median, min, max: the updates after the first.
    Also: the peak resident memory (VmHWM of /proc/self/status; the largest
    processor's and the sum over processors) and the mesh's cells and
    points (summed over the processors: a point on a processor boundary
    counts once per processor).

    At the end it prints one line to parse, e.g.
    \verbatim
    moveMeshTimed: nProcs 1 cells 21084 points 3829 setUp 0.41
        firstStep 0.052 steps 5 median 0.031 min 0.030 max 0.033
        peakRSS 112.5 totalRSS 112.5 mesh valid stepTimes (0.052 0.031 ...)
    \endverbatim
    (one line; times in s, memory in MiB; mesh: valid, invalid (-check
    found errors) or unchecked).

Usage
    \b moveMeshTimed [OPTION]

    Options:
      - \par -check
        polyMesh::checkMesh once after the last step (valid or invalid)

      - \par -write
        Write the mesh at the write times of system/controlDict

      - \par -parallel
        Run in parallel (decomposePar first)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "dynamicFvMesh.H"
#include "clockTime.H"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The peak resident memory of this process in MiB (VmHWM), 0 if unknown
static scalar peakRSS()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key)
    {
        if (key == "VmHWM:")
        {
            double kB = 0;
            status >> kB;
            return kB/1024;
        }
        std::getline(status, key);
    }
    return 0;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Time the motion of a dynamic mesh: moveDynamicMesh without its"
        " per-step mesh check, one line of timings at the end"
    );
    argList::noFunctionObjects();
    argList::addBoolOption
    (
        "check",
        "checkMesh once after the last step (mesh valid or invalid)"
    );
    argList::addBoolOption
    (
        "write",
        "Write the mesh at the write times of system/controlDict"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    const bool check = args.found("check");
    const bool write = args.found("write");

    // The set-up: reading the mesh and constructing the motion solver
    Info<< "Create mesh for time = " << runTime.timeName() << nl << endl;
    clockTime clock;
    autoPtr<dynamicFvMesh> meshPtr(dynamicFvMesh::New(args, runTime));
    dynamicFvMesh& mesh = meshPtr();
    const scalar setUp = returnReduce(clock.timeIncrement(), maxOp<scalar>());

    // Not runTime.run(): it writes functionObjectProperties at the end
    const scalar endTime =
        runTime.endTime().value() - 0.5*runTime.deltaTValue();
    DynamicList<scalar> stepTimes;
    while (runTime.value() < endTime)
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << endl;

        clock.timeIncrement();
        mesh.update();
        stepTimes.append
        (
            returnReduce(clock.timeIncrement(), maxOp<scalar>())
        );

        if (write)
        {
            runTime.write();
        }
    }

    // The steps after the first
    std::vector<scalar> later;
    if (stepTimes.size() > 1)
    {
        later.assign(stepTimes.begin() + 1, stepTimes.end());
    }
    std::sort(later.begin(), later.end());
    const std::size_t n = later.size();
    const scalar median =
        n ? (n % 2 ? later[n/2] : 0.5*(later[n/2 - 1] + later[n/2])) : 0;

    word valid("unchecked");
    if (check)
    {
        valid = mesh.checkMesh(false) ? "invalid" : "valid";
    }

    const scalar rss = peakRSS();

    Info<< nl << "moveMeshTimed: nProcs " << Pstream::nProcs()
        << " cells " << returnReduce(mesh.nCells(), sumOp<label>())
        << " points " << returnReduce(mesh.nPoints(), sumOp<label>())
        << " setUp " << setUp
        << " firstStep " << (stepTimes.size() ? stepTimes[0] : 0)
        << " steps " << stepTimes.size()
        << " median " << median
        << " min " << (n ? later.front() : 0)
        << " max " << (n ? later.back() : 0)
        << " peakRSS " << returnReduce(rss, maxOp<scalar>())
        << " totalRSS " << returnReduce(rss, sumOp<scalar>())
        << " mesh " << valid.c_str()
        << " stepTimes (";
    forAll(stepTimes, i)
    {
        Info<< (i ? " " : "") << stepTimes[i];
    }
    Info<< ")" << endl;

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
