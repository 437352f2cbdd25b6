/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The shape repair (shapeRepair { minQuality ..; }): after the
    interpolation, the cells whose shape and size against the reference
    mesh fall below minQuality, with layers rings of cells around them, get
    their points moved by rbfq::ShapeOptimiser so that the cells take back
    their reference shapes and sizes, untangling inverted ones.

    Every cell is split into tetrahedra, one per face edge with the face
    centre and the cell centre (the means of their points) as corners; a
    cell's quality is the smallest size-shape ratio of its tetrahedra's
    maps from the reference (rbfq::ShapeOptimiser::quality: 1 for the
    reference cell, turned; negative when inverted).  The points that move
    are the solver's free points
    whose every cell is in the repaired region: the points of moving and
    static patches keep their motion exactly, the cells outside the region
    keep their shape bit for bit.  In 2D the front and back points of a
    column move together and in the plane; points of symmetry patches
    slide in their planes.

    Parallel: the region's cells are gathered on the master, which
    assembles the problem (rbfq::RepairProblem: the points identified by
    their reference coordinates and ordered by them, the tetrahedra ordered
    by their points): the problem and so the result do not depend on the
    decomposition (a decomposition gives the serial
    points bitwise).  The region is small (a few rings around the bad
    cells); more than maxCells cells are not gathered (a warning).

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamMessages.H"
#include "RepairProblem.H"
#include "syncTools.H"
#include "clockTime.H"
#include "IPstream.H"
#include "OPstream.H"

#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarField Foam::rbfQuaternionMotionSolver::cellShapeQualities
(
    const pointField& newPoints
) const
{
    const pointField& ref = points0();
    const faceList& faces = mesh().faces();
    const cellList& cells = mesh().cells();
    const labelListList& cellPts = mesh().cellPoints();

    scalarField q(mesh().nCells(), GREAT);
    forAll(cells, celli)
    {
        scalar q3Cell = GREAT;
        const labelList& cp = cellPts[celli];
        vector cc0(Zero), cc1(Zero);
        for (const label p : cp)
        {
            cc0 += ref[p];
            cc1 += newPoints[p];
        }
        cc0 /= scalar(cp.size());
        cc1 /= scalar(cp.size());

        for (const label facei : cells[celli])
        {
            const face& f = faces[facei];
            vector fc0(Zero), fc1(Zero);
            for (const label p : f)
            {
                fc0 += ref[p];
                fc1 += newPoints[p];
            }
            fc0 /= scalar(f.size());
            fc1 /= scalar(f.size());

            forAll(f, e)
            {
                const label a = f[e], b = f.nextLabel(e);
                Eigen::Matrix3d E0, E1;
                E0.col(0) = rbfqConvert::toVec3(ref[b] - ref[a]);
                E0.col(1) = rbfqConvert::toVec3(fc0 - ref[a]);
                E0.col(2) = rbfqConvert::toVec3(cc0 - ref[a]);
                E1.col(0) = rbfqConvert::toVec3(newPoints[b] - newPoints[a]);
                E1.col(1) = rbfqConvert::toVec3(fc1 - newPoints[a]);
                E1.col(2) = rbfqConvert::toVec3(cc1 - newPoints[a]);
                if (rbfq::ShapeOptimiser::flat(E0))
                {
                    continue;
                }
                // The cube of the quality: its root once per cell, below
                q3Cell = min
                (
                    q3Cell,
                    rbfq::ShapeOptimiser::qualityCubed(E1*E0.inverse())
                );
            }
        }
        q[celli] = q3Cell < GREAT ? std::cbrt(q3Cell) : GREAT;
    }
    return q;
}


