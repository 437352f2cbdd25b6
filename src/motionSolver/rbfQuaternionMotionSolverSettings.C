/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The core's settings from rbfQuaternionCoeffs: the method, the kernel and
    its parameter, the RBF system's options, the data reduction and the
    method's own keywords.  A bad value is a FatalIOError naming the
    keyword (and, for names, the valid choices).

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"

#include <algorithm>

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
        readMethodKeywords(s);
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
    // rigidMotionRbf: with the polynomial a motion common to every
    // centre is reproduced exactly (a rigid whole-domain motion)
    const bool rigid = (s.method == "rigidMotionRbf");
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


void Foam::rbfQuaternionMotionSolver::readMethodKeywords
(
    rbfq::MeshMotion::Settings& s
) const
{
    const dictionary& d = coeffDict();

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

// ************************************************************************* //
