/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The check of every step's moved mesh (checkMotion warn | stop).

    The verdict is polyMesh::checkMeshMotion's, on every cell and face, with
    its arithmetic and the rules of rbfq::MeshValidity (which the quality
    function object's MeshQuality uses too): a cell volume below VSMALL, a
    face area below VSMALL, a face pyramid below -SMALL (checkFacePyramids:
    face centre and area normal as face::centre and face::areaNormal give
    them, apex the cell centre) or a face more than 90 degrees non-orthogonal (internal and
    coupled faces, primitiveMeshTools::faceOrthogonality <= SMALL).  The
    geometry of the moved points is OpenFOAM's own (the face centres and
    areas, cell centres and volumes of checkMeshMotion, checkMesh and
    fvMesh).  What it leaves out is checkMeshMotion's overhead only: the
    face centre and area normal computed again for each side's face
    pyramid (here: not at all for a triangle, the centre once for other
    faces), the statistics (minima, maxima, average non-orthogonality)
    with their eleven reductions, the per-face master flags.  On a valid
    mesh the whole check is one pass over the cells and one over the faces,
    and one reduction; when something fails, the cells flagged in that
    pass are counted and all counts reduced for the message, which also
    says where the worst flagged cell is (worstCellText: the smallest ratio
    of moved to previous volume, reduced over the processors, and the
    distances to the two closest moving or static patches).

    With the class's debug switch on (DebugSwitches { rbfQuaternion 1; }
    in system/controlDict, the library loaded with libs there), every step
    also runs checkMeshMotion, logs both verdicts and times, and stops if
    they differ.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "coupledPolyPatch.H"
#include "primitiveMeshTools.H"
#include "rbfqFoamCompat.H"
#include "syncTools.H"
#include "clockTime.H"
#include "MeshValidity.H"

#include <type_traits>
#include <vector>

// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * //

namespace
{

// Failures by kind: cells of non-positive volume, wrongly oriented face
// pyramids (checkMesh's count: per face and side), faces of zero area,
// faces more than 90 degrees non-orthogonal (a coupled face counted on its
// owner side), and these two on the other side of a coupled face (part of
// the verdict, as in checkMeshMotion, which checks both sides, but not of
// the counts)
enum failureKind { VOLUME, PYRAMID, AREA, NONORTHO, OTHERSIDE, NKINDS };

// The flags of a cell that fails
enum cellFlag : unsigned char { BADVOLUME = 1, BADPYRAMID = 2 };


// One pass over the cells and faces: the failures of each kind, and in
// badCell (all 0 on entry) the flags of the cells that fail
Foam::labelList countFailures
(
    const Foam::polyMesh& mesh,
    const Foam::pointField& p,
    const Foam::vectorField& fCtrs,
    const Foam::vectorField& fAreas,
    const Foam::vectorField& cellCtrs,
    const Foam::scalarField& cellVols,
    const Foam::pointField& nbrCellCtrs,
    std::vector<unsigned char>& badCell
)
{
    using namespace Foam;

    labelList n(NKINDS, Zero);

    forAll(cellVols, celli)
    {
        if (rbfq::MeshValidity::badVolume(cellVols[celli]))
        {
            ++n[VOLUME];
            badCell[celli] |= BADVOLUME;
        }
    }

    const faceList& faces = mesh.faces();
    const labelList& own = mesh.faceOwner();
    const labelList& nei = mesh.faceNeighbour();
    const label nInternal = mesh.nInternalFaces();

    // checkFacePyramids' pyramid of a face and a cell centre: (1/3) N.(c - C)
    // with the face's area normal N and centre C as face::areaNormal and
    // face::centre give them.  For a triangle these are fAreas and fCtrs
    // exactly.  For other faces fAreas is face::areaNormal's sum (the same
    // triangles about the average point, halved at the end instead of term
    // by term: an exact scaling) when the geometry is computed in scalar
    // itself; the centre is computed otherwise, so it is recomputed
    constexpr bool sameNormal = std::is_same<solveScalar, scalar>::value;
    point C;
    vector N;
    auto pyramidBase = [&](const label facei)
    {
        const face& f = faces[facei];
        if (f.size() == 3)
        {
            C = fCtrs[facei];
            N = fAreas[facei];
        }
        else
        {
            C = f.centre(p);
            N = sameNormal ? fAreas[facei] : f.areaNormal(p);
        }
    };
    auto wrongPyramid = [&](const label celli, const bool owner)
    {
        const scalar v =
            rbfq::MeshValidity::pyramidVolume(N & (cellCtrs[celli] - C));
        if
        (
            owner
          ? rbfq::MeshValidity::wrongOwnerPyramid(v)
          : rbfq::MeshValidity::wrongNeighbourPyramid(v)
        )
        {
            ++n[PYRAMID];
            badCell[celli] |= BADPYRAMID;
        }
    };

    for (label facei = 0; facei < nInternal; ++facei)
    {
        const vector& S = fAreas[facei];
        if (rbfq::MeshValidity::badArea(mag(S)))
        {
            ++n[AREA];
        }
        pyramidBase(facei);
        wrongPyramid(own[facei], true);
        wrongPyramid(nei[facei], false);
        if
        (
            rbfq::MeshValidity::nonOrthogonal
            (
                primitiveMeshTools::faceOrthogonality
                (
                    cellCtrs[own[facei]], cellCtrs[nei[facei]], S
                )
            )
        )
        {
            ++n[NONORTHO];
        }
    }

    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const bool coupled = pp.coupled();
        const bool master =
            coupled && refCast<const coupledPolyPatch>(pp).owner();

        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const vector& S = fAreas[facei];

            // A coupled face counts once (on its owner side), as in serial
            const label counted = (master || !coupled) ? AREA : OTHERSIDE;
            if (rbfq::MeshValidity::badArea(mag(S)))
            {
                ++n[counted];
            }
            pyramidBase(facei);
            wrongPyramid(own[facei], true);
            if
            (
                coupled
             && rbfq::MeshValidity::nonOrthogonal
                (
                    primitiveMeshTools::faceOrthogonality
                    (
                        cellCtrs[own[facei]], nbrCellCtrs[facei - nInternal], S
                    )
                )
            )
            {
                ++n[master ? NONORTHO : OTHERSIDE];
            }
        }
    }

    return n;
}


