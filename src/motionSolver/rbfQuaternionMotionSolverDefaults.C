/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    What a dictionary holding only movingPatches gets:
      - pointDisplacement built when the start time has no file (every
        moving patch's motion is then in movingPatches): fixedValue zero on
        every patch, the constraint type (empty, wedge, symmetryPlane,
        symmetry, cyclic, processor, ...) where the mesh has one, as
        OpenFOAM's pointPatchField::New sets it; written with every time;
      - the default support radius of a compact kernel: the largest
        distance from a static boundary point to the closest moving-patch
        point (rbfq::staticToMovingDistance, on the centres: the reference
        points, in the plane of a 2D case, the same on every processor),
        or, without static patches, from any mesh point (a maximum over the
        processors);
      - the log line of the defaults chosen, and the remedies an
        ill-conditioned system with a default radius is told.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamCompat.H"
#include "HausdorffDistance.H"
#include "Weight.H"
#include "fixedValuePointPatchFields.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::rbfQuaternionMotionSolver::displacementIO
(
    const polyMesh& mesh,
    const IOobject::readOption r
)
{
    // Not registered: the solver's own copy is (checked in by the
    // constructor)
    return IOobject
    (
        "pointDisplacement",
        mesh.time().timeName(),
        mesh,
        r,
        IOobject::AUTO_WRITE,
        false
    );
}


bool Foam::rbfQuaternionMotionSolver::displacementFileFound
(
    const polyMesh& mesh
)
{
    // Collective: every processor reads, or every processor builds
    IOobject io(displacementIO(mesh, IOobject::MUST_READ));
    const bool here = io.typeHeaderOk<pointVectorField>(true);
    const bool anywhere = returnReduce(here, orOp<bool>());
    if (anywhere && !here)
    {
        FatalErrorInFunction
            << "rbfQuaternion: " << io.objectPath() << " is missing on this"
            << " processor but present on others: decompose it with the"
            << " case (decomposePar), or remove it everywhere." << nl
            << exit(FatalError);
    }
    return anywhere;
}


Foam::tmp<Foam::pointVectorField>
Foam::rbfQuaternionMotionSolver::readOrBuildDisplacement
(
    const polyMesh& mesh
)
{
    const pointMesh& pMesh = rbfqCompat::pointMeshOf(mesh);
    const IOobject io(displacementIO(mesh, IOobject::NO_READ));
    if (displacementFileFound(mesh))
    {
        const pointVectorField read
        (
            displacementIO(mesh, IOobject::MUST_READ), pMesh
        );
        return tmp<pointVectorField>(new pointVectorField(io, read));
    }

    // fixedValue zero; pointPatchField::New gives the patches of a
    // constraint type that type's condition instead
    return tmp<pointVectorField>
    (
        new pointVectorField
        (
            io,
            pMesh,
            dimensionedVector(dimLength, Zero),
            fixedValuePointPatchVectorField::typeName
        )
    );
}


void Foam::rbfQuaternionMotionSolver::checkDisplacementFile() const
{
    if (!displacementBuilt_)
    {
        return;
    }
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    forAll(movingPatchIDs_, m)
    {
        if (!patchMotions_.set(m))
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: moving patch '"
                << pbm[movingPatchIDs_[m]].name() << "' takes its motion"
                << " from pointDisplacement ({} or a list entry in"
                << " 'movingPatches'), but there is no file "
                << displacementIO(mesh(), IOobject::MUST_READ).objectPath()
                << nl << "Give the patch a solidBodyMotionFunction in"
                << " 'movingPatches', or write the file with a value"
                << " condition for it (fixedValue, uniformFixedValue,"
                << " solidBodyMotionDisplacement, ...)." << nl
                << exit(FatalIOError);
        }
    }
    Info<< "rbfQuaternion: no " << displacementIO(mesh()).objectPath()
        << ": pointDisplacement built (fixedValue zero, the constraint"
        << " patches' own types), written with every time" << endl;
}


