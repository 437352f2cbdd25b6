/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Reading and checking rbfQuaternionCoeffs: keywords, patches, settings.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "processorPolyPatch.H"
#include "valuePointPatchFields.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::checkKeywords() const
{
    // The general keywords, and those the registered methods declare
    static const char* known[] =
    {
        "movingPatches", "staticPatches", "method", "kernel",
        "shapeParameter", "supportRadius", "polynomial", "solver",
        "regularization", "maxConditionNumber", "checkMotion",
        "reduction", "reductionTolerance", "reselectTolerance",
        "minCentres", "maxCentres", "correctionRadius",
        "correctionNeighbours", "evaluationCache", "shapeRepair",
        "distanceScaling"
    };
    wordList valid;
    for (const char* k : known)
    {
        valid.append(word(k));
    }
    valid.append(toWordList(rbfq::MotionMethod::allKeywordNames()));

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


void Foam::rbfQuaternionMotionSolver::readShapeRepair()
{
    shapeRepair_ = ShapeRepairSettings();
    const dictionary* dPtr = coeffDict().findDict("shapeRepair");
    if (!dPtr)
    {
        if (coeffDict().found("shapeRepair"))
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: 'shapeRepair' must be a dictionary, e.g."
                << " shapeRepair { minQuality 0.2; layers 3; }" << nl
                << exit(FatalIOError);
        }
        return;
    }
    const dictionary& d = *dPtr;
    const wordList valid({"minQuality", "layers", "maxIterations", "maxCells"});
    for (const word& key : d.toc())
    {
        if (!valid.found(key))
        {
            FatalIOErrorInFunction(d)
                << "rbfQuaternion: unknown keyword '" << key
                << "' in shapeRepair" << nl
                << "Valid keywords: " << flatOutput(valid) << nl
                << exit(FatalIOError);
        }
    }
    ShapeRepairSettings& s = shapeRepair_;
    s.active = true;
    s.minQuality = d.getOrDefault<scalar>("minQuality", s.minQuality);
    s.layers = d.getOrDefault<label>("layers", s.layers);
    s.maxIterations = d.getOrDefault<label>("maxIterations", s.maxIterations);
    s.maxCells = d.getOrDefault<label>("maxCells", s.maxCells);
    const auto refuse = [&](const char* key, const char* rule)
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: shapeRepair keyword '" << key << "' "
            << rule << nl << exit(FatalIOError);
    };
    if (!(s.minQuality > 0 && s.minQuality < 1))
    {
        refuse
        (
            "minQuality",
            "must lie between 0 and 1 (a face pyramid's volume against"
            " its volume in the reference mesh, 1 for the reference cell)"
        );
    }
    if (s.layers < 0)
    {
        refuse("layers", "must be >= 0 (rings of cells around the bad ones)");
    }
    if (s.maxIterations < 1)
    {
        refuse("maxIterations", "must be >= 1");
    }
    if (s.maxCells < 1)
    {
        refuse("maxCells", "must be >= 1");
    }
}


Foam::labelList Foam::rbfQuaternionMotionSolver::selectPatches
(
    const wordRe& sel,
    const char* keyword
) const
{
    // A patch named literally must be a wall-like patch; processor and
    // constraint patches (empty, symmetry, wedge, cyclic, ...) that a group
    // or a pattern takes in are left out.
    const dictionary& d = coeffDict();
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    labelList ids;
    const label named = sel.isPattern() ? -1 : pbm.findPatchID(sel);
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        bool match = sel.match(pp.name());
        for (const word& g : pp.inGroups())
        {
            match = match || sel.match(g);
        }
        if (!match || isA<processorPolyPatch>(pp))
        {
            continue;
        }
        if (polyPatch::constraintType(pp.type()))
        {
            if (patchi == named)
            {
                FatalIOErrorInFunction(d)
                    << "rbfQuaternion: patch '" << pp.name() << "' in '"
                    << keyword << "' is of constraint type " << pp.type()
                    << " and cannot be a moving or static patch." << nl
                    << exit(FatalIOError);
            }
            continue;
        }
        ids.append(patchi);
    }
    if (ids.empty())
    {
        wordList groups(pbm.groupPatchIDs().sortedToc());
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: unknown patch '" << sel.c_str() << "' in '"
            << keyword << "' (no patch, patch group or, for a quoted"
            << " regular expression, matching patch)." << nl
            << "Valid patches: " << flatOutput(userPatchNames(pbm)) << nl
            << "Patch groups: " << flatOutput(groups) << nl
            << exit(FatalIOError);
    }
    return ids;
}


