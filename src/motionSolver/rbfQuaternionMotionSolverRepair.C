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
    reference cell, turned; negative when inverted).  The points that move are the solver's free points
    whose every cell is in the repaired region: the points of moving and
    static patches keep their motion exactly, the cells outside the region
    keep their shape bit for bit.  In 2D the front and back points of a
    column move together and in the plane; points of symmetry patches
    slide in their planes.

    Parallel: the region's cells are gathered on the master, their points
    identified by their reference coordinates and ordered by them, the
    tetrahedra ordered by their points: the problem and so the result do
    not depend on the decomposition (a decomposition gives the serial
    points bitwise).  The region is small (a few rings around the bad
    cells); more than maxCells cells are not gathered (a warning).

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamMessages.H"
#include "ShapeOptimiser.H"
#include "syncTools.H"
#include "clockTime.H"
#include "IPstream.H"
#include "OPstream.H"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

typedef std::array<Foam::scalar, 3> Key;

//- Per node of the region: 3 reference, 3 current, 3 key of its variable,
//  9 projection, 1 free flag
const int nodeWidth = 19;

} // End anonymous namespace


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


void Foam::rbfQuaternionMotionSolver::repairShapes(vectorField& disp)
{
    const clockTime timer;
    const pointField& ref = points0();
    const pointField newPoints(ref + disp);
    const label nPoints = mesh().nPoints();
    const faceList& faces = mesh().faces();
    const cellList& cells = mesh().cells();
    const labelListList& cellPts = mesh().cellPoints();

    // Cells below minQuality
    const scalarField q(cellShapeQualities(newPoints));
    boolList regionCell(mesh().nCells(), false);
    label nBad = 0;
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
        return;
    }

    // layers rings of cells around them (through shared points, across
    // processors)
    boolList pointMark(nPoints, false);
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
    label nRegion = 0;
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
        return;
    }

    // A point may move if the solver moves it and every cell around it (on
    // every processor) is in the region
    boolList blocked(nPoints, true);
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

    labelList slideIndex(nPoints, -1);
    forAll(slidingPoints_, k)
    {
        slideIndex[slidingPoints_[k]] = k;
    }
    tensor planeProjection(I);
    if (emptyDir_ >= 0)
    {
        planeProjection[4*emptyDir_] = 0;
    }

    // This processor's part: the region's points and cells
    labelList nodeOf(nPoints, -1);
    DynamicList<label> nodePoints;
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
    scalarField nodeData(nodeWidth*nodePoints.size());
    forAll(nodePoints, n)
    {
        const label p = nodePoints[n];
        scalar* d = &nodeData[nodeWidth*n];
        const point var(project(ref[p]));
        tensor P(planeProjection);
        if (slideIndex[p] >= 0)
        {
            P = slidingProjections_[slideIndex[p]] & planeProjection;
        }
        for (direction k = 0; k < 3; ++k)
        {
            d[k] = ref[p][k];
            d[3 + k] = newPoints[p][k];
            d[6 + k] = var[k];
        }
        for (direction k = 0; k < 9; ++k)
        {
            d[9 + k] = P[k];
        }
        d[18] = blocked[p] ? 0 : 1;
    }

    const label nProcs = Pstream::nProcs();
    List<scalarField> allNodes(nProcs);
    List<labelList> allCells(nProcs);
    allNodes[Pstream::myProcNo()].transfer(nodeData);
    allCells[Pstream::myProcNo()].transfer(cellCode);
    Pstream::gatherList(allNodes);
    Pstream::gatherList(allCells);

    // The master builds the problem in an order of the reference
    // coordinates alone, optimises, and sends each processor its points
    List<pointField> result(nProcs);
    rbfq::ShapeOptimiser::Result outcome;
    label nMoving = 0;
    if (Pstream::master())
    {
        std::map<Key, int> canon;
        for (label proc = 0; proc < nProcs; ++proc)
        {
            const scalarField& nd = allNodes[proc];
            for (label n = 0; n < nd.size()/nodeWidth; ++n)
            {
                const scalar* d = &nd[nodeWidth*n];
                canon.emplace(Key{{d[0], d[1], d[2]}}, 0);
            }
        }
        int index = 0;
        for (auto& kv : canon)
        {
            kv.second = index++;
        }
        const int nNodes = index;
        rbfq::PointArray refNodes(nNodes, 3), curNodes(nNodes, 3);
        std::vector<char> isFree(nNodes, 1);
        std::vector<Key> varKey(nNodes);
        std::vector<Eigen::Matrix3d> nodeProjection(nNodes);
        List<labelList> procCanon(nProcs);
        for (label proc = 0; proc < nProcs; ++proc)
        {
            const scalarField& nd = allNodes[proc];
            procCanon[proc].setSize(nd.size()/nodeWidth);
            forAll(procCanon[proc], n)
            {
                const scalar* d = &nd[nodeWidth*n];
                const int c = canon[Key{{d[0], d[1], d[2]}}];
                procCanon[proc][n] = c;
                for (int k = 0; k < 3; ++k)
                {
                    refNodes(c, k) = d[k];
                    curNodes(c, k) = d[3 + k];
                }
                varKey[c] = Key{{d[6], d[7], d[8]}};
                for (int r = 0; r < 3; ++r)
                {
                    for (int s = 0; s < 3; ++s)
                    {
                        nodeProjection[c](r, s) = d[9 + 3*r + s];
                    }
                }
                isFree[c] = isFree[c] && d[18] > 0.5;
            }
        }

        // Variables: one per variable key of the free nodes, in key order
        std::map<Key, int> varIndex;
        for (int c = 0; c < nNodes; ++c)
        {
            if (isFree[c])
            {
                varIndex.emplace(varKey[c], 0);
            }
        }
        std::vector<Eigen::Matrix3d> projection;
        for (auto& kv : varIndex)
        {
            kv.second = static_cast<int>(projection.size());
            projection.push_back(Eigen::Matrix3d::Identity());
        }
        std::vector<int> variableOfNode(nNodes, -1);
        for (int c = 0; c < nNodes; ++c)
        {
            if (isFree[c])
            {
                variableOfNode[c] = varIndex[varKey[c]];
                projection[variableOfNode[c]] = nodeProjection[c];
                ++nMoving;
            }
        }

        // Tetrahedra (a, b, face centre, cell centre) with corners as
        // sorted node lists and a < b: the same whichever way a processor
        // stores the face (a face is reversed on one side of a processor
        // boundary).  The order of a tetrahedron's corners does not change
        // its map from the reference, only the rounding
        typedef std::vector<int> Corner;
        std::vector<std::array<Corner, 4>> tetCorners;
        for (label proc = 0; proc < nProcs; ++proc)
        {
            const labelList& code = allCells[proc];
            const labelList& pc = procCanon[proc];
            label i = 0;
            while (i < code.size())
            {
                Corner cc;
                const label nCp = code[i++];
                for (label k = 0; k < nCp; ++k)
                {
                    cc.push_back(pc[code[i++]]);
                }
                std::sort(cc.begin(), cc.end());
                const label nFaces = code[i++];
                for (label fi = 0; fi < nFaces; ++fi)
                {
                    const label nFp = code[i++];
                    Corner fp;
                    for (label k = 0; k < nFp; ++k)
                    {
                        fp.push_back(pc[code[i + k]]);
                    }
                    Corner fc(fp);
                    std::sort(fc.begin(), fc.end());
                    for (label k = 0; k < nFp; ++k)
                    {
                        const int a = fp[k], b = fp[(k + 1) % nFp];
                        tetCorners.push_back
                        ({{
                            {std::min(a, b)}, {std::max(a, b)}, fc, cc
                        }});
                    }
                    i += nFp;
                }
            }
        }
        std::set<Corner> cornerSet;
        for (const auto& t : tetCorners)
        {
            cornerSet.insert(t.begin(), t.end());
        }
        std::map<Corner, int> cornerIndex;
        std::vector<std::vector<int>> vertices;
        for (const Corner& c : cornerSet)
        {
            cornerIndex.emplace(c, static_cast<int>(vertices.size()));
            vertices.push_back(c);
        }
        std::vector<rbfq::ShapeOptimiser::Tet> tets;
        tets.reserve(tetCorners.size());
        for (const auto& t : tetCorners)
        {
            tets.push_back
            ({{
                cornerIndex[t[0]], cornerIndex[t[1]],
                cornerIndex[t[2]], cornerIndex[t[3]]
            }});
        }
        std::sort(tets.begin(), tets.end());

        const rbfq::ShapeOptimiser optimiser(refNodes, vertices, tets);
        rbfq::ShapeOptimiser::Settings settings;
        settings.maxIterations = shapeRepair_.maxIterations;
        outcome = optimiser.optimise
        (
            curNodes, variableOfNode, projection, settings
        );

        for (label proc = 0; proc < nProcs; ++proc)
        {
            const labelList& pc = procCanon[proc];
            result[proc].setSize(pc.size());
            forAll(pc, n)
            {
                result[proc][n] = point
                (
                    curNodes(pc[n], 0), curNodes(pc[n], 1), curNodes(pc[n], 2)
                );
            }
        }
        for (label proc = 1; proc < nProcs; ++proc)
        {
            OPstream toProc(Pstream::commsTypes::scheduled, proc);
            toProc << result[proc];
        }
    }
    else
    {
        IPstream fromMaster
        (
            Pstream::commsTypes::scheduled, Pstream::masterNo()
        );
        fromMaster >> result[Pstream::myProcNo()];
    }

    const pointField& mine = result[Pstream::myProcNo()];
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
