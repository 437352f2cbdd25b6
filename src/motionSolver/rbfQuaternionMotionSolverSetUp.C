/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Set-up, once: the boundary gathered over all processors, the centres,
    the points to move and the core's factorized system.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamMessages.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamCompat.H"
#include "transformField.H"
#include "Pstream.H"
#include "clockTime.H"
#include "wedgePolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "coupledPolyPatch.H"
#include "PatchTools.H"
#include "valuePointPatchFields.H"
#include "CentreMerge.H"
#include "primitiveEntry.H"

#include <functional>
#include <map>

#include <algorithm>
#include <tuple>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
    if (patchMotions_.set(m))
    {
        const labelList& meshPoints =
            mesh().boundaryMesh()[movingPatchIDs_[m]].meshPoints();
        const pointField localPoints0(points0(), meshPoints);
        return
            transformPoints(patchMotions_[m].transformation(), localPoints0)
          - localPoints0;
    }

    // The condition's own values (evaluated by solve), not the internal
    // field: at a point the patch shares with another patch the internal
    // field holds the value of whichever patch OpenFOAM evaluated last (the
    // order of constant/polyMesh/boundary), so a static patch after this
    // one would hold the shared points fixed
    return tmp<vectorField>
    (
        new vectorField
        (
            static_cast<const vectorField&>
            (
                refCast<const valuePointPatchVectorField>
                (
                    pointDisplacement_.boundaryField()[movingPatchIDs_[m]]
                )
            )
        )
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

    rbfq::MeshMotion::Settings settings = readSettings();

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

    // Data reduction: by default the wall correction reaches a quarter of
    // the moving patches' extent; so does rigidMotionRbf's rotation taper
    if (settings.reduction.correctionRadius <= 0 || settings.rotationTaper < 0)
    {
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
    }

    // Candidate centres: (projected position, rank, source, local spacing);
    // moving patches rank before static ones where a point is on both
    typedef std::tuple<scalar, scalar, scalar, int, int, int, scalar>
        Candidate;
    std::vector<Candidate> candidates;

    // The shortest edge (projected: not the 2D thickness) at each point
    auto shortestEdges = [this]
    (
        const label nPoints,
        const std::function<point(label)>& pointAt,
        const std::function<void(std::function<void(label, label)>)>& edges
    )
    {
        scalarField h(nPoints, GREAT);
        edges
        (
            [&](label a, label b)
            {
                const scalar l = mag(project(pointAt(a)) - project(pointAt(b)));
                if (l > 0)
                {
                    h[a] = min(h[a], l);
                    h[b] = min(h[b], l);
                }
            }
        );
        forAll(h, i)
        {
            if (h[i] == GREAT)
            {
                h[i] = 0;
            }
        }
        return h;
    };

    for (int m = 0; m < int(surfaces_.size()); ++m)
    {
        const rbfq::PointArray& sp = surfaces_[m].points();
        const rbfq::BoundarySurface::FaceList& sf = surfaces_[m].faces();
        const scalarField h
        (
            shortestEdges
            (
                sp.rows(),
                [&sp](label i) { return point(sp(i, 0), sp(i, 1), sp(i, 2)); },
                [&sf](std::function<void(label, label)> edge)
                {
                    for (const auto& f : sf)
                    {
                        for (std::size_t k = 0; k < f.size(); ++k)
                        {
                            edge(f[k], f[(k + 1) % f.size()]);
                        }
                    }
                }
            )
        );
        for (int i = 0; i < sp.rows(); ++i)
        {
            const point p(project(point(sp(i, 0), sp(i, 1), sp(i, 2))));
            candidates.push_back(Candidate(p.x(), p.y(), p.z(), 0, m, i, h[i]));
        }
    }

    List<pointField> procStatic(nProcs);
    List<scalarField> procStaticH(nProcs);
    {
        DynamicList<point> pts;
        DynamicList<scalar> hs;
        forAll(staticPatchIDs_, s)
        {
            const polyPatch& pp = pbm[staticPatchIDs_[s]];
            const labelList& mp = pp.meshPoints();
            const faceList& lf = pp.localFaces();
            const scalarField h
            (
                shortestEdges
                (
                    mp.size(),
                    [&](label i) { return points0()[mp[i]]; },
                    [&lf](std::function<void(label, label)> edge)
                    {
                        for (const face& f : lf)
                        {
                            forAll(f, k)
                            {
                                edge(f[k], f.nextLabel(k));
                            }
                        }
                    }
                )
            );
            forAll(mp, i)
            {
                pts.append(project(points0()[mp[i]]));
                hs.append(h[i]);
            }
        }
        procStatic[myProc] = pts;
        procStaticH[myProc] = hs;
    }
    Pstream::gatherList(procStatic);
    Pstream::scatterList(procStatic);
    Pstream::gatherList(procStaticH);
    Pstream::scatterList(procStaticH);
    forAll(procStatic, proci)
    {
        forAll(procStatic[proci], i)
        {
            const point& p = procStatic[proci][i];
            candidates.push_back
            (
                Candidate(p.x(), p.y(), p.z(), 1, -1, -1, procStaticH[proci][i])
            );
        }
    }

    // Sorted, exact duplicates (same point on several processors, front and
    // back of a 2D column, a point shared by two patches) removed: every
    // processor gets the same centres in the same order
    std::sort(candidates.begin(), candidates.end());
    centreSources_.clear();
    std::vector<rbfq::Vec3> centres;
    std::vector<double> spacing;
    std::vector<int> priority;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
        const Candidate& c = candidates[k];
        const rbfq::Vec3 x(std::get<0>(c), std::get<1>(c), std::get<2>(c));
        const scalar h = std::get<6>(c);
        if (!centres.empty() && (centres.back() - x).norm() <= mergeTol)
        {
            if (h > 0 && (spacing.back() == 0 || h < spacing.back()))
            {
                spacing.back() = h;
            }
            continue;
        }
        centres.push_back(x);
        spacing.push_back(h);
        priority.push_back(std::get<3>(c));
        CentreSource src;
        src.moving = std::get<4>(c);
        src.point = std::get<5>(c);
        src.mirror = false;
        centreSources_.push_back(src);
    }

    // Their mirror images across a symmetry plane (those not on it)
    findMirrorPlane();
    if (mag(mirrorNormal_) > 0)
    {
        const rbfq::Vec3 n(rbfqConvert::toVec3(mirrorNormal_));
        const rbfq::Vec3 o(rbfqConvert::toVec3(mirrorOrigin_));
        const std::size_t nOwn = centres.size();
        for (std::size_t k = 0; k < nOwn; ++k)
        {
            const double h = n.dot(centres[k] - o);
            if (std::abs(h) > mergeTol)
            {
                centres.push_back(centres[k] - 2*h*n);
                spacing.push_back(spacing[k]);
                priority.push_back(2);
                CentreSource src(centreSources_[k]);
                src.mirror = true;
                centreSources_.push_back(src);
            }
        }
    }

    // Near-coincident centres (closer than 1e-3 of the local spacing, e.g.
    // a baffle's sides, a trailing edge closed far below its cells, a point
    // a hair off the symmetry plane and its image) are one: the moving
    // patch's, then the static patch's, then the mirror image's
    {
        rbfq::PointArray all(label(centres.size()), 3);
        for (std::size_t k = 0; k < centres.size(); ++k)
        {
            all.row(k) = centres[k].transpose();
        }
        const rbfq::CentreMerge merge(all, spacing, priority, 1e-3, mergeTol);
        if (merge.nMerged())
        {
            std::vector<rbfq::Vec3> keptCentres;
            std::vector<CentreSource> keptSources;
            for (std::size_t k = 0; k < centres.size(); ++k)
            {
                if (merge.kept(k))
                {
                    keptCentres.push_back(centres[k]);
                    keptSources.push_back(centreSources_[k]);
                }
            }
            Info<< "rbfQuaternion: " << merge.nMerged() << " near-coincident"
                << " boundary points merged (closer than 1e-3 of the local"
                << " edge length)" << endl;
            centres.swap(keptCentres);
            centreSources_.swap(keptSources);
        }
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
    setConstraints(onBoundary);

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

    // The body of every centre, for the hybrid's gap-aware blend: each
    // moving patch is one body, the static patches -1 (fixed walls)
    std::vector<int> bodies(centreSources_.size());
    for (std::size_t k = 0; k < centreSources_.size(); ++k)
    {
        bodies[k] = centreSources_[k].moving;
    }

    // In parallel, a data reduction measures each step's boundary error on
    // a share of the (replicated) centres per processor, completed by one
    // sum over the processors: every row is measured by one processor, so
    // the sum is exact and the same everywhere
    if (Pstream::parRun())
    {
        const long n = long(centreArray.rows());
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

    try
    {
        motion_.reset
        (
            new rbfq::MeshMotion(centreArray, freeArray, settings, bodies)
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
            << "(settings from " << coeffDict().name() << ")" << nl
            << "The mesh has not been moved." << nl
            << exit(FatalError);
    }

    motion_->setMaxDistance
    (
        returnReduce(motion_->localMaxDistance(), maxOp<scalar>())
    );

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

    Info<< "rbfQuaternion: set-up: " << centres.size() << " centres ("
        << movingPatchIDs_.size() << " moving, " << staticPatchIDs_.size()
        << " static patches), method "
        << settings.method.c_str()
        << ", kernel " << settings.kernel.c_str() << " "
        << motion_->method().kernel().parameterDescription().c_str()
        << motion_->method().description().c_str()
        << (motion_->settings().rbf.polynomial ? ", polynomial" : "")
        << system.c_str()
        << ", " << returnReduce(motion_->nPoints(), sumOp<label>())
        << " positions evaluated"
        << (emptyDir_ >= 0 ? " (2D)" : " (3D)")
        << ", set-up time " << sig(timer.elapsedTime()).c_str() << " s"
        << endl;
}

// ************************************************************************* //


void Foam::rbfQuaternionMotionSolver::readState()
{
    // What is carried from step to step: the method's state (e.g. the
    // rotation branches of rigidMotionRbf) and the reduction's centres
    const bool hasState = !motion_->state().empty();
    const bool reduced = motion_->interpolation().reduced();
    if (!hasState && !reduced)
    {
        state_.clear();
        return;
    }

    const Time& runTime = mesh().time();
    IOobject io
    (
        "rbfQuaternionState",
        runTime.timeName(),
        "uniform",
        mesh(),
        IOobject::NO_READ,
        IOobject::AUTO_WRITE,
        true
    );
    const bool found = io.typeHeaderOk<IOdictionary>(true);
    if (found)
    {
        io.readOpt() = IOobject::MUST_READ;
    }
    state_.reset(new IOdictionary(io));
    const fileName where(runTime.timeName()/"uniform"/io.name());

    if (found && hasState)
    {
        const word method(state_->getOrDefault<word>("method", word::null));
        const scalarList values
        (
            state_->getOrDefault<scalarList>("state", scalarList())
        );
        std::vector<double> s(values.begin(), values.end());
        if (method != motion_->settings().method)
        {
            WarningInFunction
                << "rbfQuaternion: " << state_->objectPath() << " was written"
                << " by method '" << method << "', not '"
                << motion_->settings().method.c_str() << "': not used;"
                << " rotations start on their principal branch"
                << " (|angle| <= 180 degrees)." << endl;
        }
        else
        {
            try
            {
                motion_->setState(s);
                Info<< "rbfQuaternion: state read from " << where << endl;
            }
            catch (const rbfq::InputError& err)
            {
                WarningInFunction
                    << "rbfQuaternion: " << state_->objectPath()
                    << " not used: " << err.what() << nl
                    << "    Rotations start on their principal branch"
                    << " (|angle| <= 180 degrees)." << endl;
            }
        }
    }
    if (found && reduced && state_->found("selection"))
    {
        const labelList sel(state_->get<labelList>("selection"));
        try
        {
            motion_->setSelection(std::vector<int>(sel.begin(), sel.end()));
            Info<< "rbfQuaternion: " << sel.size()
                << " reduced centres read from " << where << endl;
        }
        catch (const rbfq::InputError& err)
        {
            WarningInFunction
                << "rbfQuaternion: the reduced centres of "
                << state_->objectPath() << " not used: " << err.what() << nl
                << "    They are chosen again at the first step." << endl;
        }
        catch (const rbfq::NumericalError& err)
        {
            FatalErrorInFunction
                << "rbfQuaternion: the reduced centres of "
                << state_->objectPath() << " give a system that cannot be"
                << " trusted:" << nl << err.what() << nl
                << exit(FatalError);
        }
    }
    if (!found && runTime.value() > 0)
    {
        WarningInFunction
            << "rbfQuaternion: no " << where << " at the start time "
            << runTime.timeName() << ":"
            << (
                   hasState
                 ? " the rotations of the boundary start on their principal"
                   " branch (|angle| <= 180 degrees)."
                 : ""
               )
            << (
                   reduced
                 ? " the reduced centres are chosen again at the first step"
                   " (the motion differs slightly from an uninterrupted"
                   " run's)."
                 : ""
               )
            << "  A restart from a time this solver wrote finds it there."
            << endl;
    }
    storeState();
}


void Foam::rbfQuaternionMotionSolver::storeState()
{
    if (!state_.valid())
    {
        return;
    }
    state_->set("method", word(motion_->settings().method));
    state_->set("nCentres", label(motion_->nCentres()));

    const std::vector<double> s(motion_->state());
    if (!s.empty())
    {
        // The tokens of the list "N (s0 s1 ...)" directly: set() with a
        // scalarList would print it to a string and parse that back, every
        // step (6 values per boundary point; what is written is the same)
        List<token> tokens(label(s.size()) + 3);
        label k = 0;
        tokens[k++] = token(label(s.size()));
        tokens[k++] = token(token::BEGIN_LIST);
        for (const double v : s)
        {
            tokens[k++] = token(scalar(v));
        }
        tokens[k++] = token(token::END_LIST);
        state_->set(new primitiveEntry("state", std::move(tokens)));
    }
    if (motion_->interpolation().reduced())
    {
        const std::vector<int>& sel = motion_->selection();
        labelList selection(label(sel.size()));
        std::copy(sel.begin(), sel.end(), selection.begin());
        state_->set("selection", selection);
    }
}


void Foam::rbfQuaternionMotionSolver::setConstraints(const boolList& onBoundary)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // Patches whose points this solver cannot move consistently
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<wedgePolyPatch>(pp))
        {
            FatalErrorInFunction
                << "rbfQuaternion: patch '" << pp.name() << "' is a wedge:"
                << " axisymmetric (wedge) meshes are not supported (their"
                << " points would have to turn with the wedge, not stay in"
                << " a plane)." << nl
                << "Use a 3D mesh, or a one-cell-thick 2D mesh with empty"
                << " front and back." << nl << exit(FatalError);
        }
        if (isA<coupledPolyPatch>(pp) && !isA<processorPolyPatch>(pp))
        {
            FatalErrorInFunction
                << "rbfQuaternion: patch '" << pp.name() << "' is of coupled"
                << " type " << pp.type() << ": cyclic and other coupled"
                << " patches are not supported (the points of their two"
                << " sides would move differently)." << nl
                << "Make its points a static patch, or use another motion"
                << " solver for this mesh." << nl << exit(FatalError);
        }
    }

    // Free points on symmetry patches: the normals of the planes they must
    // stay in
    std::map<label, std::vector<vector>> normals;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        const bool plane = isA<symmetryPlanePolyPatch>(pp);
        if (!plane && !isA<symmetryPolyPatch>(pp))
        {
            continue;
        }
        const labelList& mp = pp.meshPoints();
        // Parallel-consistent point normals (for symmetryPlane the plane's)
        const tmp<pointField> tn
        (
            plane
          ? tmp<pointField>
            (
                new pointField
                (
                    mp.size(), refCast<const symmetryPlanePolyPatch>(pp).n()
                )
            )
          : PatchTools::pointNormals(mesh(), pp)
        );
        forAll(mp, i)
        {
            if (!onBoundary[mp[i]])
            {
                normals[mp[i]].push_back(tn()[i]/max(mag(tn()[i]), VSMALL));
            }
        }
    }

    slidingPoints_.setSize(label(normals.size()));
    slidingProjections_.setSize(label(normals.size()));
    label k = 0;
    for (const auto& pn : normals)
    {
        // Independent normals (Gram-Schmidt)
        std::vector<vector> basis;
        for (const vector& n : pn.second)
        {
            vector r(n);
            for (const vector& b : basis)
            {
                r -= (r & b)*b;
            }
            if (mag(r) > 1e-3)
            {
                basis.push_back(r/mag(r));
            }
        }
        tensor P(tensor::I);
        for (const vector& b : basis)
        {
            P -= b*b;
        }
        slidingPoints_[k] = pn.first;
        slidingProjections_[k] = P;
        ++k;
    }

    if (returnReduce(slidingPoints_.size(), sumOp<label>()))
    {
        Info<< "rbfQuaternion: "
            << returnReduce(slidingPoints_.size(), sumOp<label>())
            << " points of symmetry patches slide in their planes" << endl;
    }
}


