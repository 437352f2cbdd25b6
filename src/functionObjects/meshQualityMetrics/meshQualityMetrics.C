/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of rbfQuaternion, distributed under the GNU General
    Public License version 3 or later (the licence of OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "meshQualityMetrics.H"
#include "addToRunTimeSelectionTable.H"
#include "emptyPolyPatch.H"
#include "mapPolyMesh.H"
#include "wedgePolyPatch.H"
#include "patchWave.H"
#include "pointIOField.H"
#include "points0MotionSolver.H"
#include "volFields.H"
#include "zeroGradientFvPatchFields.H"
#include "unitConversion.H"
#include "MinMax.H"
#include "OStringStream.H"

#include <utility>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(meshQualityMetrics, 0);
    addToRunTimeSelectionTable(functionObject, meshQualityMetrics, dictionary);
}
}

const Foam::Enum<Foam::functionObjects::meshQualityMetrics::referenceType>
Foam::functionObjects::meshQualityMetrics::referenceTypeNames
({
    { referenceType::points0, "points0" },
    { referenceType::initial, "initial" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::functionObjects::meshQualityMetrics::referencePoints() const
{
    if (reference_ == referenceType::initial)
    {
        return tmp<pointField>::New(mesh_.points());
    }

    // As points0MotionSolver reads them: a points0 file (searched back from
    // the current time), else the points in constant/polyMesh
    const pointIOField points0(points0MotionSolver::points0IO(mesh_));

    if (points0.size() != mesh_.nPoints())
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": the reference points "
            << points0.objectPath() << " are " << points0.size()
            << ", the mesh has " << mesh_.nPoints() << " points." << nl
            << "    Use 'reference initial;' to measure against the mesh"
            << " at the start." << exit(FatalError);
    }

    Log << type() << ' ' << name() << ": reference points "
        << points0.objectPath() << endl;

    return tmp<pointField>::New(points0);
}


void Foam::functionObjects::meshQualityMetrics::build
(
    const pointField& reference
)
{
    const faceList& faces = mesh_.faces();

    std::vector<int> faceStart(faces.size() + 1, 0);
    std::vector<int> facePoints;
    facePoints.reserve(4*faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        facePoints.insert(facePoints.end(), f.begin(), f.end());
        faceStart[facei + 1] = static_cast<int>(facePoints.size());
    }

    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();

    rbfq::MeshConnectivity conn
    (
        mesh_.nPoints(),
        mesh_.nCells(),
        std::move(faceStart),
        std::move(facePoints),
        std::vector<int>(own.begin(), own.end()),
        std::vector<int>(nei.begin(), nei.end())
    );

    const bool twoD = (mesh_.nSolutionD() == 2);
    label nPlane = 0;

    if (twoD)
    {
        // In-plane face of each cell: its largest face on an empty or a
        // wedge patch (the largest, to pass over collapsed faces on a
        // wedge's axis)
        std::vector<int> plane(mesh_.nCells(), -1);
        scalarField best(mesh_.nCells(), -1);
        const scalarField magSf(mag(mesh_.faceAreas()));

        for (const polyPatch& pp : mesh_.boundaryMesh())
        {
            if (!isA<emptyPolyPatch>(pp) && !isA<wedgePolyPatch>(pp))
            {
                continue;
            }
            forAll(pp, i)
            {
                const label facei = pp.start() + i;
                const label celli = own[facei];
                if (magSf[facei] > best[celli])
                {
                    best[celli] = magSf[facei];
                    plane[celli] = static_cast<int>(facei);
                }
            }
        }
        for (const int f : plane)
        {
            if (f >= 0)
            {
                ++nPlane;
            }
        }
        conn.setPlaneFaces(std::move(plane));
    }

    try
    {
        const rbfq::ConstPointMap ref
        (
            reference.cdata()->cdata(), reference.size(), 3
        );
        quality_.reset(new rbfq::MeshQuality(std::move(conn), ref));
    }
    catch (const rbfq::Error& err)
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": " << err.what()
            << exit(FatalError);
    }
    evaluatedIndex_ = -1;

    // Summary of how cells are measured
    labelList nKind(6, Zero);
    for (label celli = 0; celli < mesh_.nCells(); ++celli)
    {
        ++nKind[quality_->kind(celli)];
    }
    for (label& n : nKind)
    {
        reduce(n, sumOp<label>());
    }
    reduce(nPlane, sumOp<label>());

    Log << type() << ' ' << name() << ": "
        << returnReduce(mesh_.nCells(), sumOp<label>()) << " cells";
    if (twoD)
    {
        Log << ", 2D: " << nPlane << " through their in-plane faces";
    }
    Log << nl
        << "    triangles " << nKind[rbfq::MeshQuality::triangle2D]
        << ", quadrilaterals " << nKind[rbfq::MeshQuality::quadrilateral2D]
        << ", polygons " << nKind[rbfq::MeshQuality::polygon2D]
        << ", tetrahedra " << nKind[rbfq::MeshQuality::tetrahedron]
        << ", corner-metric cells " << nKind[rbfq::MeshQuality::cornerCell]
        << ", decomposed cells " << nKind[rbfq::MeshQuality::decomposedCell]
        << endl;
}


void Foam::functionObjects::meshQualityMetrics::setNearWall()
{
    nearWall_.clear();
    if (patches_.empty())
    {
        return;
    }

    const labelHashSet patchIDs(mesh_.boundaryMesh().patchSet(patches_));
    if (returnReduce(patchIDs.size(), maxOp<label>()) == 0)
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": no patch matches patches "
            << patches_ << nl << "    Patches: "
            << mesh_.boundaryMesh().names() << exit(FatalError);
    }

    const patchWave wave(mesh_, patchIDs, true);
    const scalarField& d = wave.distance();

    nearWall_.assign(mesh_.nCells(), 0);
    label n = 0;
    forAll(d, celli)
    {
        if (d[celli] <= distance_)
        {
            nearWall_[celli] = 1;
            ++n;
        }
    }
    Log << "    near-wall statistics: "
        << returnReduce(n, sumOp<label>()) << " cells within "
        << distance_ << " of " << patches_ << endl;
}


