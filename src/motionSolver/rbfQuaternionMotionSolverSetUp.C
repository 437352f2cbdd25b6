/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Set-up, once: the boundary gathered over all processors, the centres
    (rbfq::BoundaryCentres), the points to move and the core's factorized
    system.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamCompat.H"
#include "rbfqFoamKeywords.H"
#include "Pstream.H"
#include "clockTime.H"

#include <algorithm>
#include <tuple>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::rbfQuaternionMotionSolver::mergeTolerance() const
{
    // 1e-9 of the mesh's extent (collective)
    boundBox bb(points0(), false);
    bb.reduce();
    return 1e-9*max(bb.mag(), VSMALL);
}


void Foam::rbfQuaternionMotionSolver::setUp()
{
    clockTime timer;

    findPlane();

    rbfq::MeshMotion::Settings settings = readSettings();

    const scalar mergeTol = mergeTolerance();

    gatherMovingPatches(mergeTol);
    defaultLengths(settings, mergeTol);

    findMirrorPlane();
    collectCentres(mergeTol);

    const rbfq::PointArray freePositions(findFreePoints());
    defaultSupportRadius(settings, freePositions, mergeTol);

    shareReduction(settings);
    constructMotion(settings, freePositions);
    setUpSlidingCorrection();

    logSetUp(timer.elapsedTime());
}


void Foam::rbfQuaternionMotionSolver::findPlane()
{
    emptyDir_ = -1;
    if (findWedge())
    {
        // Axisymmetric: the 2D path moves the slab (a, r, R phi), its z
        // the angle (rbfQuaternionMotionSolverWedge.C)
        emptyDir_ = 2;
    }
    else if (mesh().nSolutionD() == 2)
    {
        const Vector<label>& solD = mesh().solutionD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] < 0)
            {
                emptyDir_ = d;
            }
        }
    }
    else if (mesh().nSolutionD() != 3)
    {
        FatalErrorInFunction
            << "rbfQuaternion: " << mesh().nSolutionD() << "D meshes are not"
            << " supported (3D, or 2D one cell thick)." << nl
            << exit(FatalError);
    }
    plane_ = rbfq::MotionPlane(emptyDir_);
}


void Foam::rbfQuaternionMotionSolver::gatherMovingPatches
(
    const scalar mergeTol
)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    surfaces_.clear();
    pieceToMerged_.clear();
    forAll(movingPatchIDs_, m)
    {
        const polyPatch& pp = pbm[movingPatchIDs_[m]];

        std::vector<std::vector<int>> map;
        surfaces_.push_back(gatheredPatch(pp, mergeTol, map));
        pieceToMerged_.push_back(map);

        if (surfaces_.back().size() == 0)
        {
            FatalIOErrorInFunction(coeffDict())
                << "rbfQuaternion: moving patch '" << pp.name()
                << "' has no faces." << nl << exit(FatalIOError);
        }
    }
}


void Foam::rbfQuaternionMotionSolver::defaultLengths
(
    rbfq::MeshMotion::Settings& settings,
    const scalar mergeTol
) const
{
    // Data reduction: by default the wall correction reaches a quarter of
    // the moving patches' extent; so does rigidMotionRbf's rotation taper.
    // The hybrid's Gaussian weight (not given: < 0) falls to exp(-1) at
    // half that extent
    if
    (
        !(
            settings.reduction.correctionRadius <= 0
         || settings.rotationTaper < 0
         || settings.rotationReach < 0
         || settings.weightParameters.shapeParameter < 0
        )
    )
    {
        return;
    }
    boundBox bodies;
    for (const rbfq::BoundarySurface& surface : surfaces_)
    {
        const rbfq::PointArray& sp = surface.points();
        for (label i = 0; i < sp.rows(); ++i)
        {
            bodies.add(project(point(sp(i, 0), sp(i, 1), sp(i, 2))));
        }
    }
    const scalar quarter = 0.25*max(bodies.mag(), mergeTol);
    if (settings.reduction.correctionRadius <= 0)
    {
        settings.reduction.correctionRadius = quarter;
    }
    if (settings.rotationTaper < 0)
    {
        settings.rotationTaper = quarter;
    }
    if (settings.rotationReach < 0)
    {
        // A twentieth of the extent: rigidMotionRbf's rotations fade into
        // the rbf method's displacements from there where bodies turn
        // differently (doc/method.md section 3c)
        settings.rotationReach = 0.2*quarter;
    }
    if (settings.weightParameters.shapeParameter < 0)
    {
        // w = exp(-1) at half the extent from the wall
        settings.weightParameters.shapeParameter =
            2/max(bodies.mag(), mergeTol);
    }
}


