/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Conversions between OpenFOAM's types and the rbfQuaternion core's:
    pointField <-> rbfq::PointArray (same layout: contiguous x y z), vector
    <-> rbfq::Vec3, tensor <-> Eigen::Matrix3d (row by row), faceList ->
    rbfq::BoundarySurface::FaceList.

\*---------------------------------------------------------------------------*/

#ifndef rbfqFoamConvert_H
#define rbfqFoamConvert_H

#include "pointField.H"
#include "faceList.H"
#include "tensor.H"

#include "rbfqTypes.H"
#include "BoundarySurface.H"

namespace Foam
{
namespace rbfqConvert
{

//- A copy of a pointField as an N x 3 array
inline rbfq::PointArray toArray(const UList<point>& pts)
{
    if (pts.empty())
    {
        return rbfq::PointArray(0, 3);
    }
    return rbfq::ConstPointMap(pts.cdata()->cdata(), pts.size(), 3);
}

//- A copy of an N x 3 array as a pointField
inline tmp<pointField> toField(const rbfq::PointArray& a)
{
    tmp<pointField> tpts(new pointField(label(a.rows())));
    if (a.rows())
    {
        rbfq::PointMap(tpts.ref().data()->data(), a.rows(), 3) = a;
    }
    return tpts;
}

//- OpenFOAM vector -> core vector
inline rbfq::Vec3 toVec3(const vector& v)
{
    return rbfq::Vec3(v.x(), v.y(), v.z());
}

//- Core vector -> OpenFOAM vector
inline vector toVector(const rbfq::Vec3& v)
{
    return vector(v[0], v[1], v[2]);
}

//- OpenFOAM tensor -> core matrix (T[3 r + c] = M(r, c))
inline Eigen::Matrix3d toMatrix3(const tensor& T)
{
    Eigen::Matrix3d M;
    for (direction k = 0; k < tensor::nComponents; ++k)
    {
        M(k/3, k%3) = T[k];
    }
    return M;
}

//- Core matrix -> OpenFOAM tensor
inline tensor toTensor(const Eigen::Matrix3d& M)
{
    tensor T;
    for (direction k = 0; k < tensor::nComponents; ++k)
    {
        T[k] = M(k/3, k%3);
    }
    return T;
}

//- OpenFOAM faces -> core faces (same point numbering)
inline rbfq::BoundarySurface::FaceList toFaces(const UList<face>& faces)
{
    rbfq::BoundarySurface::FaceList out(faces.size());
    forAll(faces, facei)
    {
        out[facei].assign(faces[facei].begin(), faces[facei].end());
    }
    return out;
}

} // End namespace rbfqConvert
} // End namespace Foam

#endif

// ************************************************************************* //
