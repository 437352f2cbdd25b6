/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Sliding patches: the static patches whose pointDisplacement condition
    is slip or fixedNormalSlip, and the symmetry patches.  Their points are
    not centres: they take the interpolated displacement without its
    normal component (findSlidingPoints, Constraints.C), and on a curved
    patch the moved point is put back on the patch's reference surface
    (rbfq::SlidingSurface, the patch gathered over all processors, so the
    result does not depend on the decomposition).  Everything is computed
    from the reference points (points0), so a restart repeats it.  The
    correction of the cells next to them is in
    rbfQuaternionMotionSolverSlidingCorrection.C.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "syncTools.H"
#include "OStringStream.H"
#include "IStringStream.H"


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::readSlipPatches()
{
    // Static patches with a sliding condition slide: they leave the static
    // patches (their points are not centres), whether a group, a pattern
    // or the default selected them
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    DynamicList<label> fixedIDs;
    DynamicList<label> slipIDs;
    for (const label patchi : staticPatchIDs_)
    {
        const word& t = pointDisplacement_.boundaryField()[patchi].type();
        if (t == "slip" || t == "fixedNormalSlip")
        {
            slipIDs.append(patchi);
        }
        else
        {
            fixedIDs.append(patchi);
        }
    }
    // Also those that no selection took in
    forAll(pbm, patchi)
    {
        const word& t = pointDisplacement_.boundaryField()[patchi].type();
        if
        (
            (t == "slip" || t == "fixedNormalSlip")
         && !slipIDs.found(patchi)
         && !movingPatchIDs_.found(patchi)
        )
        {
            slipIDs.append(patchi);
        }
    }
    staticPatchIDs_.transfer(fixedIDs);
    slipPatchIDs_.transfer(slipIDs);

    // fixedNormalSlip: only its zero normal motion is followed
    for (const label patchi : slipPatchIDs_)
    {
        if (pointDisplacement_.boundaryField()[patchi].type() == "slip")
        {
            continue;
        }
        (void)fixedNormalSlipNormal(patchi);
    }
}


Foam::vector Foam::rbfQuaternionMotionSolver::fixedNormalSlipNormal
(
    const label patchi
) const
{
    // The condition's n (and fixedValue, from v2006) are private: read
    // them back from what it writes
    const pointPatchVectorField& ppf =
        pointDisplacement_.boundaryField()[patchi];
    OStringStream os;
    ppf.write(os);
    IStringStream is(os.str());
    dictionary d(is);
    d.name() =
        pointDisplacement_.objectPath()/"boundaryField"
       /mesh().boundaryMesh()[patchi].name();

    vector n = d.get<vector>("n");
    const vector fixedValue = d.getOrDefault<vector>("fixedValue", Zero);
    if (mag(n) < VSMALL)
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: patch '" << mesh().boundaryMesh()[patchi].name()
            << "': the fixedNormalSlip condition's n is zero." << nl
            << exit(FatalIOError);
    }
    n /= mag(n);
    if (mag(n & fixedValue) > SMALL*max(mag(fixedValue), scalar(1)))
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: patch '" << mesh().boundaryMesh()[patchi].name()
            << "': the fixedNormalSlip condition's fixedValue " << fixedValue
            << " has a normal component (along n " << n << "): this solver"
            << " follows only a zero normal motion (the points slide in"
            << " the plane normal to n)." << nl
            << "Give fixedValue (0 0 0), or make the patch a moving patch"
            << " (a solidBodyMotionFunction in movingPatches)." << nl
            << exit(FatalIOError);
    }
    return n;
}


rbfq::BoundarySurface Foam::rbfQuaternionMotionSolver::gatheredPatch
(
    const polyPatch& pp,
    const scalar mergeTol,
    std::vector<std::vector<int>>& map
) const
{
    // Every processor's piece of the patch (reference points, local
    // faces), merged: the same surface on every processor
    const label nProcs = Pstream::nProcs();
    List<pointField> procPoints(nProcs);
    List<faceList> procFaces(nProcs);
    procPoints[Pstream::myProcNo()] = pointField(refPoints0(), pp.meshPoints());
    procFaces[Pstream::myProcNo()] = pp.localFaces();
    Pstream::gatherList(procPoints);
    Pstream::scatterList(procPoints);
    Pstream::gatherList(procFaces);
    Pstream::scatterList(procFaces);

    std::vector<rbfq::PointArray> pieces;
    std::vector<rbfq::BoundarySurface::FaceList> pieceFaces;
    forAll(procPoints, proci)
    {
        pieces.push_back(rbfqConvert::toArray(procPoints[proci]));
        pieceFaces.push_back(rbfqConvert::toFaces(procFaces[proci]));
    }
    return rbfq::BoundarySurface::merged(pieces, pieceFaces, mergeTol, map);
}


