/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Axisymmetric (wedge) meshes: the wedge pair and its axis
    (rbfq::WedgeFrame), the reference points mapped to the one-cell-thick
    slab (a, r, R phi) that the 2D path moves, the moving patches'
    displacements taken into the slab (after checking that they keep the
    wedge planes) and the slab displacements put back on each point's own
    wedge plane.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "syncTools.H"
#include "rbfqFoamConvert.H"
#include "rbfqFoamMessages.H"
#include "wedgePolyPatch.H"
#include "transformField.H"
#include "SubField.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- v for a message: components below tol (round-off) shown as 0
Foam::vector tidy(const Foam::vector& v, const Foam::scalar tol)
{
    Foam::vector t(v);
    for (Foam::direction d = 0; d < Foam::vector::nComponents; ++d)
    {
        if (Foam::mag(t[d]) < tol)
        {
            t[d] = 0;
        }
    }
    return t;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::rbfQuaternionMotionSolver::findWedge()
{
    wedge_ = rbfq::WedgeFrame();
    slabPoints0_.clear();

    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    DynamicList<label> wedges;
    forAll(pbm, patchi)
    {
        if
        (
            isA<wedgePolyPatch>(pbm[patchi])
         && returnReduce(pbm[patchi].size(), sumOp<label>())
        )
        {
            wedges.append(patchi);
        }
    }
    if (wedges.empty())
    {
        return false;
    }
    if (wedges.size() != 2)
    {
        FatalErrorInFunction
            << "rbfQuaternion: the mesh has " << wedges.size()
            << " wedge patches with faces (";
        for (const label patchi : wedges)
        {
            FatalError<< ' ' << pbm[patchi].name();
        }
        FatalError
            << " ): an axisymmetric mesh needs exactly one pair (its front"
            << " and back)." << nl
            << "Make the wedges one pair of patches (e.g. with"
            << " createPatch), one on each side." << nl << exit(FatalError);
    }
    if (shapeRepair_.active)
    {
        FatalIOErrorInFunction(coeffDict())
            << "rbfQuaternion: 'shapeRepair' is not supported on an"
            << " axisymmetric (wedge) mesh (patches '"
            << pbm[wedges[0]].name() << "' and '" << pbm[wedges[1]].name()
            << "')." << nl << "Remove 'shapeRepair'." << nl
            << exit(FatalIOError);
    }

    // Each plane: its (parallel-consistent) normal and offset
    const wedgePolyPatch& w0 = refCast<const wedgePolyPatch>(pbm[wedges[0]]);
    const wedgePolyPatch& w1 = refCast<const wedgePolyPatch>(pbm[wedges[1]]);
    scalarList offset(2, Zero);
    forAll(wedges, i)
    {
        const wedgePolyPatch& w = (i == 0 ? w0 : w1);
        offset[i] =
            returnReduce(sum(w.n() & w.faceCentres()), sumOp<scalar>())
           /returnReduce(scalar(w.size()), sumOp<scalar>());
    }

    boundBox bb(points0(), false);
    bb.reduce();
    const scalar L = max(bb.mag(), VSMALL);
    // A point inside the wedge, off the axis: the mesh's cell centre mean
    const point inside
    (
        returnReduce(sum(mesh().cellCentres()), sumOp<vector>())
       /returnReduce(scalar(mesh().nCells()), sumOp<scalar>())
    );

    rbfq::WedgeFrame frame;
    try
    {
        // The angle scale: the domain's extent, so that the slab is about
        // as thick as the wedge is at that radius.  The axis tolerance:
        // meshes' wedge planes are often planar to 1e-8 only (vertices
        // written with 9 digits: OpenFOAM's movingCone), which puts the
        // axis found from them 1e-10 of the domain off the mesh's axis
        // points; a point 1e-6 of the domain from the axis is on it
        frame = rbfq::WedgeFrame
        (
            rbfqConvert::toVec3(w0.n()), offset[0],
            rbfqConvert::toVec3(w1.n()), offset[1],
            rbfqConvert::toVec3(inside), L, 1e-6*L
        );
    }
    catch (const rbfq::InputError& err)
    {
        FatalErrorInFunction
            << "rbfQuaternion: wedge patches '" << w0.name() << "' and '"
            << w1.name() << "': " << err.what() << nl << exit(FatalError);
    }

    // The planes' axis must be the axis OpenFOAM gives each wedge
    const vector e(rbfqConvert::toVector(frame.axis()));
    for (const wedgePolyPatch* w : {&w0, &w1})
    {
        if (mag(e ^ w->axis()) > 1e-6)
        {
            FatalErrorInFunction
                << "rbfQuaternion: wedge patch '" << w->name() << "' has the"
                << " axis " << w->axis() << ", but the two wedge planes ('"
                << w0.name() << "', '" << w1.name() << "') meet along " << e
                << ": the wedges are not one consistent pair." << nl
                << "Check the mesh: the wedge planes must meet on the axis."
                << nl << exit(FatalError);
        }
    }
    wedge_ = frame;
    wedgeScale_ = L;

    slabPoints0_.setSize(points0().size());
    forAll(points0(), pointi)
    {
        slabPoints0_[pointi] = rbfqConvert::toVector
        (
            wedge_.toSlab(rbfqConvert::toVec3(points0()[pointi]))
        );
    }

    // (each point counted once, by the processor that is its master)
    const auto masters = syncTools::getMasterPoints(mesh());
    label nAxis = 0;
    forAll(points0(), pointi)
    {
        nAxis +=
            masters.test(pointi)
         && wedge_.onAxis(rbfqConvert::toVec3(points0()[pointi]));
    }
    Info<< "rbfQuaternion: axisymmetric (wedge) mesh: patches '"
        << w0.name() << "' and '" << w1.name() << "', axis "
        << tidy(rbfqConvert::toVector(wedge_.axis()), 1e-9) << " through "
        << tidy(rbfqConvert::toVector(wedge_.origin()), 1e-9*L) << ", "
        << returnReduce(nAxis, sumOp<label>()) << " points on the axis;"
        << " moved in the meridional plane" << endl;
    return true;
}


const Foam::pointField& Foam::rbfQuaternionMotionSolver::refPoints0() const
{
    return wedge_.active() ? slabPoints0_ : points0();
}


void Foam::rbfQuaternionMotionSolver::checkWedgeMotion(const label m) const
{
    // The motion must map the axis onto itself, its direction kept: the
    // images of two points on it and of one off it (for the angle turned)
    const scalar L = wedgeScale_;
    const vector o(rbfqConvert::toVector(wedge_.origin()));
    const vector e(rbfqConvert::toVector(wedge_.axis()));
    const vector oShown(tidy(o, 1e-9*L)), eShown(tidy(e, 1e-9));
    pointField ends(3, o);
    ends[1] += L*e;
    ends[2] += L*rbfqConvert::toVector(wedge_.e1());
    const pointField images
    (
        transformPoints(patchMotions_[m].transformation(), ends)
    );
    const scalar departure = wedge_.axisDeparture
    (
        rbfqConvert::toVec3(images[0]), rbfqConvert::toVec3(images[1]), L
    );
    // Allowed: 1e-6 of the axis's own motion (wedge planes are often
    // planar to 1e-8 only, and so is the axis found from them) and a
    // rotation about a line within the axis tolerance of the axis (meshes
    // written with few digits put the planes' meeting line 1e-7 of the
    // domain off the axis the user gives); any other tilt or offset is
    // found at the first step however small the step
    const scalar moved = max(mag(images[0] - ends[0]), mag(images[1] - ends[1]));
    const scalar turned = max
    (
        mag(images[1] - images[0] - (ends[1] - ends[0])),
        mag(images[2] - images[0] - (ends[2] - ends[0]))
    )/L;
    if (departure > 1e-6*moved + wedge_.axisTolerance()*turned + 1e-9*L)
    {
        FatalIOErrorInFunction(coeffDict())
            << "rbfQuaternion: at time " << mesh().time().timeName()
            << " the solidBodyMotionFunction of moving patch '"
            << mesh().boundaryMesh()[movingPatchIDs_[m]].name()
            << "' in 'movingPatches' moves the wedge's axis (" << eShown
            << " through " << oShown << ") by " << departure << ": it would"
            << " take the patch off the wedge planes." << nl
            << "On an axisymmetric (wedge) mesh a moving patch may translate"
            << " along the axis and rotate about it (e.g. linearMotion"
            << " along " << eShown << "), or deform in the meridional plane"
            << " (pointDisplacement)." << nl << exit(FatalIOError);
    }
}


Foam::vectorField Foam::rbfQuaternionMotionSolver::wedgeSlabDisplacement
(
    const label m,
    const vectorField& localDisp
) const
{
    const polyPatch& pp = mesh().boundaryMesh()[movingPatchIDs_[m]];
    const labelList& meshPoints = pp.meshPoints();

    // A dictionary motion is checked whole; a condition's values point by
    // point: none may leave its point's wedge plane (or the axis)
    scalar worst = 0;
    label worstPoint = -1;
    if (patchMotions_.set(m))
    {
        checkWedgeMotion(m);
    }
    else
    {
        forAll(meshPoints, i)
        {
            const point& x0 = points0()[meshPoints[i]];
            const scalar off = wedge_.offWedge
            (
                rbfqConvert::toVec3(x0), rbfqConvert::toVec3(x0 + localDisp[i])
            );
            if (off > worst)
            {
                worst = off;
                worstPoint = i;
            }
        }
    }
    const scalar maxDisp = returnReduce
    (
        localDisp.size() ? max(mag(localDisp)) : scalar(0), maxOp<scalar>()
    );
    const scalar L = wedgeScale_;
    const scalar tol = 1e-6*maxDisp + 1e-12*L;
    if (returnReduce(worst, maxOp<scalar>()) > tol)
    {
        // The worst point, on the processor that has it
        vector where(worst == returnReduce(worst, maxOp<scalar>()) && worstPoint >= 0
            ? points0()[meshPoints[worstPoint]] : vector::max);
        reduce(where, minOp<vector>());
        FatalIOErrorInFunction(coeffDict())
            << "rbfQuaternion: at time " << mesh().time().timeName()
            << " the condition of moving patch '" << pp.name()
            << "' in " << pointDisplacement_.name() << " moves points off"
            << " their wedge planes (or off the axis): by up to "
            << returnReduce(worst, maxOp<scalar>()) << " (the point at "
            << where << ")." << nl
            << "On an axisymmetric (wedge) mesh a moving patch may move in"
            << " the meridional plane only: along the axis "
            << tidy(rbfqConvert::toVector(wedge_.axis()), 1e-9)
            << " and radially."
            << nl << exit(FatalIOError);
    }

    vectorField slab(localDisp.size());
    forAll(meshPoints, i)
    {
        slab[i] = rbfqConvert::toVector
        (
            wedge_.slabDisplacement
            (
                rbfqConvert::toVec3(points0()[meshPoints[i]]),
                rbfqConvert::toVec3(localDisp[i])
            )
        );
    }
    return slab;
}


void Foam::rbfQuaternionMotionSolver::wedgeToPhysical
(
    const labelUList& pointIDs,
    vectorField& disp
) const
{
    for (const label pointi : pointIDs)
    {
        disp[pointi] = rbfqConvert::toVector
        (
            wedge_.physicalDisplacement
            (
                rbfqConvert::toVec3(points0()[pointi]),
                rbfqConvert::toVec3(disp[pointi])
            )
        );
    }
}


void Foam::rbfQuaternionMotionSolver::wedgeBoundaryDisplacement
(
    const label m,
    vectorField& localDisp
) const
{
    const labelList& meshPoints =
        mesh().boundaryMesh()[movingPatchIDs_[m]].meshPoints();
    forAll(meshPoints, i)
    {
        const rbfq::Vec3 x0(rbfqConvert::toVec3(points0()[meshPoints[i]]));
        localDisp[i] = rbfqConvert::toVector
        (
            wedge_.physicalDisplacement
            (
                x0,
                wedge_.slabDisplacement(x0, rbfqConvert::toVec3(localDisp[i]))
            )
        );
    }
}

// ************************************************************************* //
