/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "addToRunTimeSelectionTable.H"
#include "polyMesh.H"
#include "processorPolyPatch.H"
#include "valuePointPatchFields.H"
#include "transformField.H"
#include "Pstream.H"
#include "clockTime.H"

#include "rbfqFoamConvert.H"
#include "boundaryMotions.H"

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Names for messages, from the core's name lists
static wordList toWordList(const std::vector<std::string>& names)
{
    wordList w(label(names.size()));
    forAll(w, i)
    {
        w[i] = names[i];
    }
    return w;
}


//- A core InputError as an OpenFOAM FatalIOError on the dictionary
static void fatalInput(const dictionary& dict, const rbfq::InputError& err)
{
    FatalIOErrorInFunction(dict)
        << "rbfQuaternion: keyword '" << err.keyword().c_str() << "': "
        << err.what() << nl;
    if (!err.choices().empty())
    {
        FatalIOError
            << "Valid choices for " << err.keyword().c_str() << ": "
            << flatOutput(toWordList(err.choices())) << nl;
    }
    FatalIOError << exit(FatalIOError);
}


//- A number with a few significant digits, for log lines
static std::string sig(const double x, const int digits = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
    return buf;
}


//- Non-constraint, non-processor patch names (for messages)
static wordList userPatchNames(const polyBoundaryMesh& pbm)
{
    DynamicList<word> names;
    forAll(pbm, patchi)
    {
        if (!isA<processorPolyPatch>(pbm[patchi]))
        {
            names.append(pbm[patchi].name());
        }
    }
    return wordList(names);
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::checkKeywords() const
{
    static const char* known[] =
    {
        "movingPatches", "staticPatches", "method", "kernel",
        "shapeParameter", "supportRadius", "polynomial", "solver",
        "regularization", "maxConditionNumber", "weight",
        "weightShapeParameter", "checkMotion"
    };
    wordList valid;
    for (const char* k : known)
    {
        valid.append(word(k));
    }

    const dictionary& d = coeffDict();
    const bool ownDict = (&d != static_cast<const dictionary*>(this));

    for (const word& key : d.toc())
    {
        if (valid.found(key))
        {
            continue;
        }
        // Without a Coeffs sub-dictionary the top level is shared with
        // dynamicFvMesh's own keywords
        if
        (
            !ownDict
         && (
                key == "dynamicFvMesh" || key == "motionSolverLibs"
             || key == "motionSolver" || key == "solver"
             || key == "FoamFile" || key.endsWith("Coeffs")
            )
        )
        {
            continue;
        }

        FatalIOErrorInFunction(d)
            << "rbfQuaternion: unknown keyword '" << key << "'" << nl
            << "Valid keywords: " << flatOutput(valid) << nl
            << exit(FatalIOError);
    }
}


void Foam::rbfQuaternionMotionSolver::readCheckMotion()
{
    checkMotion_ = coeffDict().getOrDefault<word>("checkMotion", "warn");
    const wordList valid({"warn", "stop", "none"});
    if (!valid.found(checkMotion_))
    {
        FatalIOErrorInFunction(coeffDict())
            << "rbfQuaternion: keyword 'checkMotion': unknown choice '"
            << checkMotion_ << "'" << nl
            << "Valid choices for checkMotion: " << flatOutput(valid) << nl
            << exit(FatalIOError);
    }
}


void Foam::rbfQuaternionMotionSolver::readPatches()
{
    const dictionary& d = coeffDict();
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    const entry* ePtr = d.findEntry("movingPatches", keyType::LITERAL);
    if (!ePtr)
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: keyword 'movingPatches' is missing." << nl
            << "Give a dictionary (patch name -> solid-body motion) or a list"
            << " of patch names whose motion comes from pointDisplacement."
            << nl << "Patches: " << flatOutput(userPatchNames(pbm)) << nl
            << exit(FatalIOError);
    }

    wordList movingNames;
    const dictionary* motionsDict = nullptr;
    if (ePtr->isDict())
    {
        motionsDict = &ePtr->dict();
        movingNames = motionsDict->toc();
    }
    else
    {
        movingNames = d.get<wordList>("movingPatches");
    }

    if (movingNames.empty())
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: 'movingPatches' is empty." << nl
            << "Patches: " << flatOutput(userPatchNames(pbm)) << nl
            << exit(FatalIOError);
    }

    auto patchIndex = [&](const word& name, const char* keyword) -> label
    {
        const label patchi = pbm.findPatchID(name);
        if (patchi < 0 || isA<processorPolyPatch>(pbm[patchi]))
        {
            FatalIOErrorInFunction(d)
                << "rbfQuaternion: unknown patch '" << name << "' in '"
                << keyword << "'." << nl
                << "Valid patches: " << flatOutput(userPatchNames(pbm)) << nl
                << exit(FatalIOError);
        }
        if (polyPatch::constraintType(pbm[patchi].type()))
        {
            FatalIOErrorInFunction(d)
                << "rbfQuaternion: patch '" << name << "' in '" << keyword
                << "' is of constraint type " << pbm[patchi].type()
                << " and cannot be a moving or static patch." << nl
                << exit(FatalIOError);
        }
        return patchi;
    };

    movingPatchIDs_.setSize(movingNames.size());
    patchMotions_.clear();
    patchMotions_.setSize(movingNames.size());
    forAll(movingNames, m)
    {
        movingPatchIDs_[m] = patchIndex(movingNames[m], "movingPatches");

        if (motionsDict)
        {
            const dictionary& pd = motionsDict->subDict(movingNames[m]);
            if (pd.found("solidBodyMotionFunction"))
            {
                patchMotions_.set
                (
                    m,
                    solidBodyMotionFunction::New(pd, mesh().time())
                );
            }
            else if (!pd.empty())
            {
                FatalIOErrorInFunction(pd)
                    << "rbfQuaternion: the motion of moving patch '"
                    << movingNames[m] << "' has no 'solidBodyMotionFunction'."
                    << nl << "Give one (e.g. rotatingMotion, linearMotion,"
                    << " multiMotion, tabulated6DoFMotion), or leave the"
                    << " dictionary empty to take the motion from"
                    << " 0/pointDisplacement." << nl
                    << exit(FatalIOError);
            }
        }
    }

    // A motion from pointDisplacement needs a condition that sets values
    forAll(movingPatchIDs_, m)
    {
        const pointPatchVectorField& ppf =
            pointDisplacement_.boundaryField()[movingPatchIDs_[m]];
        if (!patchMotions_.set(m) && !isA<valuePointPatchVectorField>(ppf))
        {
            FatalIOErrorInFunction(d)
                << "rbfQuaternion: moving patch '" << movingNames[m]
                << "' has no motion in 'movingPatches' and its condition in "
                << pointDisplacement_.name() << " is '" << ppf.type()
                << "', which sets no displacement." << nl
                << "Give the patch a solidBodyMotionFunction here, or a"
                << " value condition (fixedValue, uniformFixedValue,"
                << " solidBodyMotionDisplacement, ...) in "
                << pointDisplacement_.name() << "." << nl
                << exit(FatalIOError);
        }
    }

    // Static patches: given, or every other non-constraint patch
    if (d.found("staticPatches"))
    {
        const wordList names(d.get<wordList>("staticPatches"));
        staticPatchIDs_.setSize(names.size());
        forAll(names, i)
        {
            staticPatchIDs_[i] = patchIndex(names[i], "staticPatches");
            if (movingPatchIDs_.found(staticPatchIDs_[i]))
            {
                FatalIOErrorInFunction(d)
                    << "rbfQuaternion: patch '" << names[i]
                    << "' is both moving and static." << nl
                    << exit(FatalIOError);
            }
        }
    }
    else
    {
        DynamicList<label> ids;
        forAll(pbm, patchi)
        {
            const polyPatch& pp = pbm[patchi];
            if
            (
                !isA<processorPolyPatch>(pp)
             && !polyPatch::constraintType(pp.type())
             && !movingPatchIDs_.found(patchi)
            )
            {
                ids.append(patchi);
            }
        }
        staticPatchIDs_.transfer(ids);
    }
}