Foam::tmp<Foam::vectorField> Foam::rbfQuaternionMotionSolver::slidingNormals
(
    const label patchi,
    label& surfacei
)
{
    const polyPatch& pp = mesh().boundaryMesh()[patchi];
    const labelList& mp = pp.meshPoints();
    surfacei = -1;

    // The unit normals of the patch's local points, from the reference
    pointField local(mp.size(), Zero);
    if (isA<symmetryPlanePolyPatch>(pp))
    {
        // The plane's, from the processors that have faces of it
        vector n
        (
            pp.size() ? refCast<const symmetryPlanePolyPatch>(pp).n() : Zero
        );
        reduce(n, maxMagSqrOp<vector>());
        local = n;
    }
    else if
    (
        pointDisplacement_.boundaryField()[patchi].type() == "fixedNormalSlip"
    )
    {
        local = fixedNormalSlipNormal(patchi);
    }
    else
    {
        // slip and symmetry: the patch gathered over the processors, so the
        // normals and the surface are the same everywhere
        std::vector<std::vector<int>> map;
        const rbfq::BoundarySurface merged
        (
            gatheredPatch(pp, mergeTolerance(), map)
        );
        if (merged.faces().empty())
        {
            return tmp<vectorField>(new vectorField(mesh().nPoints(), Zero));
        }
        rbfq::SlidingSurface surface(merged);
        const rbfq::PointArray pn = merged.pointNormals(merged.points());
        const std::vector<int>& mine = map[Pstream::myProcNo()];
        forAll(mp, i)
        {
            const rbfq::Vec3 n =
                surface.planar()
              ? surface.normal()
              : rbfq::Vec3(pn.row(mine[i]).transpose());
            local[i] = vector(n(0), n(1), n(2));
        }
        if (!surface.planar())
        {
            surfacei = label(slidingSurfaces_.size());
            slidingSurfaces_.push_back(std::move(surface));
        }
    }

    // A wedge mesh slides in its slab: a plane's or fixedNormalSlip's
    // normal (physical) in the meridional plane at each point; the
    // gathered patch (refPoints0) is in the slab already
    const bool physical =
        isA<symmetryPlanePolyPatch>(pp)
     || pointDisplacement_.boundaryField()[patchi].type() == "fixedNormalSlip";
    if (wedge_.active() && physical)
    {
        forAll(mp, i)
        {
            local[i] = rbfqConvert::toVector
            (
                wedge_.meridional
                (
                    rbfqConvert::toVec3(points0()[mp[i]]),
                    rbfqConvert::toVec3(local[i])
                )
            );
        }
    }

    // In 2D (and in a wedge's slab) the normals are in the plane
    if (emptyDir_ >= 0)
    {
        local.replace(emptyDir_, scalar(0));
    }
    local /= max(mag(local), VSMALL);

    // Over the mesh points, the same on every processor that has a point
    tmp<vectorField> tn(new vectorField(mesh().nPoints(), Zero));
    UIndirectList<vector>(tn.ref(), mp) = local;
    syncTools::syncPointList
    (
        mesh(), tn.ref(), maxMagSqrEqOp<vector>(), vector::zero
    );
    return tn;
}


void Foam::rbfQuaternionMotionSolver::slideOnSurfaces(vectorField& disp) const
{
    // The points of curved sliding patches back on the patches' reference
    // surfaces (those of planar ones are on their planes already)
    std::vector<const rbfq::SlidingSurface*> on;
    forAll(slidingPoints_, k)
    {
        const labelList& surfaces = slidingPointSurfaces_[k];
        if (surfaces.empty())
        {
            continue;
        }
        on.clear();
        scalar tol = 0;
        for (const label s : surfaces)
        {
            on.push_back(&slidingSurfaces_[s]);
            tol = max(tol, 1e-13*slidingSurfaces_[s].extent());
        }
        const label pointi = slidingPoints_[k];
        vector& v = disp[pointi];
        const rbfq::Vec3 d = rbfq::SlidingSurface::slide
        (
            rbfqConvert::toVec3(refPoints0()[pointi]),
            rbfqConvert::toVec3(v),
            Eigen::Matrix3d::Identity(),
            on,
            tol
        );
        v = vector(d(0), d(1), d(2));
        if (emptyDir_ >= 0)
        {
            v[emptyDir_] = 0;
        }
    }
}


void Foam::rbfQuaternionMotionSolver::logSliding
(
    const labelList& patchCounts,
    const labelList& patchSurface,
    const label nMultiple
) const
{
    // Per patch: its sliding points (counted once over the processors),
    // its kind, planar or curved
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    std::string text;
    label total = 0;
    forAll(patchCounts, patchi)
    {
        const label n = patchCounts[patchi];
        if (n == 0)
        {
            continue;
        }
        total += n;
        const word& t = pointDisplacement_.boundaryField()[patchi].type();
        const std::string kind =
            isA<symmetryPlanePolyPatch>(pbm[patchi]) ? "symmetryPlane"
          : isA<symmetryPolyPatch>(pbm[patchi]) ? "symmetry"
          : std::string(t);
        text +=
            std::string(text.empty() ? "" : ", ") + std::to_string(n) + " on "
          + pbm[patchi].name() + " (" + kind
          + (
                t == "fixedNormalSlip" ? ", in the plane normal to its n"
              : patchSurface[patchi] >= 0 ? ", curved" : ", planar"
            )
          + ")";
    }
    if (total)
    {
        Info<< "rbfQuaternion: sliding points: " << text.c_str() << "; "
            << nMultiple << " of them on two or more (along their"
            << " intersection)" << endl;
    }
}

// ************************************************************************* //
