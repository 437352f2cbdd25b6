/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The steps of solve(): gather the boundary motion, call the core for the
    free points, write the boundary values back, repair and check the mesh,
    log.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamConvert.H"
#include "valuePointPatchFields.H"
#include "transformField.H"
#include "Pstream.H"
#include "clockTime.H"
#include "boundaryMotions.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::point Foam::rbfQuaternionMotionSolver::project(const point& p) const
{
    point q(p);
    if (emptyDir_ >= 0)
    {
        q[emptyDir_] = 0;
    }
    return q;
}


Foam::tmp<Foam::vectorField>
Foam::rbfQuaternionMotionSolver::patchDisplacement(const label m) const
{
    if (patchMotions_.set(m))
    {
        const labelList& meshPoints =
            mesh().boundaryMesh()[movingPatchIDs_[m]].meshPoints();
        const pointField localPoints0(points0(), meshPoints);
        return
            transformPoints(patchMotions_[m].transformation(), localPoints0)
          - localPoints0;
    }

    // The condition's own values (evaluated by solve), not the internal
    // field: at a point the patch shares with another patch the internal
    // field holds the value of whichever patch OpenFOAM evaluated last (the
    // order of constant/polyMesh/boundary), so a static patch after this
    // one would hold the shared points fixed
    return tmp<vectorField>
    (
        new vectorField
        (
            static_cast<const vectorField&>
            (
                refCast<const valuePointPatchVectorField>
                (
                    pointDisplacement_.boundaryField()[movingPatchIDs_[m]]
                )
            )
        )
    );
}


rbfq::PointArray Foam::rbfQuaternionMotionSolver::surfaceDisplacement
(
    const label m,
    const vectorField& localDisp
) const
{
    rbfq::PointArray disp;
    bool finite = true;
    if (patchMotions_.set(m) && !wedge_.active())
    {
        // A solid-body motion moves the gathered surface directly
        const tmp<pointField> tsp(rbfqConvert::toField(surfaces_[m].points()));
        disp = rbfqConvert::toArray
        (
            transformPoints(patchMotions_[m].transformation(), tsp()) - tsp()
        );
    }
    else
    {
        // A condition's values are local: gather them
        List<pointField> procDisp(Pstream::nProcs());
        // (on a wedge mesh as slab displacements: Wedge.C)
        procDisp[Pstream::myProcNo()] =
            wedge_.active() ? wedgeSlabDisplacement(m, localDisp) : localDisp;
        Pstream::gatherList(procDisp);
        Pstream::scatterList(procDisp);

        std::vector<rbfq::PointArray> pieces;
        forAll(procDisp, proci)
        {
            pieces.push_back(rbfqConvert::toArray(procDisp[proci]));
        }
        // Every processor's values are checked, not the merged ones: a
        // NaN on one processor's copy of a point another processor has
        // too would be lost in the merge (and comparing it there would
        // trip OpenFOAM's floating-point trap).  isFinite() classifies;
        // allFinite() computes x - x, which traps on an infinite value
        for (const rbfq::PointArray& piece : pieces)
        {
            finite = finite && piece.array().isFinite().all();
        }
        if (finite)
        {
            disp = rbfq::BoundarySurface::mergedPositions
            (
                pieces, pieceToMerged_[m], surfaces_[m].size()
            );
        }
    }
    if (!finite || !disp.array().isFinite().all())
    {
        FatalErrorInFunction
            << "rbfQuaternion: at time " << mesh().time().timeName()
            << " the displacement of moving patch '"
            << mesh().boundaryMesh()[movingPatchIDs_[m]].name()
            << "' is not finite (NaN or infinite values"
            << (patchMotions_.set(m) ? "" : " from its condition in ")
            << (patchMotions_.set(m) ? word::null : pointDisplacement_.name())
            << ")." << nl << "The mesh has not been moved." << nl
            << exit(FatalError);
    }
    plane_.project(disp);
    return disp;
}


Foam::rbfQuaternionMotionSolver::BoundaryMotion
Foam::rbfQuaternionMotionSolver::gatherBoundaryMotion() const
{
    BoundaryMotion b;
    b.surfaceDisp.resize(surfaces_.size());
    b.surfaceMotions.resize(surfaces_.size());
    b.localDisp.setSize(movingPatchIDs_.size());

    const rbfq::Vec3 planeNormal(plane_.normal());
    forAll(movingPatchIDs_, m)
    {
        b.localDisp[m] = patchDisplacement(m);
        b.surfaceDisp[m] = surfaceDisplacement(m, b.localDisp[m]);
        if (b.surfaceDisp[m].rows())
        {
            b.maxDisp = max
            (
                b.maxDisp,
                b.surfaceDisp[m].rowwise().norm().maxCoeff()
            );
        }

        const rbfq::PointArray deformed =
            surfaces_[m].points() + b.surfaceDisp[m];
        try
        {
            b.surfaceMotions[m] = rbfq::boundaryMotions
            (
                surfaces_[m],
                deformed,
                plane_.planar() ? &planeNormal : nullptr
            );
        }
        catch (const rbfq::Error& err)
        {
            FatalErrorInFunction
                << "rbfQuaternion: boundary motion of patch '"
                << mesh().boundaryMesh()[movingPatchIDs_[m]].name()
                << "' at time " << mesh().time().timeName() << ": "
                << err.what() << nl << "The mesh has not been moved." << nl
                << exit(FatalError);
        }
    }
    return b;
}


