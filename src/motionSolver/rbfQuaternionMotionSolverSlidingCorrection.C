/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Each step, the sliding points slide (their normal motion out, back on
    curved patches), and the normal motion taken out of the points of slip
    and fixedNormalSlip patches is carried into the domain by an RBF
    interpolation of its own: the motion's kernel, no polynomial, zero at
    the moving and static centres and the correction at every sliding
    point (of all processors, merged and sorted: the same system
    everywhere), factorized once at set-up.  The cells next to a slip wall
    then share its normal motion as they do next to a fixed wall.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "syncTools.H"
#include "Kernel.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::setUpSlidingCorrection()
{
    // The normal motion taken out at the sliding points is carried into
    // the domain by an RBF interpolation of its own (the motion's kernel,
    // no polynomial): zero at the moving and static centres, the sliding
    // points' corrections at them, so that the cells next to a sliding
    // wall share the normal motion as they do next to a fixed one
    slidingCorrection_.reset();
    slidingRow_.setSize(slidingPoints_.size());
    slidingRow_ = -1;

    // The sliding points of slip and fixedNormalSlip patches (on any
    // processor): those of symmetry patches keep their plain projection
    // (with one symmetryPlane the mirrored centres make the interpolated
    // motion slide already)
    boolList onSlip(mesh().nPoints(), false);
    for (const label patchi : slipPatchIDs_)
    {
        UIndirectList<bool>(onSlip, mesh().boundaryMesh()[patchi].meshPoints())
            = true;
    }
    syncTools::syncPointList(mesh(), onSlip, orEqOp<bool>(), false);
    DynamicList<label> corrected;
    forAll(slidingPoints_, k)
    {
        if (onSlip[slidingPoints_[k]])
        {
            corrected.append(k);
        }
    }
    if (!returnReduce(corrected.size(), sumOp<label>()))
    {
        return;
    }

    // Every processor's sliding points (reference, in the plane in 2D),
    // sorted and merged: the same system on every processor
    List<pointField> procPos(Pstream::nProcs());
    pointField& mine = procPos[Pstream::myProcNo()];
    mine.setSize(corrected.size());
    forAll(corrected, j)
    {
        mine[j] = project(refPoints0()[slidingPoints_[corrected[j]]]);
    }
    Pstream::gatherList(procPos);
    Pstream::scatterList(procPos);
    // (merged within the set-up's tolerance: the front and back points
    // of a 2D column, a point on two processors)
    std::vector<rbfq::PointArray> pieces;
    for (const pointField& pf : procPos)
    {
        pieces.push_back(rbfqConvert::toArray(pf));
    }
    std::vector<std::vector<int>> map;
    const rbfq::BoundarySurface merged
    (
        rbfq::BoundarySurface::merged
        (
            pieces,
            std::vector<rbfq::BoundarySurface::FaceList>(pieces.size()),
            mergeTolerance(),
            map
        )
    );
    const rbfq::PointArray& all = merged.points();
    forAll(corrected, j)
    {
        slidingRow_[corrected[j]] = map[Pstream::myProcNo()][j];
    }

    const rbfq::PointArray& cp = centres_->positions();
    nSlidingCentres_ = label(cp.rows());
    rbfq::PointArray c(cp.rows() + all.rows(), 3);
    c.topRows(cp.rows()) = cp;
    c.bottomRows(all.rows()) = all;
    rbfq::PointArray e(freePoints_.size(), 3);
    forAll(freePoints_, i)
    {
        e.row(i) = rbfqConvert::toVec3(project(refPoints0()[freePoints_[i]]))
            .transpose();
    }

    // A dense system of that size would not fit: the points slide, the
    // cells next to them take the normal motion (as without correction)
    const rbfq::MeshMotion::Settings& settings = motion_->settings();
    const label nMax = 10000;
    if (c.rows() > nMax)
    {
        const std::unique_ptr<rbfq::Kernel> k
        (
            rbfq::Kernel::New(settings.kernel, settings.kernelParameters)
        );
        // (in the interpolation's own, scaled distances: distanceScaling)
        const rbfq::PointArray sc(settings.rbf.scaled(c));
        const double diagonal =
            (sc.colwise().maxCoeff() - sc.colwise().minCoeff()).norm();
        if (!rbfq::RbfInterpolator::smallSupport(*k, int(c.rows()), diagonal))
        {
            WarningInFunction
                << "rbfQuaternion: " << label(all.rows()) << " sliding points"
                << " and " << nSlidingCentres_ << " centres are more than "
                << nMax << " for the dense correction of their normal"
                << " motion: the points slide, but the cells next to them"
                << " are not corrected (a compact kernel with a smaller"
                << " supportRadius makes the system sparse)." << endl;
            return;
        }
    }
    rbfq::RbfOptions options(settings.rbf);
    try
    {
        std::shared_ptr<const rbfq::Kernel> kernel
        (
            rbfq::Kernel::New(settings.kernel, settings.kernelParameters)
        );
        // No polynomial, so that the correction falls off away from the
        // walls, but for the kernels whose system needs one
        // (multiquadric, thinPlateSpline)
        options.polynomial = kernel->conditionallyPositiveDefinite();
        slidingCorrection_.reset
        (
            new rbfq::RbfInterpolator(c, kernel, options)
        );
        slidingCorrection_->setEvaluationPoints(e);
    }
    catch (const rbfq::Error& err)
    {
        FatalErrorInFunction
            << "rbfQuaternion: the correction of the sliding points' normal"
            << " motion (" << label(all.rows()) << " sliding points and "
            << nSlidingCentres_ << " centres) cannot be set up:" << nl
            << err.what() << nl << "The mesh has not been moved." << nl
            << exit(FatalError);
    }
}


