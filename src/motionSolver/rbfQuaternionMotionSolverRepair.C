/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The shape repair (shapeRepair { minQuality ..; }): after the
    interpolation, the cells with a face pyramid whose volume has fallen
    below minQuality of its reference volume, with layers rings of cells
    around them, get their points moved by rbfq::ShapeOptimiser so that
    their worst pyramid gets as large as it can, untangling inverted ones.

    The pyramids are checkMesh's: a face and its cell's centre, with
    OpenFOAM's own face and cell centres (area and volume weighted), so the
    repair sees the failures the motion check and checkMesh see (negative
    volumes, wrongly oriented face pyramids).  Finding the cells is one
    pass of OpenFOAM's geometry over the mesh (the one the motion check
    makes) and one over the faces against the reference's pyramid volumes
    (computed once).  The points that move are the solver's free points
    whose every cell is in the repaired region: the points of moving and
    static patches keep their motion exactly, the cells outside the region
    keep their shape bit for bit.  In 2D the front and back points of a
    column move together and in the plane; points of symmetry patches
    slide in their planes.

    Parallel: the region's cells are gathered on the master, which
    assembles the problem (rbfq::RepairProblem: the points identified by
    their reference coordinates and ordered by them, the faces and cells
    ordered by their points): the problem and so the result do not depend
    on the decomposition (a decomposition gives the serial points
    bitwise).  The region is small (a few rings around the bad cells);
    more than maxCells cells are not gathered (a warning).

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamMessages.H"
#include "RepairProblem.H"
#include "rbfqFoamCompat.H"
#include "syncTools.H"
#include "clockTime.H"
#include "IPstream.H"
#include "OPstream.H"

#include <cmath>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarField Foam::rbfQuaternionMotionSolver::cellPyramidQualities
(
    const pointField& newPoints
)
{
    const polyMesh& m = mesh();
    const labelList& own = m.faceOwner();
    const labelList& nei = m.faceNeighbour();
    vectorField& fCtrs = checkFaceCentres_;
    vectorField& fAreas = checkFaceAreas_;
    vectorField& cellCtrs = checkCellCentres_;
    scalarField& cellVols = checkCellVolumes_;

    // The reference's pyramids, once: those not positive (to round-off)
    // have no reference and are left out
    if (repairPyramids0Own_.size() != m.nFaces())
    {
        rbfqCompat::movedGeometry
        (
            m, points0(), fCtrs, fAreas, cellCtrs, cellVols
        );
        repairPyramids0Own_.setSize(m.nFaces());
        repairPyramids0Nei_.setSize(m.nInternalFaces());
        forAll(own, facei)
        {
            const scalar a = mag(fAreas[facei]);
            const scalar cut = 1e-12*a*std::sqrt(a);
            const scalar vo =
                (fAreas[facei] & (fCtrs[facei] - cellCtrs[own[facei]]))/3;
            repairPyramids0Own_[facei] = vo > cut ? vo : 0;
            if (facei < m.nInternalFaces())
            {
                const scalar vn =
                    (fAreas[facei] & (cellCtrs[nei[facei]] - fCtrs[facei]))/3;
                repairPyramids0Nei_[facei] = vn > cut ? vn : 0;
            }
        }
    }

    rbfqCompat::movedGeometry(m, newPoints, fCtrs, fAreas, cellCtrs, cellVols);
    scalarField q(m.nCells(), GREAT);
    forAll(own, facei)
    {
        const scalar vo0 = repairPyramids0Own_[facei];
        if (vo0 > 0)
        {
            const scalar vo =
                (fAreas[facei] & (fCtrs[facei] - cellCtrs[own[facei]]))/3;
            q[own[facei]] = min(q[own[facei]], vo/vo0);
        }
    }
    forAll(nei, facei)
    {
        const scalar vn0 = repairPyramids0Nei_[facei];
        if (vn0 > 0)
        {
            const scalar vn =
                (fAreas[facei] & (cellCtrs[nei[facei]] - fCtrs[facei]))/3;
            q[nei[facei]] = min(q[nei[facei]], vn/vn0);
        }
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
            << sig(shapeRepair_.minQuality).c_str() << " (worst "
            << sig(worst).c_str()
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
    const labelList& own = mesh().faceOwner();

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
        // Its faces, turned to point out of it (a face's normal points out
        // of its owner)
        cellCode.append(cells[celli].size());
        for (const label facei : cells[celli])
        {
            const face& f = faces[facei];
            cellCode.append(f.size());
            if (own[facei] == celli)
            {
                forAll(f, k)
                {
                    cellCode.append(nodeOf[f[k]]);
                }
            }
            else
            {
                forAllReverse(f, k)
                {
                    cellCode.append(nodeOf[f[k]]);
                }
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
        settings.targetQuality = shapeRepair_.minQuality;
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
    if
    (
        !markRepairRegion
        (
            cellPyramidQualities(newPoints), regionCell, nBad, nRegion
        )
    )
    {
        return;
    }
    const scalar findTime = timer.elapsedTime();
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
    const scalar packTime = timer.elapsedTime();
    const pointField mine(solveRepair(nodeData, cellCodes, outcome, nMoving));
    const scalar solveTime = timer.elapsedTime() - packTime;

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
        << sig(shapeRepair_.minQuality).c_str() << ", region " << nRegion
        << " cells, " << nMoving << " points free, worst quality "
        << sig(outcome.minQualityBefore).c_str() << " -> "
        << sig(outcome.minQualityAfter).c_str()
        << (outcome.applied ? "" : " (not better: not applied)") << ", "
        << outcome.iterations << " iterations (" << outcome.evaluations
        << " evaluations) in " << outcome.passes << " passes, "
        << sig(timer.elapsedTime()).c_str() << " s (finding the cells "
        << sig(findTime).c_str()
        << " s, the problem solved " << sig(solveTime).c_str() << " s)"
        << endl;
}

// ************************************************************************* //