void Foam::rbfQuaternionMotionSolver::moveFreePoints
(
    const BoundaryMotion& boundary,
    rbfq::MeshMotion::Timings& timings
)
{
    rbfq::PointArray centreDisp;
    std::vector<rbfq::RigidMotion> centreMotions;
    rbfq::PointArray freeDisp(motion_->nPoints(), 3);
    try
    {
        centres_->motions
        (
            boundary.surfaceDisp, boundary.surfaceMotions,
            centreDisp, centreMotions
        );
        motion_->solve(centreDisp, centreMotions, freeDisp, timings);
        storeState();
    }
    catch (const rbfq::Error& err)
    {
        FatalErrorInFunction
            << "rbfQuaternion: at time " << mesh().time().timeName() << ": "
            << err.what() << nl << "The mesh has not been moved." << nl
            << exit(FatalError);
    }

    vectorField& disp = pointDisplacement_.primitiveFieldRef();
    forAll(freePoints_, i)
    {
        const label u = freeToUnique_[i];
        vector v(freeDisp(u, 0), freeDisp(u, 1), freeDisp(u, 2));
        if (emptyDir_ >= 0)
        {
            v[emptyDir_] = 0;
        }
        disp[freePoints_[i]] = v;
    }

    // Points of sliding patches stay on them (Sliding.C; on a wedge mesh
    // in its slab)
    slidePoints(disp);

    // A wedge mesh's slab displacements at each point's own angle
    if (wedge_.active())
    {
        wedgeToPhysical(freePoints_, disp);
    }
}


void Foam::rbfQuaternionMotionSolver::setBoundaryValues
(
    List<vectorField>& localDisp
)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    vectorField& disp = pointDisplacement_.primitiveFieldRef();
    typename pointVectorField::Boundary& bf =
        pointDisplacement_.boundaryFieldRef();

    forAll(staticPatchIDs_, s)
    {
        const label patchi = staticPatchIDs_[s];
        UIndirectList<vector>(disp, pbm[patchi].meshPoints()) = Zero;
        if (isA<valuePointPatchVectorField>(bf[patchi]))
        {
            refCast<valuePointPatchVectorField>(bf[patchi]) ==
                vectorField(pbm[patchi].nPoints(), Zero);
        }
    }
    forAll(movingPatchIDs_, m)
    {
        const label patchi = movingPatchIDs_[m];
        vectorField& pd = localDisp[m];
        if (wedge_.active())
        {
            wedgeBoundaryDisplacement(m, pd);
        }
        else if (emptyDir_ >= 0)
        {
            pd.replace(emptyDir_, scalar(0));
        }
        UIndirectList<vector>(disp, pbm[patchi].meshPoints()) = pd;
        if
        (
            patchMotions_.set(m)
         && isA<valuePointPatchVectorField>(bf[patchi])
        )
        {
            refCast<valuePointPatchVectorField>(bf[patchi]) == pd;
        }
    }
}


Foam::rbfQuaternionMotionSolver::StepTimes
Foam::rbfQuaternionMotionSolver::repairAndCheck()
{
    StepTimes times;

    // Cells the interpolation left badly shaped take back their reference
    // shapes (rbfQuaternionMotionSolverRepair.C)
    if (shapeRepair_.active)
    {
        const clockTime repairTimer;
        repairShapes(pointDisplacement_.primitiveFieldRef());
        slideOnSurfaces(pointDisplacement_.primitiveFieldRef());
        times.repair = repairTimer.elapsedTime();
    }

    // The moved mesh must be valid: never move it silently into inverted
    // cells (rbfQuaternionMotionSolverCheck.C)
    if (checkMotion_ != "none")
    {
        const clockTime checkTimer;
        checkMovedMesh(curPoints());
        times.check = checkTimer.elapsedTime();
    }
    return times;
}


void Foam::rbfQuaternionMotionSolver::logStep
(
    const scalar totalTime,
    const rbfq::MeshMotion::Timings& timings,
    const StepTimes& times,
    const scalar maxBoundaryDisp
) const
{
    const rbfq::RbfInterpolator* rbf = motion_->interpolation().interpolator();
    const int refinements = rbf ? rbf->refinements() : 0;
    if (!motion_->interpolation().lastEvent().empty())
    {
        Info<< "rbfQuaternion: data reduction at time "
            << mesh().time().timeName() << ": "
            << motion_->interpolation().lastEvent().c_str()
            << ", condition estimate "
            << sig(rbf ? rbf->conditionEstimate() : 0, 2).c_str() << endl;
    }

    const scalar repairTime = times.repair;
    const scalar checkTime = times.check;
    // The step is the time index: after a restart it counts on from the
    // start time's (read back from <time>/uniform/time)
    Info<< "rbfQuaternion: step " << mesh().time().timeIndex() << " time "
        << mesh().time().timeName()
        << ": solve " << sig(timings.fit).c_str() << " s"
        << (
               refinements
             ? " (" + std::to_string(refinements) + " refinement steps)"
             : std::string()
           ).c_str()
        << ", evaluate " << sig(timings.evaluate).c_str()
        << " s, blend " << sig(timings.blend).c_str()
        << " s, total " << sig(totalTime).c_str() << " s"
        << (
               checkTime >= 0 || repairTime >= 0
             ? " ("
             + (repairTime >= 0 ? "shape repair " + sig(repairTime) + " s" : "")
             + (checkTime >= 0 && repairTime >= 0 ? ", " : "")
             + (checkTime >= 0 ? "check " + sig(checkTime) + " s" : "")
             + ")"
             : std::string()
           ).c_str()
        << ", max boundary displacement "
        << sig(maxBoundaryDisp, 6).c_str() << endl;
}

// ************************************************************************* //