void Foam::functionObjects::meshQualityMetrics::evaluate()
{
    if (evaluatedIndex_ == time_.timeIndex())
    {
        return;
    }
    const pointField& p = mesh_.points();
    try
    {
        quality_->evaluate
        (
            rbfq::ConstPointMap(p.cdata()->cdata(), p.size(), 3),
            values_
        );
    }
    catch (const rbfq::Error& err)
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": " << err.what()
            << exit(FatalError);
    }
    evaluatedIndex_ = time_.timeIndex();
}


rbfq::QualityStatistics
Foam::functionObjects::meshQualityMetrics::statistics
(
    const std::vector<char>* mask
) const
{
    const rbfq::QualityStatistics local(values_, mask);

    label count = static_cast<label>(local.count());
    scalar sum = local.sum();
    scalar sumSquares = local.sumSquares();
    scalar minSizeShape = local.minSizeShape();
    scalar minShape = local.minShape();
    label nInverted = static_cast<label>(local.nInverted());
    label nWrongPyramids = static_cast<label>(local.nWrongPyramids());
    label nWrongPyramidCells = static_cast<label>(local.nWrongPyramidCells());
    label nInvalid = static_cast<label>(local.nInvalid());

    reduce(count, sumOp<label>());
    reduce(sum, sumOp<scalar>());
    reduce(sumSquares, sumOp<scalar>());
    reduce(minSizeShape, minOp<scalar>());
    reduce(minShape, minOp<scalar>());
    reduce(nInverted, sumOp<label>());
    reduce(nWrongPyramids, sumOp<label>());
    reduce(nWrongPyramidCells, sumOp<label>());
    reduce(nInvalid, sumOp<label>());

    return rbfq::QualityStatistics
    (
        count, sum, sumSquares, minSizeShape, minShape, nInverted,
        nWrongPyramids, nWrongPyramidCells, nInvalid
    );
}


bool Foam::functionObjects::meshQualityMetrics::hasAngle() const
{
    return bool(angle_) || bool(omega_);
}


Foam::scalar Foam::functionObjects::meshQualityMetrics::angle
(
    const scalar t
) const
{
    if (angle_)
    {
        return angle_->value(t);
    }
    if (omega_)
    {
        return radToDeg(omega_->integrate(0, t));
    }
    return 0;
}


