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
    static const char* known[] =
    {
        "movingPatches", "staticPatches", "method", "kernel",
        "shapeParameter", "supportRadius", "polynomial", "solver",
        "regularization", "maxConditionNumber", "weight",
        "weightShapeParameter", "hybridBlend", "checkMotion",
        "reduction", "reductionTolerance", "reselectTolerance",
        "minCentres", "maxCentres", "correctionRadius",
        "correctionNeighbours", "rotationTaper", "evaluationCache"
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

    // Static patches hold their points fixed: a sliding condition there
    // would be silently ignored
    auto checkNotSliding = [&](const label patchi)
    {
        const word& t = pointDisplacement_.boundaryField()[patchi].type();
        if (t == "slip" || t == "fixedNormalSlip")
        {
            FatalIOErrorInFunction(d)
                << "rbfQuaternion: static patch '" << pbm[patchi].name()
                << "' has the sliding condition " << t << " in "
                << pointDisplacement_.name() << ", which this solver does"
                << " not follow: the points of static patches stay fixed."
                << nl << "Make the patch a symmetryPlane or symmetry patch"
                << " (its points then slide in its plane), or give it a"
                << " fixedValue condition." << nl << exit(FatalIOError);
        }
    };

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
    for (const label patchi : staticPatchIDs_)
    {
        checkNotSliding(patchi);
    }
}


rbfq::MeshMotion::Settings
Foam::rbfQuaternionMotionSolver::readSettings() const
{
    const dictionary& d = coeffDict();
    rbfq::MeshMotion::Settings s;

    try
    {
        s.method = d.getOrDefault<word>("method", "hybrid");
        if (!rbfq::MotionMethod::MethodRegistry::found(s.method))
        {
            throw rbfq::InputError
            (
                "method",
                "Unknown method '" + s.method + "'",
                rbfq::MeshMotion::methodNames()
            );
        }
        const bool rigid = (s.method == "rigidMotionRbf");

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
        // rigidMotionRbf: with the polynomial a motion common to every
        // centre is reproduced exactly (a rigid whole-domain motion)
        s.rbf.polynomial = d.getOrDefault<bool>
        (
            "polynomial",
            probe->conditionallyPositiveDefinite() || rigid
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

        s.rbf.evaluationCacheMiB = d.getOrDefault<scalar>
        (
            "evaluationCache", s.rbf.evaluationCacheMiB
        );
        if (!(s.rbf.evaluationCacheMiB >= 0))
        {
            throw rbfq::InputError
            (
                "evaluationCache",
                "evaluationCache (MiB) must be >= 0 (0: never store)"
            );
        }

        // Data reduction (the radius's default needs the patches: setUp)
        s.reduction.mode = rbfq::ReductionOptions::modeFromName
        (
            d.getOrDefault<word>("reduction", "auto")
        );
        s.reduction.tolerance =
            d.getOrDefault<scalar>("reductionTolerance", 1e-3);
        s.reduction.reselectTolerance =
            d.getOrDefault<scalar>("reselectTolerance", 1e-2);
        s.reduction.minCentres = d.getOrDefault<label>("minCentres", 32);
        s.reduction.maxCentres = d.getOrDefault<label>("maxCentres", 4000);
        s.reduction.correctionRadius =
            d.getOrDefault<scalar>("correctionRadius", 0);
        if (d.found("correctionRadius") && !(s.reduction.correctionRadius > 0))
        {
            throw rbfq::InputError
            (
                "correctionRadius", "correctionRadius must be > 0"
            );
        }
        s.reduction.correctionNeighbours =
            d.getOrDefault<label>("correctionNeighbours", 8);
        s.reduction.check();

        // rigidMotionRbf: the rotations' taper (negative: the default,
        // set from the moving patches' extent at set-up)
        s.rotationTaper = d.getOrDefault<scalar>("rotationTaper", -1);
        if (d.found("rotationTaper") && !(s.rotationTaper >= 0))
        {
            throw rbfq::InputError
            (
                "rotationTaper",
                "rotationTaper must be >= 0 (a length; 0: no taper)"
            );
        }

        // Hybrid weighting
        s.weight = d.getOrDefault<word>("weight", "Gaussian");
        s.weightParameters.shapeParameter =
            d.getOrDefault<scalar>("weightShapeParameter", 1);
        s.hybridBlend = d.getOrDefault<word>("hybridBlend", "gapAware");
        if (s.method == "hybrid")
        {
            // Validates the name and the shape parameter
            rbfq::Weight::New(s.weight, s.weightParameters);

            const std::vector<std::string> blends({"gapAware", "thesis"});
            if
            (
                std::find(blends.begin(), blends.end(), s.hybridBlend)
             == blends.end()
            )
            {
                throw rbfq::InputError
                (
                    "hybridBlend",
                    "Unknown hybridBlend '" + s.hybridBlend + "'",
                    blends
                );
            }
        }
    }
    catch (const rbfq::InputError& err)
    {
        fatalInput(d, err);
    }

    return s;
}

// ************************************************************************* //
