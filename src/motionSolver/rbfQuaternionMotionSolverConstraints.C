/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Boundary constraints: the patches this solver refuses (cyclic and other
    coupled patches), the free points of sliding patches (symmetryPlane,
    symmetry, and slip or fixedNormalSlip conditions: their projections,
    rbfq::SlidingProjection, and curved surfaces, from
    rbfQuaternionMotionSolverSliding.C; on a wedge mesh in the meridional
    plane), and the symmetry plane the centres are mirrored across.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "wedgePolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "coupledPolyPatch.H"
#include "processorPolyPatch.H"
#include "PatchTools.H"
#include "syncTools.H"
#include "SlidingProjection.H"
#include "rbfqFoamCompat.H"

#include <map>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::checkConstraintPatches() const
{
    // Patches whose points this solver cannot move consistently
    for (const polyPatch& pp : mesh().boundaryMesh())
    {
        if (isA<coupledPolyPatch>(pp) && !isA<processorPolyPatch>(pp))
        {
            FatalErrorInFunction
                << "rbfQuaternion: patch '" << pp.name() << "' is of coupled"
                << " type " << pp.type() << ": cyclic, cyclicAMI and other"
                << " coupled patches (but processor) are not supported (the"
                << " points of a pair's two sides would get different"
                << " displacements)." << nl
                << "Make the two sides ordinary patches (createPatch, or"
                << " the mesh generator) that are static (fixedValue in "
                << pointDisplacement_.name() << ") or slide (slip in "
                << pointDisplacement_.name() << "), or use another motion"
                << " solver (e.g. displacementLaplacian) for this mesh."
                << nl << exit(FatalError);
        }
    }
}


void Foam::rbfQuaternionMotionSolver::findSlidingPoints
(
    const boolList& onBoundary
)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // A point that any processor holds on a moving or static patch follows
    // that patch
    boolList held(onBoundary);
    syncTools::syncPointList(mesh(), held, orEqOp<bool>(), false);

    // Free points on sliding patches (symmetryPlane, symmetry, and those
    // with slip or fixedNormalSlip conditions, Sliding.C): the normals of
    // the planes they must stay in, the curved surfaces they stay on
    std::map<label, std::vector<rbfq::Vec3>> normals;
    std::map<label, std::vector<label>> surfaces;
    slidingSurfaces_.clear();
    // (the patches every processor has: processor patches differ)
    labelList patchCount(pbm.nNonProcessor(), 0);
    labelList patchSurface(pbm.size(), -1);
    const auto masters = syncTools::getMasterPoints(mesh());
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if
        (
            !isA<symmetryPlanePolyPatch>(pp) && !isA<symmetryPolyPatch>(pp)
         && !slipPatchIDs_.found(patchi)
        )
        {
            continue;
        }
        // Parallel-consistent normals of the reference patch, zero off it
        const tmp<vectorField> tn(slidingNormals(patchi, patchSurface[patchi]));
        forAll(tn(), pointi)
        {
            if (held[pointi] || magSqr(tn()[pointi]) == 0)
            {
                continue;
            }
            normals[pointi].push_back(rbfqConvert::toVec3(tn()[pointi]));
            if (patchSurface[patchi] >= 0)
            {
                surfaces[pointi].push_back(patchSurface[patchi]);
            }
            if (masters.test(pointi))
            {
                ++patchCount[patchi];
            }
        }
    }

    slidingPoints_.setSize(label(normals.size()));
    slidingProjections_.setSize(label(normals.size()));
    slidingPointSurfaces_.setSize(label(normals.size()));
    label k = 0;
    label nMultiple = 0;
    for (const auto& pn : normals)
    {
        slidingProjections_[k] = rbfqConvert::toTensor
        (
            rbfq::SlidingProjection::fromNormals(pn.second)
        );
        slidingPoints_[k] = pn.first;
        const auto s = surfaces.find(pn.first);
        labelList& on = slidingPointSurfaces_[k];
        on.clear();
        if (s != surfaces.end())
        {
            for (const label si : s->second)
            {
                on.append(si);
            }
        }
        if (pn.second.size() > 1 && masters.test(pn.first))
        {
            ++nMultiple;
        }
        ++k;
    }

    Pstream::listCombineGather(patchCount, plusEqOp<label>());
    rbfqCompat::broadcastList(patchCount);
    logSliding
    (
        patchCount, patchSurface, returnReduce(nMultiple, sumOp<label>())
    );
}


void Foam::rbfQuaternionMotionSolver::findMirrorPlane()
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();
    vector normal(Zero);
    point origin(Zero);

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
        normal = n/mag(n);
        origin = sumX/max(nX, label(1));
    }
    if (nPlanes > 1)
    {
        // Mirroring across several planes would need every combination of
        // images: the points of each plane are only kept in it
        normal = Zero;
        Info<< "rbfQuaternion: " << nPlanes << " symmetryPlane patches: the"
            << " centres are not mirrored (only with one); the points of"
            << " each plane slide in it" << endl;
    }
    rbfq::Vec3 n3(rbfqConvert::toVec3(normal));
    rbfq::Vec3 o3(rbfqConvert::toVec3(origin));
    if (wedge_.active() && mag(normal) > 0)
    {
        // A wedge mesh is mirrored in its slab: the plane's meridional
        // section (a plane of a wedge mesh that is not a wedge contains
        // the angle's direction, e.g. perpendicular to the axis)
        n3 = wedge_.meridional(o3, n3).normalized();
        o3 = wedge_.toSlab(o3);
        o3[2] = 0;
    }
    mirror_ = rbfq::MirrorPlane(n3, o3);
}

// ************************************************************************* //