void Foam::functionObjects::meshQualityMetrics::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }
    writeHeader
    (
        os,
        "Knupp mesh quality against the reference mesh ("
      + referenceTypeNames[reference_] + "): f_ss = f_size*f_shape"
    );
    if (!nearWall_.empty())
    {
        OStringStream which;
        which << patches_;
        writeHeader
        (
            os,
            "near: the cells within " + Foam::name(distance_)
          + " of the patches " + which.str()
        );
    }
    writeHeader
    (
        os,
        "cells: number of cells; inverted: cells of non-positive volume"
        " (2D: in-plane area); wrongPyramids: wrongly oriented face"
        " pyramids (checkMesh's 'faces incorrectly oriented');"
        " wrongPyramidCells: cells with one; invalid: cells inverted or with"
        " a wrong face pyramid (OpenFOAM's criterion: stopAtInverted and the"
        " critical angle use it); invalid cells have f_ss = 0"
    );
    writeCommented(os, "Time");
    if (hasAngle())
    {
        writeTabbed(os, "angle");
    }
    // The first columns as before; the validity counts appended after
    // them (and after the near-wall columns), so that readers of the
    // columns by position still find theirs
    const wordList cols
    ({
        "cells", "mean(fSizeShape)", "stdDev(fSizeShape)",
        "min(fSizeShape)", "min(fShape)", "inverted"
    });
    const wordList validityCols
    ({
        "wrongPyramids", "wrongPyramidCells", "invalid"
    });
    for (const word& c : cols)
    {
        writeTabbed(os, c);
    }
    if (!nearWall_.empty())
    {
        for (const word& c : cols)
        {
            writeTabbed(os, "near:" + c);
        }
    }
    for (const word& c : validityCols)
    {
        writeTabbed(os, c);
    }
    if (!nearWall_.empty())
    {
        for (const word& c : validityCols)
        {
            writeTabbed(os, "near:" + c);
        }
    }
    os  << endl;
    writtenHeader_ = true;
}


void Foam::functionObjects::meshQualityMetrics::executeNow()
{
    evaluate();

    const rbfq::QualityStatistics all(statistics(nullptr));
    rbfq::QualityStatistics near;
    if (!nearWall_.empty())
    {
        near = statistics(&nearWall_);
    }

    const scalar t = time_.value();

    if (writeToFile())
    {
        Ostream& os = file();
        writeFileHeader(os);
        writeCurrentTime(os);
        if (hasAngle())
        {
            os  << tab << angle(t);
        }
        const auto row = [&os](const rbfq::QualityStatistics& s)
        {
            os  << tab << label(s.count())
                << tab << s.mean()
                << tab << s.standardDeviation()
                << tab << s.minSizeShape()
                << tab << s.minShape()
                << tab << label(s.nInverted());
        };
        const auto validity = [&os](const rbfq::QualityStatistics& s)
        {
            os  << tab << label(s.nWrongPyramids())
                << tab << label(s.nWrongPyramidCells())
                << tab << label(s.nInvalid());
        };
        row(all);
        if (!nearWall_.empty())
        {
            row(near);
        }
        validity(all);
        if (!nearWall_.empty())
        {
            validity(near);
        }
        os  << endl;
    }

    Log << type() << ' ' << name() << " execute: time " << time_.timeName();
    if (hasAngle())
    {
        Log << " angle " << angle(t);
    }
    Log << " cells " << all.count()
        << " mean(f_ss) " << all.mean()
        << " stdDev(f_ss) " << all.standardDeviation()
        << " min(f_ss) " << all.minSizeShape()
        << " min(f_shape) " << all.minShape()
        << " inverted " << all.nInverted()
        << " wrongPyramids " << all.nWrongPyramids()
        << " invalid " << all.nInvalid() << nl;
    if (!nearWall_.empty())
    {
        Log << "    near walls: cells " << near.count()
            << " mean(f_ss) " << near.mean()
            << " stdDev(f_ss) " << near.standardDeviation()
            << " min(f_ss) " << near.minSizeShape()
            << " min(f_shape) " << near.minShape()
            << " inverted " << near.nInverted()
            << " wrongPyramids " << near.nWrongPyramids()
            << " invalid " << near.nInvalid() << nl;
    }
    Log << endl;

    checkInverted(all);
}