void Foam::rbfQuaternionMotionSolver::findMirrorPlane()
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    mirrorNormal_ = Zero;
    mirrorOrigin_ = Zero;

    label nPlanes = 0;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (!isA<symmetryPlanePolyPatch>(pp))
        {
            continue;
        }
        // The plane from the processors that have faces of it
        const label nFaces = returnReduce(pp.size(), sumOp<label>());
        if (nFaces == 0)
        {
            continue;
        }
        ++nPlanes;
        vector n
        (
            pp.size() ? refCast<const symmetryPlanePolyPatch>(pp).n() : Zero
        );
        reduce(n, maxMagSqrOp<vector>());
        vector sumX(pp.size() ? sum(pp.localPoints()) : Zero);
        label nX = pp.nPoints();
        reduce(sumX, sumOp<vector>());
        reduce(nX, sumOp<label>());
        mirrorNormal_ = n/mag(n);
        mirrorOrigin_ = sumX/max(nX, label(1));
    }
    if (nPlanes > 1)
    {
        // Mirroring across several planes would need every combination of
        // images: the points of each plane are only kept in it
        mirrorNormal_ = Zero;
        Info<< "rbfQuaternion: " << nPlanes << " symmetryPlane patches: the"
            << " centres are not mirrored (only with one); the points of"
            << " each plane slide in it" << endl;
    }
}


rbfq::RigidMotion Foam::rbfQuaternionMotionSolver::mirrored
(
    const rbfq::RigidMotion& m
) const
{
    // S x = x - 2 n (n . (x - o)): the image motion is S m S.  Its rotation
    // is the reflected rotation: the quaternion's vector part reflected and
    // negated (a reflection reverses the sense of turning)
    const rbfq::Vec3 n(rbfqConvert::toVec3(mirrorNormal_));
    const rbfq::Vec3 o(rbfqConvert::toVec3(mirrorOrigin_));
    auto reflect = [&](const rbfq::Vec3& x)
    {
        return rbfq::Vec3(x - 2*n*n.dot(x - o));
    };
    const rbfq::Vec3 u(m.rotation.vec());
    const rbfq::Vec3 uReflected(u - 2*n*n.dot(u));
    const Eigen::Quaterniond q
    (
        m.rotation.w(), -uReflected.x(), -uReflected.y(), -uReflected.z()
    );
    // T' = S m S (0) - R' 0
    const rbfq::Vec3 t(reflect(m.apply(reflect(rbfq::Vec3::Zero()))));
    return rbfq::RigidMotion(q, t);
}