void Foam::rbfQuaternionMotionSolver::collectCentres(const scalar mergeTol)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // This processor's static patch points and their shortest edges, then
    // every processor's
    List<pointField> procStatic(Pstream::nProcs());
    List<scalarField> procStaticH(Pstream::nProcs());
    {
        DynamicList<point> pts;
        DynamicList<scalar> hs;
        forAll(staticPatchIDs_, s)
        {
            const polyPatch& pp = pbm[staticPatchIDs_[s]];
            const rbfq::PointArray local
            (
                rbfqConvert::toArray(pointField(refPoints0(), pp.meshPoints()))
            );
            const std::vector<double> h
            (
                rbfq::BoundaryCentres::shortestEdges
                (
                    local, rbfqConvert::toFaces(pp.localFaces()), plane_
                )
            );
            forAll(pp.meshPoints(), i)
            {
                pts.append(refPoints0()[pp.meshPoints()[i]]);
                hs.append(h[i]);
            }
        }
        procStatic[Pstream::myProcNo()] = pts;
        procStaticH[Pstream::myProcNo()] = hs;
    }
    Pstream::gatherList(procStatic);
    Pstream::scatterList(procStatic);
    Pstream::gatherList(procStaticH);
    Pstream::scatterList(procStaticH);

    DynamicList<point> allStatic;
    std::vector<double> allStaticH;
    forAll(procStatic, proci)
    {
        allStatic.append(procStatic[proci]);
        allStaticH.insert
        (
            allStaticH.end(), procStaticH[proci].begin(), procStaticH[proci].end()
        );
    }

    centres_.reset
    (
        new rbfq::BoundaryCentres
        (
            surfaces_, rbfqConvert::toArray(allStatic), allStaticH, plane_,
            mirror_, mergeTol
        )
    );
    if (centres_->nMerged())
    {
        Info<< "rbfQuaternion: " << centres_->nMerged() << " near-coincident"
            << " boundary points merged (closer than 1e-3 of the local"
            << " edge length)" << endl;
    }
}


rbfq::PointArray Foam::rbfQuaternionMotionSolver::findFreePoints()
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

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
    checkConstraintPatches();
    findSlidingPoints(onBoundary);

    // The positions to evaluate: in 2D the front and back points of a
    // column project onto one position, evaluated once
    std::vector<std::tuple<scalar, scalar, scalar, label>> keyed;
    keyed.reserve(freePoints_.size());
    forAll(freePoints_, i)
    {
        const point p(project(refPoints0()[freePoints_[i]]));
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
    return rbfqConvert::toArray(unique);
}


void Foam::rbfQuaternionMotionSolver::shareReduction
(
    rbfq::MeshMotion::Settings& settings
) const
{
    // In parallel, a data reduction measures each step's boundary error on
    // a share of the (replicated) centres per processor, completed by one
    // sum over the processors: every row is measured by one processor, so
    // the sum is exact and the same everywhere
    if (!Pstream::parRun())
    {
        return;
    }
    const long n = long(centres_->size());
    const long me = Pstream::myProcNo();
    const long np = Pstream::nProcs();
    settings.reduction.shareBegin = n*me/np;
    settings.reduction.shareCount = n*(me + 1)/np - n*me/np;
    settings.reduction.sumOverProcesses = [](Eigen::MatrixXd& e)
    {
        scalarList sum(label(e.size()));
        std::copy(e.data(), e.data() + e.size(), sum.begin());
        Pstream::listCombineGather(sum, plusEqOp<scalar>());
        rbfqCompat::broadcastList(sum);
        std::copy(sum.begin(), sum.end(), e.data());
    };
}


void Foam::rbfQuaternionMotionSolver::constructMotion
(
    const rbfq::MeshMotion::Settings& settings,
    const rbfq::PointArray& freePositions
)
{
    const rbfqDictionaryKeywords keywords(coeffDict());
    try
    {
        motion_.reset
        (
            new rbfq::MeshMotion
            (
                centres_->positions(), freePositions, settings,
                centres_->bodies(), &keywords
            )
        );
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
            << defaultRadiusRemedies(settings).c_str()
            << "(settings from " << coeffDict().name() << ")" << nl
            << "The mesh has not been moved." << nl
            << exit(FatalError);
    }

    motion_->setMaxDistance
    (
        returnReduce(motion_->localMaxDistance(), maxOp<scalar>())
    );
}


void Foam::rbfQuaternionMotionSolver::logSetUp(const scalar setUpTime) const
{
    const rbfq::ReducedInterpolator& interp = motion_->interpolation();
    std::string system;
    if (interp.reduced())
    {
        const rbfq::ReductionOptions& r = interp.reduction();
        system =
            ", data reduction (tolerance " + sig(r.tolerance, 2)
          + ", reselect " + sig(r.reselectTolerance, 2) + ", "
          + std::to_string(r.minCentres) + " to "
          + std::to_string(r.maxCentres) + " centres, correction radius "
          + sig(r.correctionRadius, 3) + ", "
          + std::to_string(returnReduce(label(interp.nCorrected()), sumOp<label>()))
          + " positions corrected"
          + (
                r.shareCount >= 0
              ? ", each step's boundary error shared over the processors ("
              + std::to_string(r.shareCount) + " centres on the first)"
              : std::string()
            )
          + "): centres chosen at the first motion";
    }
    else
    {
        system =
            ", solver " + interp.interpolator()->solverName()
          + ", condition estimate "
          + sig(interp.interpolator()->conditionEstimate(), 2);
    }

    Info<< "rbfQuaternion: set-up: " << centres_->size() << " centres ("
        << movingPatchIDs_.size() << " moving, " << staticPatchIDs_.size()
        << " static patches), method "
        << motion_->settings().method.c_str()
        << ", kernel " << motion_->settings().kernel.c_str() << " "
        << motion_->method().kernel().parameterDescription().c_str()
        << motion_->method().description().c_str()
        << (motion_->settings().rbf.polynomial ? ", polynomial" : "")
        << system.c_str()
        << ", " << returnReduce(motion_->nPoints(), sumOp<label>())
        << " positions evaluated"
        << (emptyDir_ >= 0 ? " (2D)" : " (3D)")
        << ", set-up time " << sig(setUpTime).c_str() << " s"
        << endl;
}

// ************************************************************************* //