void Foam::functionObjects::meshQualityMetrics::checkInverted
(
    const rbfq::QualityStatistics& all
)
{
    const scalar t = time_.value();

    if (all.nInvalid() == 0)
    {
        haveValid_ = true;
        lastValidTime_ = t;
        return;
    }
    if (invertedReported_)
    {
        return;
    }
    invertedReported_ = true;

    // "Inverted" in the messages (and in stopAtInverted) is OpenFOAM's
    // criterion: a non-positive volume or a wrongly oriented face pyramid
    Info<< nl << type() << ' ' << name() << ": FIRST INVERTED CELLS: "
        << all.nInvalid() << " at time " << time_.timeName();
    if (hasAngle())
    {
        Info<< " (angle " << angle(t) << " deg)";
    }
    Info<< nl
        << "    invalid for OpenFOAM: " << all.nInverted()
        << " cells of non-positive volume, " << all.nWrongPyramidCells()
        << " cells with " << all.nWrongPyramids()
        << " wrongly oriented face pyramids" << nl;
    if (haveValid_)
    {
        Info<< "    last time without inverted cells: " << lastValidTime_;
        if (hasAngle())
        {
            Info<< " (angle " << angle(lastValidTime_) << " deg)" << nl
                << "    critical angle: " << angle(lastValidTime_) << " deg";
        }
        Info<< nl;
    }
    else
    {
        Info<< "    (no time without inverted cells was evaluated)" << nl;
    }

    if (stopAtInverted_ && !functionObject::postProcess)
    {
        Info<< "    stopAtInverted: ending the run at time "
            << time_.timeName() << " without writing it (it is on disk only"
            << " if it was a regular write time)" << nl;

        // The time loop ends now: run() re-checks the end time after the
        // function objects, so no further step is made and nothing more is
        // written (stopAt(noWriteNow) would still make one more step)
        const_cast<Time&>(time_).setEndTime(t);
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::meshQualityMetrics::meshQualityMetrics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    reference_(referenceType::points0),
    writeFields_(true),
    stopAtInverted_(false),
    patches_(),
    distance_(0),
    angle_(),
    omega_(),
    quality_(),
    values_(),
    nearWall_(),
    evaluatedIndex_(-1),
    haveValid_(false),
    lastValidTime_(0),
    invertedReported_(false)
{
    read(dict);

    build(referencePoints());
    setNearWall();

    // The start of a run: a row for the start time (the run's own time
    // steps follow); in post-processing every time gets its execute()
    if (!functionObject::postProcess)
    {
        executeNow();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::meshQualityMetrics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    const referenceType ref =
        referenceTypeNames.getOrDefault("reference", dict, referenceType::points0);
    if (quality_ && ref != reference_)
    {
        WarningInFunction
            << type() << ' ' << name() << ": 'reference' cannot change"
            << " during a run; kept " << referenceTypeNames[reference_]
            << endl;
    }
    else
    {
        reference_ = ref;
    }

    writeFields_ = dict.getOrDefault<bool>("writeFields", true);
    stopAtInverted_ = dict.getOrDefault<bool>("stopAtInverted", false);

    const wordRes oldPatches(patches_);
    const scalar oldDistance = distance_;
    patches_.clear();
    distance_ = 0;
    if (dict.found("patches"))
    {
        patches_ = dict.get<wordRes>("patches");
        distance_ = dict.getCheck<scalar>("distance", scalarMinMax::ge(0));
    }
    else if (dict.found("distance"))
    {
        FatalIOErrorInFunction(dict)
            << type() << ' ' << name()
            << ": 'distance' needs 'patches', the patches it is measured from"
            << exit(FatalIOError);
    }

    angle_.reset(nullptr);
    omega_.reset(nullptr);
    if (dict.found("angle") && dict.found("omega"))
    {
        FatalIOErrorInFunction(dict)
            << type() << ' ' << name()
            << ": give either 'angle' [deg] or 'omega' [rad/s], not both"
            << exit(FatalIOError);
    }
    if (dict.found("angle"))
    {
        angle_ = Function1<scalar>::New("angle", dict);
    }
    if (dict.found("omega"))
    {
        omega_ = Function1<scalar>::New("omega", dict);
    }

    // A re-read with new near-wall settings (runTimeModifiable)
    if (quality_ && (patches_ != oldPatches || distance_ != oldDistance))
    {
        setNearWall();
        writtenHeader_ = false;
    }

    return true;
}


bool Foam::functionObjects::meshQualityMetrics::execute()
{
    executeNow();
    return true;
}


bool Foam::functionObjects::meshQualityMetrics::write()
{
    if (!writeFields_ || (!time_.writeTime() && !functionObject::postProcess))
    {
        return true;
    }

    evaluate();

    const std::pair<word, const std::vector<double>*> fields[3] =
    {
        {"fSize", &values_.size},
        {"fShape", &values_.shape},
        {"fSizeShape", &values_.sizeShape}
    };

    Log << type() << ' ' << name() << " write: fields";
    for (const auto& nf : fields)
    {
        volScalarField f
        (
            IOobject
            (
                nf.first,
                time_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
        scalarField& fi = f.primitiveFieldRef();
        const std::vector<double>& v = *nf.second;
        forAll(fi, celli)
        {
            fi[celli] = v[celli];
        }
        f.correctBoundaryConditions();
        f.write();
        Log << ' ' << nf.first;
    }
    Log << " to " << time_.timeName() << nl << endl;

    return true;
}


void Foam::functionObjects::meshQualityMetrics::updateMesh
(
    const mapPolyMesh& mpm
)
{
    if (&mpm.mesh() != &mesh_)
    {
        return;
    }
    WarningInFunction
        << type() << ' ' << name() << ": the mesh topology changed at time "
        << time_.timeName() << "; the current mesh becomes the reference"
        << endl;
    build(mesh_.points());
    setNearWall();
}


void Foam::functionObjects::meshQualityMetrics::movePoints(const polyMesh&)
{}


// ************************************************************************* //
