/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::RbfMethod

Description
    Method rbf: every point moves by the RBF interpolation of the centres'
    displacements (doc/method.md),

        delta(x) = sum_j w_j phi(|x - c_j|)  [+ a + B x].

SourceFiles
    RbfMethod.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_RbfMethod_H
#define rbfq_RbfMethod_H

#include "MotionMethod.H"

namespace rbfq
{

class RbfMethod
:
    public MotionMethod
{
public:

    //- Set up: factorize the RBF system
    explicit RbfMethod(const MethodContext& context);

    virtual std::string type() const;

    virtual bool usesCentreMotions() const { return false; }

    virtual void solve
    (
        const PointArray& centreDisplacements,
        const std::vector<RigidMotion>& centreMotions,
        PointArray& displacement,
        MotionTimings& timings
    );
};

} // End namespace rbfq

#endif

// ************************************************************************* //
