/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The differences between the ESI OpenFOAM versions the adapter is built
    against (v1912 and later), in one place, behind OPENFOAM version guards
    (the macro wmake defines: OPENFOAM=1912, 2412, ...).  Every function
    here uses public OpenFOAM API only.

    rbfqCompat::movedGeometry
        Face centres and area normals, cell centres and volumes of the mesh
        with other points, by OpenFOAM's own functions (those checkMesh,
        checkMeshMotion and fvMesh use), into fields the caller keeps:
        - v2012 and later: the public static primitiveMeshTools functions;
        - v1912 (no public function takes other points): a view of the
          mesh's faces and cells with the given points, a primitiveMesh
          made with its public constructor from sizes, whose public
          faceCentres(), faceAreas(), cellCentres() and cellVolumes()
          compute them with the same functions, copied into the fields.

    rbfqCompat::pointMeshOf
        The mesh's pointMesh as displacementMotionSolver's own constructor
        takes it: v2412 reads constant/polyMesh/pointMesh/boundary if it is
        there (pointMesh::New(mesh, READ_IF_PRESENT)), v1912 has no such
        file (pointMesh::New(mesh)); the versions between, not compiled
        against here, take v1912's call, which they all have.

    rbfqCompat::broadcastList
        The master's list to every processor: Pstream::broadcast from v2206
        (Pstream::listCombineScatter is deprecated in v2412), the equivalent
        Pstream::listCombineScatter before.

SourceFiles
    rbfqFoamCompat.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef rbfqFoamCompat_H
#define rbfqFoamCompat_H

#include "primitiveMesh.H"
#include "Pstream.H"
#include "pointMesh.H"

#if (OPENFOAM >= 2012)
    #include "primitiveMeshTools.H"
#endif

namespace Foam
{
namespace rbfqCompat
{

#if (OPENFOAM < 2012)

//- A primitiveMesh made of another mesh's faces and cells with other points:
//  only its (public) geometry is used; it stores references and the
//  geometry it computes
class movedPrimitiveMesh
:
    public primitiveMesh
{
    const primitiveMesh& mesh_;
    const pointField& points_;

public:

    movedPrimitiveMesh(const primitiveMesh& mesh, const pointField& points)
    :
        primitiveMesh
        (
            mesh.nPoints(),
            mesh.nInternalFaces(),
            mesh.nFaces(),
            mesh.nCells()
        ),
        mesh_(mesh),
        points_(points)
    {}

    virtual ~movedPrimitiveMesh() = default;

    virtual const pointField& points() const { return points_; }
    virtual const pointField& oldPoints() const { return mesh_.oldPoints(); }
    virtual const faceList& faces() const { return mesh_.faces(); }
    virtual const labelList& faceOwner() const { return mesh_.faceOwner(); }
    virtual const labelList& faceNeighbour() const
    {
        return mesh_.faceNeighbour();
    }
};

#endif


//- Face centres and areas, cell centres and volumes of mesh with points p
inline void movedGeometry
(
    const primitiveMesh& mesh,
    const pointField& p,
    vectorField& fCtrs,
    vectorField& fAreas,
    vectorField& cellCtrs,
    scalarField& cellVols
)
{
    fCtrs.setSize(mesh.nFaces());
    fAreas.setSize(mesh.nFaces());
    cellCtrs.setSize(mesh.nCells());
    cellVols.setSize(mesh.nCells());

#if (OPENFOAM >= 2012)
    primitiveMeshTools::makeFaceCentresAndAreas(mesh, p, fCtrs, fAreas);
    primitiveMeshTools::makeCellCentresAndVols
    (
        mesh, fCtrs, fAreas, cellCtrs, cellVols
    );
#else
    const movedPrimitiveMesh moved(mesh, p);
    fCtrs = moved.faceCentres();
    fAreas = moved.faceAreas();
    cellCtrs = moved.cellCentres();
    cellVols = moved.cellVolumes();
#endif
}


//- The mesh's pointMesh, as displacementMotionSolver constructs it
inline const pointMesh& pointMeshOf(const polyMesh& mesh)
{
#if (OPENFOAM >= 2412)
    return pointMesh::New(mesh, IOobject::READ_IF_PRESENT);
#else
    return pointMesh::New(mesh);
#endif
}


//- The master's list, on every processor (after a gather to the master)
template<class T>
inline void broadcastList(List<T>& values)
{
#if (OPENFOAM >= 2206)
    Pstream::broadcast(values);
#else
    Pstream::listCombineScatter(values);
#endif
}

} // End namespace rbfqCompat
} // End namespace Foam

#endif

// ************************************************************************* //
