/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The core's settings from rbfQuaternionCoeffs: the method, the kernel and
    its parameter, the RBF system's options and the data reduction; the
    method reads its own keywords (rbfq::MotionMethod::readKeywords).  A bad value is a FatalIOError naming the
    keyword (and, for names, the valid choices).

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamKeywords.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
        readKernel(s);
        readRbfOptions(s);
        readReduction(s);

        // The method's own keywords (its registration declares them)
        rbfq::MotionMethod::readKeywords(rbfqDictionaryKeywords(d), s);
    }
    catch (const rbfq::InputError& err)
    {
        fatalInput(d, err);
    }

    return s;
}


void Foam::rbfQuaternionMotionSolver::readKernel
(
    rbfq::MeshMotion::Settings& s
) const
{
    const dictionary& d = coeffDict();
    s.kernel = d.getOrDefault<word>("kernel", "WendlandC2");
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
        if (needed == "supportRadius" && p == needed && !d.found(p))
        {
            // The default, from the geometry: defaultSupportRadius (set-up)
            continue;
        }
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
}


void Foam::rbfQuaternionMotionSolver::readRbfOptions
(
    rbfq::MeshMotion::Settings& s
) const
{
    const dictionary& d = coeffDict();

    // Polynomial and solver
    std::unique_ptr<rbfq::Kernel> probe
    (
        rbfq::Kernel::New(s.kernel, s.kernelParameters)
    );
    // On by default for some methods (rigidMotionRbf: a motion common to
    // every centre is then reproduced exactly)
    s.rbf.polynomial = d.getOrDefault<bool>
    (
        "polynomial",
        probe->conditionallyPositiveDefinite()
     || rbfq::MotionMethod::keywordsOf(s.method).polynomialByDefault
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

    // Anisotropic distance: the factors of the x, y, z components (on a
    // wedge: axial, radial, circumferential), checked by the interpolator
    const vector scale =
        d.getOrDefault<vector>("distanceScaling", vector(1, 1, 1));
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        s.rbf.distanceScale[c] = scale[c];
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
}


void Foam::rbfQuaternionMotionSolver::readReduction
(
    rbfq::MeshMotion::Settings& s
) const
{
    const dictionary& d = coeffDict();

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
}


// ************************************************************************* //