rbfq::MeshMotion::Settings
Foam::rbfQuaternionMotionSolver::readSettings() const
{
    const dictionary& d = coeffDict();
    rbfq::MeshMotion::Settings s;

    try
    {
        s.method = rbfq::MeshMotion::methodFromName
        (
            d.getOrDefault<word>("method", "hybrid")
        );

        // Kernel and the parameter it takes
        s.kernel = d.get<word>("kernel");
        if (!rbfq::Kernel::registry::found(s.kernel))
        {
            throw rbfq::InputError
            (
                "kernel",
                "Unknown kernel '" + s.kernel + "'",
                rbfq::Kernel::names()
            );
        }
        const std::string needed = rbfq::Kernel::requiredParameter(s.kernel);
        const char* params[] = {"supportRadius", "shapeParameter"};
        for (const char* p : params)
        {
            if (needed == p)
            {
                const scalar v = d.get<scalar>(p);
                if (needed == "supportRadius")
                {
                    s.kernelParameters.supportRadius = v;
                }
                else
                {
                    s.kernelParameters.shapeParameter = v;
                }
            }
            else if (d.found(p))
            {
                throw rbfq::InputError
                (
                    p,
                    "kernel " + s.kernel + " does not take '" + p + "'"
                  + (
                        needed.empty()
                      ? std::string(": it has no parameter")
                      : ": it takes '" + needed + "'"
                    )
                );
            }
        }

        // Polynomial and solver
        std::unique_ptr<rbfq::Kernel> probe
        (
            rbfq::Kernel::New(s.kernel, s.kernelParameters)
        );
        s.rbf.polynomial = d.getOrDefault<bool>
        (
            "polynomial",
            probe->conditionallyPositiveDefinite()
        );
        if (emptyDir_ >= 0)
        {
            s.rbf.polynomialDirections[emptyDir_] = false;
        }

        s.rbf.solver = rbfq::RbfOptions::solverFromName
        (
            d.getOrDefault<word>("solver", "automatic")
        );

        s.rbf.regularization = d.getOrDefault<scalar>("regularization", 0);
        if (s.rbf.regularization < 0)
        {
            throw rbfq::InputError
            (
                "regularization", "regularization must be >= 0"
            );
        }
        s.rbf.maxConditionNumber =
            d.getOrDefault<scalar>("maxConditionNumber", 1e12);
        if (s.rbf.maxConditionNumber <= 1)
        {
            throw rbfq::InputError
            (
                "maxConditionNumber", "maxConditionNumber must be > 1"
            );
        }

        // Hybrid weighting
        s.weight = d.getOrDefault<word>("weight", "Gaussian");
        s.weightParameters.shapeParameter =
            d.getOrDefault<scalar>("weightShapeParameter", 1);
        if (s.method == rbfq::MeshMotion::hybrid)
        {
            // Validates the name and the shape parameter
            rbfq::Weight::New(s.weight, s.weightParameters);
        }
    }
    catch (const rbfq::InputError& err)
    {
        fatalInput(d, err);
    }

    return s;
}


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
    const polyPatch& pp = mesh().boundaryMesh()[movingPatchIDs_[m]];
    const labelList& meshPoints = pp.meshPoints();
    const pointField localPoints0(points0(), meshPoints);

    if (patchMotions_.set(m))
    {
        return
            transformPoints(patchMotions_[m].transformation(), localPoints0)
          - localPoints0;
    }

    // From the patch's condition in pointDisplacement (evaluated by solve)
    return tmp<vectorField>
    (
        new vectorField(pointDisplacement_.primitiveField(), meshPoints)
    );
}