bool Foam::rbfQuaternionMotionSolver::markRepairRegion
(
    const scalarField& q,
    boolList& regionCell,
    label& nBad,
    label& nRegion
) const
{
    const labelListList& cellPts = mesh().cellPoints();

    // Cells below minQuality
    regionCell.setSize(mesh().nCells());
    regionCell = false;
    nBad = 0;
    scalar worst = GREAT;
    forAll(q, celli)
    {
        worst = min(worst, q[celli]);
        if (q[celli] < shapeRepair_.minQuality)
        {
            regionCell[celli] = true;
            ++nBad;
        }
    }
    reduce(nBad, sumOp<label>());
    reduce(worst, minOp<scalar>());
    if (!nBad)
    {
        return false;
    }

    // layers rings of cells around them (through shared points, across
    // processors)
    boolList pointMark(mesh().nPoints(), false);
    for (label layer = 0; layer <= shapeRepair_.layers; ++layer)
    {
        forAll(regionCell, celli)
        {
            if (regionCell[celli])
            {
                UIndirectList<bool>(pointMark, cellPts[celli]) = true;
            }
        }
        syncTools::syncPointList(mesh(), pointMark, orEqOp<bool>(), false);
        if (layer == shapeRepair_.layers)
        {
            break;
        }
        forAll(cellPts, celli)
        {
            for (const label p : cellPts[celli])
            {
                if (pointMark[p])
                {
                    regionCell[celli] = true;
                    break;
                }
            }
        }
    }
    nRegion = 0;
    forAll(regionCell, celli)
    {
        nRegion += regionCell[celli];
    }
    reduce(nRegion, sumOp<label>());
    if (nRegion > shapeRepair_.maxCells)
    {
        WarningInFunction
            << "rbfQuaternion: at time " << mesh().time().timeName() << " "
            << nBad << " cells are below shapeRepair's minQuality "
            << shapeRepair_.minQuality << " (worst " << sig(worst).c_str()
            << "); their region of " << nRegion << " cells exceeds maxCells "
            << shapeRepair_.maxCells << ": not repaired." << endl;
        return false;
    }
    return true;
}


Foam::boolList Foam::rbfQuaternionMotionSolver::repairBlockedPoints
(
    const boolList& regionCell
) const
{
    // A point may move if the solver moves it and every cell around it (on
    // every processor) is in the region
    const labelListList& cellPts = mesh().cellPoints();
    boolList blocked(mesh().nPoints(), true);
    forAll(freePoints_, i)
    {
        blocked[freePoints_[i]] = false;
    }
    forAll(regionCell, celli)
    {
        if (!regionCell[celli])
        {
            UIndirectList<bool>(blocked, cellPts[celli]) = true;
        }
    }
    syncTools::syncPointList(mesh(), blocked, orEqOp<bool>(), true);
    return blocked;
}


void Foam::rbfQuaternionMotionSolver::packRepairRegion
(
    const boolList& regionCell,
    const boolList& blocked,
    const pointField& newPoints,
    DynamicList<label>& nodePoints,
    scalarField& nodeData,
    labelList& cellCodes
) const
{
    const pointField& ref = points0();
    const faceList& faces = mesh().faces();
    const cellList& cells = mesh().cells();
    const labelListList& cellPts = mesh().cellPoints();

    // The region's points and cells (rbfq::RepairProblem's cell codes)
    labelList nodeOf(mesh().nPoints(), -1);
    DynamicList<label> cellCode;
    forAll(regionCell, celli)
    {
        if (!regionCell[celli])
        {
            continue;
        }
        for (const label p : cellPts[celli])
        {
            if (nodeOf[p] < 0)
            {
                nodeOf[p] = nodePoints.size();
                nodePoints.append(p);
            }
        }
        cellCode.append(cellPts[celli].size());
        for (const label p : cellPts[celli])
        {
            cellCode.append(nodeOf[p]);
        }
        cellCode.append(cells[celli].size());
        for (const label facei : cells[celli])
        {
            const face& f = faces[facei];
            cellCode.append(f.size());
            for (const label p : f)
            {
                cellCode.append(nodeOf[p]);
            }
        }
    }
    cellCodes.transfer(cellCode);

    // Their nodes: positions, the key of their variable (2D: the column's
    // position in the plane), the projection of their moves
    labelList slideIndex(mesh().nPoints(), -1);
    forAll(slidingPoints_, k)
    {
        slideIndex[slidingPoints_[k]] = k;
    }
    tensor planeProjection(I);
    if (emptyDir_ >= 0)
    {
        planeProjection[4*emptyDir_] = 0;
    }
    std::vector<double> data;
    data.reserve(rbfq::RepairProblem::nodeWidth*nodePoints.size());
    for (const label p : nodePoints)
    {
        tensor P(planeProjection);
        if (slideIndex[p] >= 0)
        {
            P = slidingProjections_[slideIndex[p]] & planeProjection;
        }
        rbfq::RepairProblem::appendNode
        (
            data,
            rbfqConvert::toVec3(ref[p]),
            rbfqConvert::toVec3(newPoints[p]),
            rbfqConvert::toVec3(project(ref[p])),
            rbfqConvert::toMatrix3(P),
            !blocked[p]
        );
    }
    nodeData.setSize(label(data.size()));
    std::copy(data.begin(), data.end(), nodeData.begin());
}