bool Foam::rbfQuaternionMotionSolver::supportRadiusDefaulted
(
    const rbfq::MeshMotion::Settings& s
) const
{
    return
        rbfq::Kernel::requiredParameter(s.kernel) == "supportRadius"
     && !coeffDict().found("supportRadius");
}


void Foam::rbfQuaternionMotionSolver::defaultSupportRadius
(
    rbfq::MeshMotion::Settings& settings,
    const rbfq::PointArray& freePositions,
    const scalar mergeTol
) const
{
    const bool kernelDefault = !coeffDict().found("kernel");
    const bool radiusDefault = supportRadiusDefaulted(settings);
    // The weight's shape parameter, if the method reads one (hybrid):
    // defaultLengths set it
    const std::vector<std::string> methodKeys
    (
        rbfq::MotionMethod::keywordsOf(settings.method).names
    );
    // (logged for the weights that use it, not the Wendland ones, which
    // scale with the largest wall distance)
    const bool weightDefault =
        !coeffDict().found("weightShapeParameter")
     && std::count
        (
            methodKeys.begin(), methodKeys.end(), "weightShapeParameter"
        )
     && !rbfq::Weight::New
        (
            settings.weight, settings.weightParameters
        )->usesMaxDistance();
    if (!kernelDefault && !radiusDefault && !weightDefault)
    {
        return;
    }

    std::string line = "rbfQuaternion: kernel " + settings.kernel;
    if (kernelDefault)
    {
        line += " (default)";
    }
    if (radiusDefault)
    {
        // In the interpolation's own (scaled) distances: distanceScaling
        const rbfq::PointArray c(settings.rbf.scaled(centres_->positions()));
        const std::vector<int> bodies(centres_->bodies());

        // The centres are the same on every processor: so is this
        scalar rs = rbfq::staticToMovingDistance(c, bodies);
        std::string from = "a static boundary point";
        if (rs == 0)
        {
            // No static centres (slip, symmetry or wedge far fields): the
            // farthest mesh point, over every processor
            DynamicList<label> rows;
            for (std::size_t i = 0; i < bodies.size(); ++i)
            {
                if (bodies[i] >= 0)
                {
                    rows.append(label(i));
                }
            }
            rbfq::PointArray moving(rows.size(), 3);
            forAll(rows, k)
            {
                moving.row(k) = c.row(rows[k]);
            }
            rs = returnReduce
            (
                rbfq::largestNearestDistance
                (
                    settings.rbf.scaled(freePositions), moving
                ),
                maxOp<scalar>()
            );
            from = "a mesh point (there are no static patches)";
        }
        if (!(rs > mergeTol))
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: kernel " << settings.kernel.c_str()
                << " needs 'supportRadius', and the default (the largest"
                << " distance from " << from.c_str() << " to the moving"
                << " patches) is " << rs << ": set supportRadius (a"
                << " length in mesh units, > 0)." << nl
                << exit(FatalIOError);
        }
        settings.kernelParameters.supportRadius = rs;
        line +=
            ", supportRadius " + sig(rs, 6) + " (default: the largest"
            " distance from " + from + " to the moving patches"
          + (emptyDir_ >= 0 ? ", in the plane" : "")
          + (settings.rbf.anisotropic() ? ", in scaled distances)" : ")");
    }
    if (weightDefault)
    {
        line +=
            ", weightShapeParameter "
          + sig(settings.weightParameters.shapeParameter, 6)
          + " (default: 2 over the moving patches' extent "
          + sig(2/settings.weightParameters.shapeParameter, 6) + ")";
    }
    Info<< line.c_str() << endl;
}


std::string Foam::rbfQuaternionMotionSolver::defaultRadiusRemedies
(
    const rbfq::MeshMotion::Settings& settings
) const
{
    if (!supportRadiusDefaulted(settings))
    {
        return std::string();
    }
    return
        "supportRadius was not given: it is the default "
      + sig(settings.kernelParameters.supportRadius, 6)
      + " (derived from the geometry: the largest distance from a static"
        " boundary point to the moving patches).  Remedies: set a smaller supportRadius, raise"
        " maxConditionNumber (default 1e12), or set reduction on (fewer,"
        " well separated centres).\n";
}

// ************************************************************************* //
