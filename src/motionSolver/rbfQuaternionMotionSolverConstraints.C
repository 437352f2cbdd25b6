/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Boundary constraints: the patches this solver refuses (cyclic and
    other coupled patches), the free points of symmetryPlane and symmetry
    patches that slide in their planes (their projections:
    rbfq::SlidingProjection), and the
    symmetry plane the centres are mirrored across.  Further constraints
    on the boundary (wedges, slip patches) belong here.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "rbfqFoamConvert.H"
#include "wedgePolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "coupledPolyPatch.H"
#include "processorPolyPatch.H"
#include "PatchTools.H"
#include "SlidingProjection.H"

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
                << " type " << pp.type() << ": cyclic and other coupled"
                << " patches are not supported (the points of their two"
                << " sides would move differently)." << nl
                << "Make its points a static patch, or use another motion"
                << " solver for this mesh." << nl << exit(FatalError);
        }
    }
}


void Foam::rbfQuaternionMotionSolver::findSlidingPoints
(
    const boolList& onBoundary
)
{
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // Free points on symmetry patches: the normals of the planes they must
    // stay in
    std::map<label, std::vector<rbfq::Vec3>> normals;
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
                // A wedge mesh slides in the slab: the meridional normal
                const vector n
                (
                    wedge_.active()
                  ? rbfqConvert::toVector
                    (
                        wedge_.meridional
                        (
                            rbfqConvert::toVec3(points0()[mp[i]]),
                            rbfqConvert::toVec3(tn()[i])
                        )
                    )
                  : tn()[i]
                );
                normals[mp[i]].push_back
                (
                    rbfqConvert::toVec3(n/max(mag(n), VSMALL))
                );
            }
        }
    }

    // The projections on the directions they may move in (the core's)
    slidingPoints_.setSize(label(normals.size()));
    slidingProjections_.setSize(label(normals.size()));
    label k = 0;
    for (const auto& pn : normals)
    {
        slidingPoints_[k] = pn.first;
        slidingProjections_[k] = rbfqConvert::toTensor
        (
            rbfq::SlidingProjection::fromNormals(pn.second)
        );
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
