/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Constructors and the per-step solve.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "addToRunTimeSelectionTable.H"
#include "clockTime.H"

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
    // pointDisplacement: read, or built without a file (its motions are
    // then all in movingPatches)
    displacementMotionSolver
    (
        mesh,
        dict,
        readOrBuildDisplacement(mesh)(),
        pointIOField(points0MotionSolver::points0IO(mesh)),
        typeName
    ),
    displacementBuilt_(!displacementFileFound(mesh))
{
    pointDisplacement_.checkIn();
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
    // (a wedge mesh's points are on their planes already: OpenFOAM's
    // correction assumes the axis through the coordinate origin)
    if (!wedge_.active())
    {
        twoDCorrectPoints(tcurPoints.ref());
    }
    return tcurPoints;
}


void Foam::rbfQuaternionMotionSolver::solve()
{
    // The steps are in rbfQuaternionMotionSolverStep.C
    clockTime timer;

    // Conditions set by the user or by another library (e.g. FSI)
    pointDisplacement_.boundaryFieldRef().updateCoeffs();
    pointDisplacement_.correctBoundaryConditions();

    BoundaryMotion boundary(gatherBoundaryMotion());

    rbfq::MeshMotion::Timings timings;
    moveFreePoints(boundary, timings);

    setBoundaryValues(boundary.localDisp);

    const StepTimes times(repairAndCheck());

    logStep(timer.elapsedTime(), timings, times, boundary.maxDisp);
}


void Foam::rbfQuaternionMotionSolver::updateMesh(const mapPolyMesh& mpm)
{
    displacementMotionSolver::updateMesh(mpm);
    readPatches();
    setUp();
}

// ************************************************************************* //
