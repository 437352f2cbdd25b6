/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Constructors and the per-step solve.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamConvert.H"
#include "addToRunTimeSelectionTable.H"
#include "valuePointPatchFields.H"
#include "transformField.H"
#include "Pstream.H"
#include "clockTime.H"
#include "boundaryMotions.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rbfQuaternionMotionSolver, 0);

    addToRunTimeSelectionTable
    (
        motionSolver,
        rbfQuaternionMotionSolver,
        dictionary
    );

    addToRunTimeSelectionTable
    (
        displacementMotionSolver,
        rbfQuaternionMotionSolver,
        displacement
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rbfQuaternionMotionSolver::rbfQuaternionMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    displacementMotionSolver(mesh, dict, typeName)
{
    checkKeywords();
    readCheckMotion();
    readShapeRepair();
    readPatches();
    setUp();
    readState();
}


Foam::rbfQuaternionMotionSolver::rbfQuaternionMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const pointVectorField& pointDisplacement,
    const pointIOField& points0
)
:
    displacementMotionSolver(mesh, dict, pointDisplacement, points0, typeName)
{
    checkKeywords();
    readCheckMotion();
    readShapeRepair();
    readPatches();
    setUp();
    readState();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::rbfQuaternionMotionSolver::~rbfQuaternionMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::rbfQuaternionMotionSolver::curPoints() const
{
    tmp<pointField> tcurPoints
    (
        points0() + pointDisplacement_.primitiveField()
    );
    twoDCorrectPoints(tcurPoints.ref());
    return tcurPoints;
}


void Foam::rbfQuaternionMotionSolver::solve()
{
    clockTime timer;

    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();

    // Conditions set by the user or by another library (e.g. FSI)
    pointDisplacement_.boundaryFieldRef().updateCoeffs();
    pointDisplacement_.correctBoundaryConditions();

    vectorField& disp = pointDisplacement_.primitiveFieldRef();

    // Motion of every merged moving-patch point, and of every centre
    std::vector<std::vector<rbfq::RigidMotion>> surfaceMotions(surfaces_.size());
    std::vector<rbfq::PointArray> surfaceDisp(surfaces_.size());
    List<vectorField> localPatchDisp(movingPatchIDs_.size());

    scalar maxBoundaryDisp = 0;
    forAll(movingPatchIDs_, m)
    {
        bool finite = true;
        localPatchDisp[m] = patchDisplacement(m);
        if (patchMotions_.set(m))
        {
            // A solid-body motion moves the gathered surface directly
            const tmp<pointField> tsp
            (
                rbfqConvert::toField(surfaces_[m].points())
            );
            surfaceDisp[m] = rbfqConvert::toArray
            (
                transformPoints(patchMotions_[m].transformation(), tsp())
              - tsp()
            );
        }
        else
        {
            // A condition's values are local: gather them
            List<pointField> procDisp(nProcs);
            procDisp[myProc] = localPatchDisp[m];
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
                surfaceDisp[m] = rbfq::BoundarySurface::mergedPositions
                (
                    pieces, pieceToMerged_[m], surfaces_[m].size()
                );
            }
        }
        if (!finite || !surfaceDisp[m].array().isFinite().all())
        {
            FatalErrorInFunction
                << "rbfQuaternion: at time " << mesh().time().timeName()
                << " the displacement of moving patch '"
                << pbm[movingPatchIDs_[m]].name() << "' is not finite (NaN"
                << " or infinite values"
                << (patchMotions_.set(m) ? "" : " from its condition in ")
                << (patchMotions_.set(m) ? word::null : pointDisplacement_.name())
                << ")." << nl << "The mesh has not been moved." << nl
                << exit(FatalError);
        }
        if (emptyDir_ >= 0)
        {
            surfaceDisp[m].col(emptyDir_).setZero();
        }
        if (surfaceDisp[m].rows())
        {
            maxBoundaryDisp = max
            (
                maxBoundaryDisp,
                surfaceDisp[m].rowwise().norm().maxCoeff()
            );
        }

        const rbfq::PointArray deformed =
            surfaces_[m].points() + surfaceDisp[m];

        try
        {
            surfaceMotions[m] = rbfq::boundaryMotions
            (
                surfaces_[m],
                deformed,
                emptyDir_ >= 0 ? &planeNormal_ : nullptr
            );
        }
        catch (const rbfq::Error& err)
        {
            FatalErrorInFunction
                << "rbfQuaternion: boundary motion of patch '"
                << pbm[movingPatchIDs_[m]].name() << "' at time "
                << mesh().time().timeName() << ": " << err.what() << nl
                << "The mesh has not been moved." << nl
                << exit(FatalError);
        }
    }

    const label nCentres = label(centreSources_.size());
    rbfq::PointArray centreDisp(nCentres, 3);
    std::vector<rbfq::RigidMotion> centreMotions(nCentres);
    for (label c = 0; c < nCentres; ++c)
    {
        const CentreSource& src = centreSources_[c];
        if (src.moving < 0)
        {
            centreDisp.row(c).setZero();
            centreMotions[c] = rbfq::RigidMotion::identity();
        }
        else
        {
            centreDisp.row(c) = surfaceDisp[src.moving].row(src.point);
            rbfq::RigidMotion rm = surfaceMotions[src.moving][src.point];
            if (src.mirror)
            {
                const rbfq::Vec3 n(rbfqConvert::toVec3(mirrorNormal_));
                const rbfq::Vec3 d(centreDisp.row(c).transpose());
                centreDisp.row(c) = (d - 2*n*n.dot(d)).transpose();
                rm = mirrored(rm);
            }
            // In 2D the centre sits in the projection plane: move the
            // translation there too, so that rm applies to projected points
            if (emptyDir_ >= 0)
            {
                const rbfq::Vec3 x0 =
                    surfaces_[src.moving].points().row(src.point).transpose();
                rbfq::Vec3 xp(x0);
                xp[emptyDir_] = 0;
                rm.translation += rm.rotation*(x0 - xp) - (x0 - xp);
                rm.translation[emptyDir_] = 0;
            }
            centreMotions[c] = rm;
        }
    }

    // Interior points
    rbfq::PointArray freeDisp(motion_->nPoints(), 3);
    rbfq::MeshMotion::Timings timings;
    try
    {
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

    // Points of symmetry patches stay in their planes
    forAll(slidingPoints_, k)
    {
        vector& v = disp[slidingPoints_[k]];
        v = slidingProjections_[k] & v;
    }

    // Boundary points: exactly their prescribed motion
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
        vectorField& pd = localPatchDisp[m];
        if (emptyDir_ >= 0)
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

    // Cells the interpolation left badly shaped take back their reference
    // shapes (rbfQuaternionMotionSolverRepair.C)
    scalar repairTime = -1;
    if (shapeRepair_.active)
    {
        const clockTime repairTimer;
        repairShapes(disp);
        repairTime = repairTimer.elapsedTime();
    }

    // The moved mesh must be valid: never move it silently into inverted
    // cells (rbfQuaternionMotionSolverCheck.C)
    scalar checkTime = -1;
    if (checkMotion_ != "none")
    {
        const clockTime checkTimer;
        checkMovedMesh(curPoints());
        checkTime = checkTimer.elapsedTime();
    }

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
        << " s, total " << sig(timer.elapsedTime()).c_str() << " s"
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


void Foam::rbfQuaternionMotionSolver::updateMesh(const mapPolyMesh& mpm)
{
    displacementMotionSolver::updateMesh(mpm);
    readPatches();
    setUp();
}

// ************************************************************************* //