void Foam::rbfQuaternionMotionSolver::slidePoints(vectorField& disp)
{
    // The interpolated motion of the sliding points: its normal part out,
    // back on the curved surfaces
    vectorField before(slidingPoints_.size());
    forAll(slidingPoints_, k)
    {
        vector& v = disp[slidingPoints_[k]];
        before[k] = v;
        v = slidingProjections_[k] & v;
    }
    slideOnSurfaces(disp);
    if (!slidingCorrection_)
    {
        return;
    }

    // The corrections, gathered over the processors into the sorted rows
    List<vectorField> procCorr(Pstream::nProcs());
    List<labelList> procRow(Pstream::nProcs());
    vectorField slid(slidingPoints_.size());
    vectorField& corr = procCorr[Pstream::myProcNo()];
    DynamicList<label> rows;
    forAll(slidingPoints_, k)
    {
        slid[k] = disp[slidingPoints_[k]];
        if (slidingRow_[k] >= 0)
        {
            corr.append(slid[k] - before[k]);
            rows.append(slidingRow_[k]);
        }
    }
    procRow[Pstream::myProcNo()] = rows;
    Pstream::gatherList(procCorr);
    Pstream::scatterList(procCorr);
    Pstream::gatherList(procRow);
    Pstream::scatterList(procRow);
    const label nC = nSlidingCentres_;
    rbfq::PointArray values
    (
        slidingCorrection_->nCentres(), 3
    );
    values.setZero();
    boolList set(values.rows(), false);
    forAll(procCorr, proci)
    {
        forAll(procCorr[proci], k)
        {
            const label row = nC + procRow[proci][k];
            if (!set[row])
            {
                set[row] = true;
                values.row(row) = rbfqConvert::toVec3(procCorr[proci][k])
                    .transpose();
            }
        }
    }

    rbfq::PointArray out;
    try
    {
        slidingCorrection_->fit(values);
        slidingCorrection_->evaluateAtPoints(out);
    }
    catch (const rbfq::Error& err)
    {
        FatalErrorInFunction
            << "rbfQuaternion: at time " << mesh().time().timeName()
            << ", the correction of the sliding points' normal motion: "
            << err.what() << nl << "The mesh has not been moved." << nl
            << exit(FatalError);
    }
    forAll(freePoints_, i)
    {
        vector c(out(i, 0), out(i, 1), out(i, 2));
        if (emptyDir_ >= 0)
        {
            c[emptyDir_] = 0;
        }
        disp[freePoints_[i]] += c;
    }
    // The sliding points exactly where they slid to
    forAll(slidingPoints_, k)
    {
        disp[slidingPoints_[k]] = slid[k];
    }
}

// ************************************************************************* //