void Foam::rbfQuaternionMotionSolver::setUp()
{
    clockTime timer;

    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();

    // 2D: the empty direction
    emptyDir_ = -1;
    planeNormal_ = rbfq::Vec3::Zero();
    if (mesh().nSolutionD() == 2)
    {
        const Vector<label>& solD = mesh().solutionD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] < 0)
            {
                emptyDir_ = d;
            }
        }
        planeNormal_[emptyDir_] = 1;
    }
    else if (mesh().nSolutionD() != 3)
    {
        FatalErrorInFunction
            << "rbfQuaternion: " << mesh().nSolutionD() << "D meshes are not"
            << " supported (3D, or 2D one cell thick)." << nl
            << exit(FatalError);
    }

    const rbfq::MeshMotion::Settings settings = readSettings();

    // Scale for merging: the boundary's extent
    boundBox bb(points0(), false);
    bb.reduce();
    const scalar mergeTol = 1e-9*max(bb.mag(), VSMALL);

    // Moving patches gathered over all processors
    surfaces_.clear();
    pieceToMerged_.clear();
    forAll(movingPatchIDs_, m)
    {
        const polyPatch& pp = pbm[movingPatchIDs_[m]];

        List<pointField> procPoints(nProcs);
        List<faceList> procFaces(nProcs);
        procPoints[myProc] = pointField(points0(), pp.meshPoints());
        procFaces[myProc] = pp.localFaces();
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

        std::vector<std::vector<int>> map;
        surfaces_.push_back
        (
            rbfq::BoundarySurface::merged(pieces, pieceFaces, mergeTol, map)
        );
        pieceToMerged_.push_back(map);

        if (surfaces_.back().size() == 0)
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: moving patch '" << pp.name()
                << "' has no faces." << nl << exit(FatalIOError);
        }
    }

    // Candidate centres: (projected position, rank, source); moving patches
    // rank before static ones where a point is on both
    typedef std::tuple<scalar, scalar, scalar, int, int, int> Candidate;
    std::vector<Candidate> candidates;

    for (int m = 0; m < int(surfaces_.size()); ++m)
    {
        const rbfq::PointArray& sp = surfaces_[m].points();
        for (int i = 0; i < sp.rows(); ++i)
        {
            const point p(project(point(sp(i, 0), sp(i, 1), sp(i, 2))));
            candidates.push_back(Candidate(p.x(), p.y(), p.z(), 0, m, i));
        }
    }

    List<pointField> procStatic(nProcs);
    {
        DynamicList<point> pts;
        forAll(staticPatchIDs_, s)
        {
            const labelList& mp = pbm[staticPatchIDs_[s]].meshPoints();
            forAll(mp, i)
            {
                pts.append(project(points0()[mp[i]]));
            }
        }
        procStatic[myProc] = pts;
    }
    Pstream::gatherList(procStatic);
    Pstream::scatterList(procStatic);
    forAll(procStatic, proci)
    {
        for (const point& p : procStatic[proci])
        {
            candidates.push_back(Candidate(p.x(), p.y(), p.z(), 1, -1, -1));
        }
    }

    // Sorted, duplicates (same point on several processors, front and back
    // of a 2D column, a point shared by two patches) removed: every
    // processor gets the same centres in the same order
    std::sort(candidates.begin(), candidates.end());
    centreSources_.clear();
    std::vector<rbfq::Vec3> centres;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
        const Candidate& c = candidates[k];
        const rbfq::Vec3 x(std::get<0>(c), std::get<1>(c), std::get<2>(c));
        if (!centres.empty() && (centres.back() - x).norm() <= mergeTol)
        {
            continue;
        }
        centres.push_back(x);
        CentreSource src;
        src.moving = std::get<4>(c);
        src.point = std::get<5>(c);
        centreSources_.push_back(src);
    }

    rbfq::PointArray centreArray(label(centres.size()), 3);
    for (std::size_t k = 0; k < centres.size(); ++k)
    {
        centreArray.row(k) = centres[k].transpose();
    }

    // The points this processor moves
    boolList onBoundary(mesh().nPoints(), false);
    for (const label patchi : movingPatchIDs_)
    {
        UIndirectList<bool>(onBoundary, pbm[patchi].meshPoints()) = true;
    }
    for (const label patchi : staticPatchIDs_)
    {
        UIndirectList<bool>(onBoundary, pbm[patchi].meshPoints()) = true;
    }
    DynamicList<label> free;
    forAll(onBoundary, pointi)
    {
        if (!onBoundary[pointi])
        {
            free.append(pointi);
        }
    }
    freePoints_.transfer(free);

    // The positions to evaluate: in 2D the front and back points of a
    // column project onto one position, evaluated once
    std::vector<std::tuple<scalar, scalar, scalar, label>> keyed;
    keyed.reserve(freePoints_.size());
    forAll(freePoints_, i)
    {
        const point p(project(points0()[freePoints_[i]]));
        keyed.push_back(std::make_tuple(p.x(), p.y(), p.z(), label(i)));
    }
    std::sort(keyed.begin(), keyed.end());
    freeToUnique_.setSize(freePoints_.size());
    DynamicList<point> unique(freePoints_.size());
    for (std::size_t k = 0; k < keyed.size(); ++k)
    {
        const point p
        (
            std::get<0>(keyed[k]), std::get<1>(keyed[k]), std::get<2>(keyed[k])
        );
        if (unique.empty() || unique.last() != p)
        {
            unique.append(p);
        }
        freeToUnique_[std::get<3>(keyed[k])] = unique.size() - 1;
    }
    const rbfq::PointArray freeArray(rbfqConvert::toArray(unique));

    try
    {
        motion_.reset(new rbfq::MeshMotion(centreArray, freeArray, settings));
    }
    catch (const rbfq::InputError& err)
    {
        fatalInput(coeffDict(), err);
    }
    catch (const rbfq::NumericalError& err)
    {
        FatalErrorInFunction
            << "rbfQuaternion: the RBF system cannot be trusted:" << nl
            << err.what() << nl
            << "(settings from " << coeffDict().name() << ")" << nl
            << "The mesh has not been moved." << nl
            << exit(FatalError);
    }

    motion_->setMaxDistance
    (
        returnReduce(motion_->localMaxDistance(), maxOp<scalar>())
    );

    Info<< "rbfQuaternion: set-up: " << centres.size() << " centres ("
        << movingPatchIDs_.size() << " moving, " << staticPatchIDs_.size()
        << " static patches), method "
        << rbfq::MeshMotion::methodName(settings.method).c_str()
        << ", kernel " << settings.kernel.c_str() << " "
        << motion_->interpolator().kernel().parameterDescription().c_str();
    if (settings.method == rbfq::MeshMotion::hybrid)
    {
        Info<< ", weight " << settings.weight.c_str();
    }
    Info<< ", solver " << motion_->interpolator().solverName().c_str()
        << ", condition estimate "
        << sig(motion_->interpolator().conditionEstimate(), 2).c_str()
        << ", " << returnReduce(motion_->nPoints(), sumOp<label>())
        << " positions evaluated"
        << (emptyDir_ >= 0 ? " (2D)" : " (3D)")
        << ", set-up time " << sig(timer.elapsedTime()).c_str() << " s"
        << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rbfQuaternionMotionSolver::rbfQuaternionMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    displacementMotionSolver(mesh, dict, typeName),
    movingPatchIDs_(),
    patchMotions_(),
    staticPatchIDs_(),
    emptyDir_(-1),
    planeNormal_(rbfq::Vec3::Zero()),
    checkMotion_("warn"),
    nSteps_(0)
{
    checkKeywords();
    readCheckMotion();
    readPatches();
    setUp();
}