// The worst invalid cell: the smallest ratio of its moved volume to its
// volume before the step, then its moved centre; the smaller ratio wins a
// reduction over the processors (the centre breaks a tie)
typedef Foam::FixedList<Foam::scalar, 4> worstCell;

struct worstCellOp
{
    worstCell operator()(const worstCell& a, const worstCell& b) const
    {
        for (int i = 0; i < 4; ++i)
        {
            if (a[i] != b[i])
            {
                return a[i] < b[i] ? a : b;
            }
        }
        return a;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::string Foam::rbfQuaternionMotionSolver::worstCellText
(
    const pointField& newPoints,
    const vectorField& cellCtrs,
    const scalarField& cellVols,
    const std::vector<unsigned char>& badCell
) const
{
    const polyMesh& m = mesh();
    const scalarField& oldVols = m.cellVolumes();

    worstCell worst(VGREAT);
    forAll(cellVols, celli)
    {
        if (badCell[celli] != 0)
        {
            // A cell already invalid before the step (checkMotion warn
            // went on) has no ratio: it ranks first, as -GREAT (dividing
            // by a vanishing volume would overflow)
            const scalar ratio =
            (
                oldVols[celli] > VSMALL
              ? cellVols[celli]/oldVols[celli]
              : -GREAT
            );
            const point& c = cellCtrs[celli];
            worstCell here;
            here[0] = ratio;
            here[1] = c.x();
            here[2] = c.y();
            here[3] = c.z();
            worst = worstCellOp()(worst, here);
        }
    }
    reduce(worst, worstCellOp());
    const point c(worst[1], worst[2], worst[3]);

    // Its distance to each moving and static patch (their moved points; in
    // a 2D case in the plane): the smallest over the processors, whatever
    // the decomposition
    labelList patchIDs(movingPatchIDs_);
    patchIDs.append(staticPatchIDs_);
    scalarList dist(patchIDs.size(), VGREAT);
    forAll(patchIDs, i)
    {
        for (const label pointi : m.boundaryMesh()[patchIDs[i]].meshPoints())
        {
            vector r(newPoints[pointi] - c);
            if (emptyDir_ >= 0)
            {
                r[emptyDir_] = 0;
            }
            dist[i] = min(dist[i], mag(r));
        }
    }
    Pstream::listCombineGather(dist, minEqOp<scalar>());
    rbfqCompat::broadcastList(dist);

    OStringStream os;
    if (worst[0] > -GREAT)
    {
        os  << "; the worst cell (moved volume " << sig(worst[0]).c_str()
            << " of its volume before the step) is centred at (";
    }
    else
    {
        os  << "; the worst cell (invalid before the step already) is"
            << " centred at (";
    }
    os
        << sig(c.x() + 0.0, 4).c_str() << ' ' << sig(c.y() + 0.0, 4).c_str()
        << ' ' << sig(c.z() + 0.0, 4).c_str() << ')';
    // The two closest patches, closest first
    labelList order;
    sortedOrder(dist, order);
    for (label k = 0; k < min(order.size(), label(2)); ++k)
    {
        const label i = order[k];
        os  << (k == 0 ? ", " : " and ") << sig(dist[i]).c_str()
            << " from " << (i < movingPatchIDs_.size() ? "moving" : "static")
            << " patch " << m.boundaryMesh()[patchIDs[i]].name();
    }
    return os.str();
}


void Foam::rbfQuaternionMotionSolver::checkMovedMesh
(
    const pointField& newPoints
)
{
    const polyMesh& m = mesh();
    clockTime timer;

    vectorField& fCtrs = checkFaceCentres_;
    vectorField& fAreas = checkFaceAreas_;
    vectorField& cellCtrs = checkCellCentres_;
    scalarField& cellVols = checkCellVolumes_;
    rbfqCompat::movedGeometry
    (
        m, newPoints, fCtrs, fAreas, cellCtrs, cellVols
    );

    // The cell centres across coupled (processor) faces: a collective
    // exchange in parallel
    bool coupled = Pstream::parRun();
    for (const polyPatch& pp : m.boundaryMesh())
    {
        coupled = coupled || pp.coupled();
    }
    pointField nbrCellCtrs;
    if (coupled)
    {
        syncTools::swapBoundaryCellPositions(m, cellCtrs, nbrCellCtrs);
    }

    std::vector<unsigned char> badCell(m.nCells(), 0);
    labelList n
    (
        countFailures
        (
            m, newPoints, fCtrs, fAreas, cellCtrs, cellVols, nbrCellCtrs,
            badCell
        )
    );
    const label nFailures = returnReduce
    (
        n[VOLUME] + n[PYRAMID] + n[AREA] + n[NONORTHO] + n[OTHERSIDE],
        sumOp<label>()
    );

    if (debug)
    {
        const scalar leanTime = timer.elapsedTime();
        clockTime fullTimer;
        const bool full = m.checkMeshMotion(newPoints, false);
        const scalar fullTime = fullTimer.elapsedTime();
        Info<< "rbfQuaternion: check at time " << m.time().timeName()
            << ": invalid " << (nFailures > 0) << " in "
            << sig(leanTime).c_str() << " s; checkMeshMotion: invalid "
            << full << " in " << sig(fullTime).c_str() << " s" << endl;
        if (full != (nFailures > 0))
        {
            FatalErrorInFunction
                << "rbfQuaternion: at time " << m.time().timeName()
                << " the motion check (" << nFailures << " failures) and"
                << " polyMesh::checkMeshMotion (invalid " << full << ")"
                << " disagree." << nl << exit(FatalError);
        }
    }

    if (nFailures == 0)
    {
        return;
    }

    // The invalid cells, and those with a wrong face pyramid
    label nBadCells = 0;
    label nPyramidCells = 0;
    for (const unsigned char flags : badCell)
    {
        nBadCells += (flags != 0);
        nPyramidCells += ((flags & BADPYRAMID) != 0);
    }
    n.append(nBadCells);
    n.append(nPyramidCells);
    Pstream::listCombineGather(n, plusEqOp<label>());
    rbfqCompat::broadcastList(n);

    OStringStream what;
    what<< "at time " << m.time().timeName()
        << " the motion gives an invalid mesh: " << n[NKINDS]
        << " invalid cells (" << n[VOLUME] << " of zero or negative volume, "
        << n[NKINDS + 1] << " with wrongly oriented face pyramids), "
        << n[PYRAMID] << " wrongly oriented face pyramids, " << n[AREA]
        << " faces of zero area, " << n[NONORTHO]
        << " faces more than 90 degrees non-orthogonal"
        << worstCellText(newPoints, cellCtrs, cellVols, badCell).c_str();

    if (checkMotion_ == "stop")
    {
        FatalErrorInFunction
            << "rbfQuaternion: " << what.str().c_str() << "." << nl
            << "The mesh has not been moved.  This boundary motion is"
            << " beyond what these settings can follow: try "
            << motion_->method().remedies().c_str() << "." << nl
            << "(checkMotion stop; 'warn' reports and goes on.)" << nl
            << exit(FatalError);
    }

    WarningInFunction
        << "rbfQuaternion: " << what.str().c_str()
        << "; run checkMesh on it."
        << " (checkMotion stop ends the run before such a mesh is used.)"
        << endl;
}


// ************************************************************************* //
