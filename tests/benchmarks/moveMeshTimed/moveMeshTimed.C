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
        peakRSS 112.5 totalRSS 112.5 mesh valid firstInvalid none
        stepTimes (0.052 0.031 ...)
    \endverbatim
    (one line; times in s, memory in MiB; mesh: valid, invalid (-check or
    -stopAtInvalid found errors) or unchecked; firstInvalid: the time of
    the first invalid mesh with -stopAtInvalid, else none).

Usage
    \b moveMeshTimed [OPTION]

    Options:
      - \par -check
        polyMesh::checkMesh once after the last step (valid or invalid)

      - \par -stopAtInvalid
        After every step (not timed), checkMesh's validity criterion
        (primitiveMesh::checkCellVolumes and checkFacePyramids, as
        checkMesh's "Failed mesh checks" counts them): the run stops at
        the first invalid mesh, "moveMeshTimed: first invalid mesh at time
        T" in the log and firstInvalid T in the last line, the critical
        pitch being the step before.  The same criterion for every motion
        solver, cheaper than moveDynamicMesh's whole checkMesh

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
        "stopAtInvalid",
        "After every step (untimed), checkMesh's validity criterion (cell"
        " volumes, face pyramids): stop at the first invalid mesh and report"
        " its time"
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
    const bool stopAtInvalid = args.found("stopAtInvalid");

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
    std::string firstInvalid("none");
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

        if (stopAtInvalid)
        {
            // As checkMesh: a non-positive cell volume or a wrongly
            // oriented face pyramid makes the mesh invalid (both reduce)
            const bool badVolumes = mesh.checkCellVolumes(false);
            const bool badPyramids = mesh.checkFacePyramids(false);
            if (badVolumes || badPyramids)
            {
                firstInvalid = runTime.timeName();
                Info<< "moveMeshTimed: first invalid mesh at time "
                    << firstInvalid.c_str() << " ("
                    << (badVolumes ? "non-positive cell volumes" : "")
                    << (badVolumes && badPyramids ? ", " : "")
                    << (badPyramids ? "wrongly oriented face pyramids" : "")
                    << ")" << endl;
                break;
            }
        }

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
    if (firstInvalid != "none")
    {
        valid = "invalid";
    }
    else if (check)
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
        << " firstInvalid " << firstInvalid.c_str()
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