Foam::rbfQuaternionMotionSolver::rbfQuaternionMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const pointVectorField& pointDisplacement,
    const pointIOField& points0
)
:
    displacementMotionSolver(mesh, dict, pointDisplacement, points0, typeName),
    movingPatchIDs_(),
    patchMotions_(),
    staticPatchIDs_(),
    emptyDir_(-1),
    planeNormal_(rbfq::Vec3::Zero()),
    checkMotion_("warn"),
    nSteps_(0)
{
    checkKeywords();
    readCheckMotion();
    readPatches();
    setUp();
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
            surfaceDisp[m] = rbfq::BoundarySurface::mergedPositions
            (
                pieces, pieceToMerged_[m], surfaces_[m].size()
            );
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

    // The moved mesh must be valid: never move it silently into inverted
    // cells
    if (checkMotion_ != "none")
    {
        const tmp<pointField> tnewPoints(curPoints());
        if (mesh().checkMeshMotion(tnewPoints(), false))
        {
            if (checkMotion_ == "stop")
            {
                FatalErrorInFunction
                    << "rbfQuaternion: at time " << mesh().time().timeName()
                    << " the motion gives an invalid mesh (inverted cells,"
                    << " negative face areas or face pyramids, or faces more"
                    << " than 90 degrees non-orthogonal)." << nl
                    << "The mesh has not been moved.  This boundary motion is"
                    << " beyond what these settings can follow: try a larger"
                    << " supportRadius, a smoother kernel (e.g. WendlandC2),"
                    << " or method hybrid." << nl
                    << "(checkMotion stop; 'warn' reports and goes on.)" << nl
                    << exit(FatalError);
            }
            WarningInFunction
                << "rbfQuaternion: at time " << mesh().time().timeName()
                << " the motion gives an invalid mesh (inverted cells,"
                << " negative face areas or face pyramids, or faces more than"
                << " 90 degrees non-orthogonal); run checkMesh on it."
                << " (checkMotion stop ends the run before such a mesh is"
                << " used.)" << endl;
        }
    }

    ++nSteps_;
    Info<< "rbfQuaternion: step " << nSteps_ << " time "
        << mesh().time().timeName()
        << ": solve " << sig(timings.fit).c_str()
        << " s, evaluate " << sig(timings.evaluate).c_str()
        << " s, blend " << sig(timings.blend).c_str()
        << " s, total " << sig(timer.elapsedTime()).c_str()
        << " s, max boundary displacement "
        << sig(maxBoundaryDisp, 6).c_str() << endl;
}


void Foam::rbfQuaternionMotionSolver::updateMesh(const mapPolyMesh& mpm)
{
    displacementMotionSolver::updateMesh(mpm);
    readPatches();
    setUp();
}


// ************************************************************************* //