void Foam::rbfQuaternionMotionSolver::readMovingPatches()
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

    // The selectors: patch names, patch groups or (quoted) regular
    // expressions, as OpenFOAM's own patch lists take them; with a
    // dictionary, each with its motion
    List<wordRe> movingSelectors;
    List<const dictionary*> selectorMotions;
    if (ePtr->isDict())
    {
        for (const entry& e : ePtr->dict())
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(ePtr->dict())
                    << "rbfQuaternion: entry '" << e.keyword()
                    << "' of 'movingPatches' is not a dictionary." << nl
                    << "Each moving patch takes a dictionary with its"
                    << " solidBodyMotionFunction, or {} for a motion from"
                    << " pointDisplacement." << nl << exit(FatalIOError);
            }
            movingSelectors.append(wordRe(e.keyword()));
            selectorMotions.append(&e.dict());
        }
    }
    else
    {
        movingSelectors = d.get<List<wordRe>>("movingPatches");
        selectorMotions.setSize(movingSelectors.size(), nullptr);
    }

    if (movingSelectors.empty())
    {
        FatalIOErrorInFunction(d)
            << "rbfQuaternion: 'movingPatches' is empty." << nl
            << "Patches: " << flatOutput(userPatchNames(pbm)) << nl
            << exit(FatalIOError);
    }

    DynamicList<label> moving;
    DynamicList<label> fromSelector;
    forAll(movingSelectors, seli)
    {
        const labelList ids
        (
            selectPatches(movingSelectors[seli], "movingPatches")
        );
        for (const label patchi : ids)
        {
            const label k = moving.find(patchi);
            if (k < 0)
            {
                moving.append(patchi);
                fromSelector.append(seli);
            }
            else if (selectorMotions[seli] && fromSelector[k] != seli)
            {
                FatalIOErrorInFunction(d)
                    << "rbfQuaternion: patch '" << pbm[patchi].name()
                    << "' is selected by both '"
                    << movingSelectors[fromSelector[k]].c_str() << "' and '"
                    << movingSelectors[seli].c_str()
                    << "' in 'movingPatches': give it one motion." << nl
                    << exit(FatalIOError);
            }
        }
    }
    movingPatchIDs_.transfer(moving);

    patchMotions_.clear();
    patchMotions_.setSize(movingPatchIDs_.size());
    forAll(movingPatchIDs_, m)
    {
        const dictionary* pdPtr = selectorMotions[fromSelector[m]];
        if (pdPtr)
        {
            readPatchMotion(m, *pdPtr);
        }
    }
}


void Foam::rbfQuaternionMotionSolver::readPatchMotion
(
    const label m,
    const dictionary& pd
)
{
    const word& name = mesh().boundaryMesh()[movingPatchIDs_[m]].name();
    if (pd.found("solidBodyMotionFunction"))
    {
        patchMotions_.set(m, solidBodyMotionFunction::New(pd, mesh().time()));
    }
    else if (!pd.empty())
    {
        FatalIOErrorInFunction(pd)
            << "rbfQuaternion: the motion of moving patch '"
            << name << "' has no 'solidBodyMotionFunction'."
            << nl << "Give one (e.g. rotatingMotion, linearMotion,"
            << " multiMotion, tabulated6DoFMotion), or leave the"
            << " dictionary empty to take the motion from"
            << " 0/pointDisplacement." << nl
            << exit(FatalIOError);
    }
}


void Foam::rbfQuaternionMotionSolver::checkMovingConditions() const
{
    // A motion from pointDisplacement needs a condition that sets values
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    forAll(movingPatchIDs_, m)
    {
        const pointPatchVectorField& ppf =
            pointDisplacement_.boundaryField()[movingPatchIDs_[m]];
        if (!patchMotions_.set(m) && !isA<valuePointPatchVectorField>(ppf))
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: moving patch '"
                << pbm[movingPatchIDs_[m]].name()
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
}


void Foam::rbfQuaternionMotionSolver::readStaticPatches()
{
    const dictionary& d = coeffDict();
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // Static patches: given, or every other non-constraint patch
    DynamicList<label> ids;
    if (d.found("staticPatches"))
    {
        // A moving patch named here is an error; one that a group or a
        // pattern takes in stays moving
        for (const wordRe& sel : d.get<List<wordRe>>("staticPatches"))
        {
            for (const label patchi : selectPatches(sel, "staticPatches"))
            {
                if (!movingPatchIDs_.found(patchi))
                {
                    if (!ids.found(patchi))
                    {
                        ids.append(patchi);
                    }
                }
                else if (!sel.isPattern() && sel == pbm[patchi].name())
                {
                    FatalIOErrorInFunction(d)
                        << "rbfQuaternion: patch '" << pbm[patchi].name()
                        << "' is both moving and static." << nl
                        << exit(FatalIOError);
                }
            }
        }
    }
    else
    {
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
    }
    staticPatchIDs_.transfer(ids);

    // Static patches with slip or fixedNormalSlip conditions slide
    // (rbfQuaternionMotionSolverSliding.C)
    readSlipPatches();
}


void Foam::rbfQuaternionMotionSolver::readPatches()
{
    readMovingPatches();
    checkDisplacementFile();
    checkMovingConditions();
    readStaticPatches();

    // What the names, groups and patterns selected
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    wordList movingNames(movingPatchIDs_.size());
    forAll(movingPatchIDs_, i)
    {
        movingNames[i] = pbm[movingPatchIDs_[i]].name();
    }
    wordList staticNames(staticPatchIDs_.size());
    forAll(staticPatchIDs_, i)
    {
        staticNames[i] = pbm[staticPatchIDs_[i]].name();
    }
    Info<< "rbfQuaternion: moving patches " << flatOutput(movingNames)
        << ", static patches " << flatOutput(staticNames) << endl;
}

// ************************************************************************* //
