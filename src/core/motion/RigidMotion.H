/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RigidMotion

Description
    A rigid motion x -> Q x Q* + T: a unit quaternion Q (the rotation, about
    the coordinate origin) and a translation T.  One per boundary point:
    the motion that carries the point's reference neighbourhood onto its
    deformed one (see quaternion/boundaryMotions.H).

    The quaternion is kept normalized: the constructor and compose()
    re-normalize it.

Usage
    \verbatim
    rbfq::RigidMotion m(Eigen::Quaterniond(Eigen::AngleAxisd(a, axis)), t);
    rbfq::Vec3 x  = m.apply(x0);          // Q x0 Q* + T
    rbfq::Vec3 dx = m.displacement(x0);   // apply(x0) - x0
    \endverbatim

SourceFiles
    RigidMotion.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RigidMotion_H
#define rbfq_RigidMotion_H

#include "rbfqTypes.H"

#include <Eigen/Geometry>

namespace rbfq
{

class RigidMotion
{
public:

    // Public data (a value type: any unit quaternion and vector are valid)

        //- The rotation, a unit quaternion, about the coordinate origin
        Eigen::Quaterniond rotation;

        //- The translation, applied after the rotation
        Vec3 translation;


    // Constructors

        //- The identity motion
        RigidMotion();

        //- From a rotation (normalized here) and a translation;
        //  a zero quaternion throws NumericalError
        RigidMotion(const Eigen::Quaterniond& q, const Vec3& t);

        //- The identity: Q = [1, 0], T = 0
        static RigidMotion identity();


    // Member Functions

        //- The moved position: Q x Q* + T
        Vec3 apply(const Vec3& x) const;

        //- The displacement of a point at x0: apply(x0) - x0
        Vec3 displacement(const Vec3& x0) const;

        //- This motion after another: x -> this(first(x)), normalized
        RigidMotion compose(const RigidMotion& first) const;

        //- The inverse motion
        RigidMotion inverse() const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