Foam::pointField Foam::rbfQuaternionMotionSolver::solveRepair
(
    scalarField& nodeData,
    labelList& cellCodes,
    rbfq::ShapeOptimiser::Result& outcome,
    label& nMoving
) const
{
    const label nProcs = Pstream::nProcs();
    List<scalarField> allNodes(nProcs);
    List<labelList> allCells(nProcs);
    allNodes[Pstream::myProcNo()].transfer(nodeData);
    allCells[Pstream::myProcNo()].transfer(cellCodes);
    Pstream::gatherList(allNodes);
    Pstream::gatherList(allCells);

    // The master assembles the problem in an order of the reference
    // coordinates alone, optimises, and sends each processor its points
    pointField mine;
    nMoving = 0;
    if (Pstream::master())
    {
        std::vector<std::vector<double>> nodes(nProcs);
        std::vector<std::vector<int>> codes(nProcs);
        for (label proc = 0; proc < nProcs; ++proc)
        {
            nodes[proc].assign(allNodes[proc].begin(), allNodes[proc].end());
            codes[proc].assign(allCells[proc].begin(), allCells[proc].end());
        }
        rbfq::RepairProblem problem(nodes, codes);
        nMoving = problem.nFree();

        rbfq::ShapeOptimiser::Settings settings;
        settings.maxIterations = shapeRepair_.maxIterations;
        outcome = problem.optimise(settings);

        for (label proc = 0; proc < nProcs; ++proc)
        {
            const tmp<pointField> tresult
            (
                rbfqConvert::toField(problem.piecePositions(proc))
            );
            if (proc == Pstream::masterNo())
            {
                mine = tresult();
            }
            else
            {
                OPstream toProc(Pstream::commsTypes::scheduled, proc);
                toProc << tresult();
            }
        }
    }
    else
    {
        IPstream fromMaster
        (
            Pstream::commsTypes::scheduled, Pstream::masterNo()
        );
        fromMaster >> mine;
    }
    return mine;
}


void Foam::rbfQuaternionMotionSolver::repairShapes(vectorField& disp)
{
    const clockTime timer;
    const pointField& ref = points0();
    const pointField newPoints(ref + disp);

    boolList regionCell;
    label nBad = 0;
    label nRegion = 0;
    if (!markRepairRegion(cellShapeQualities(newPoints), regionCell, nBad, nRegion))
    {
        return;
    }
    const boolList blocked(repairBlockedPoints(regionCell));

    DynamicList<label> nodePoints;
    scalarField nodeData;
    labelList cellCodes;
    packRepairRegion
    (
        regionCell, blocked, newPoints, nodePoints, nodeData, cellCodes
    );

    rbfq::ShapeOptimiser::Result outcome;
    label nMoving = 0;
    const pointField mine(solveRepair(nodeData, cellCodes, outcome, nMoving));

    forAll(nodePoints, n)
    {
        const label p = nodePoints[n];
        if (!blocked[p] && mine[n] != newPoints[p])
        {
            disp[p] = mine[n] - ref[p];
            if (emptyDir_ >= 0)
            {
                disp[p][emptyDir_] = 0;
            }
        }
    }

    Info<< "rbfQuaternion: shape repair at time " << mesh().time().timeName()
        << ": " << nBad << " cells below minQuality "
        << shapeRepair_.minQuality << ", region " << nRegion << " cells, "
        << nMoving << " points free, worst quality "
        << sig(outcome.minQualityBefore).c_str() << " -> "
        << sig(outcome.minQualityAfter).c_str()
        << (outcome.applied ? "" : " (not better: not applied)") << ", "
        << outcome.iterations << " iterations, "
        << sig(timer.elapsedTime()).c_str() << " s" << endl;
}

// ************************************************************************* //
