/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MeshMotion

Description
    The whole per-step computation of the core, for one set of points to
    move: the selected motion method (methods/: rbf, hybrid,
    rigidMotionRbf, or one a user library registers), set up once from the
    reference centres and points, then solved every step.

    Everything that depends only on the reference geometry is done once, in
    the constructor: the kernel, the factorized RBF system, the closest
    centres and their distances (hybrid).  Each step (solve) fits the
    right-hand sides and evaluates; nothing of size points x centres is
    stored.

    For MPI use, the hybrid's Wendland weights need the largest distance over
    ALL processors' points: the caller reduces localMaxDistance() and passes
    the result to setMaxDistance() before the first solve.  A method's state
    (state(), setState()) is the same on every processor.

Usage
    \verbatim
    rbfq::MeshMotion::Settings s;
    s.method = "rigidMotionRbf";
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 11;
    s.rbf.polynomial = true;
    rbfq::MeshMotion motion(centres, points, s);
    motion.setMaxDistance(motion.localMaxDistance());
    motion.solve(centreDisplacements, centreMotions, displacement, timings);
    \endverbatim

SourceFiles
    MeshMotion.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshMotion_H
#define rbfq_MeshMotion_H

#include "MotionMethod.H"

#include <memory>
#include <string>
#include <vector>

namespace rbfq
{

class MeshMotion
{
public:

    //- All settings
    typedef MotionSettings Settings;

    //- Wall-clock seconds spent in the parts of one step
    typedef MotionTimings Timings;

    //- Names of the methods, as the user writes them
    static std::vector<std::string> methodNames();


private:

    //- The method
    std::unique_ptr<MotionMethod> method_;


public:

    //- Set up from reference centres and reference points to move.
    //  centreBodies: the body of each centre (hybrid gapAware,
    //  rigidMotionRbf's rotation taper), or empty; keywords: where the
    //  settings came from, for a method's own keywords (or null).
    //  Throws InputError for bad settings, NumericalError for a singular
    //  or untrustworthy RBF system.
    MeshMotion
    (
        const PointArray& centres,
        const PointArray& points,
        const Settings& settings,
        const std::vector<int>& centreBodies = std::vector<int>(),
        const KeywordSource* keywords = nullptr
    );

    //- Largest distance from a point to its closest centre, over this
    //  object's points (0 unless the method uses it)
    double localMaxDistance() const { return method_->localMaxDistance(); }

    //- Set the global largest distance (hybrid's weights)
    void setMaxDistance(double maxDistance)
    {
        method_->setMaxDistance(maxDistance);
    }

    //- Displacement of the points for the given centre displacements and
    //  centre rigid motions (used by the methods that need them)
    void solve
    (
        const PointArray& centreDisplacements,
        const std::vector<RigidMotion>& centreMotions,
        PointArray& displacement,
        Timings& timings
    )
    {
        method_->solve(centreDisplacements, centreMotions, displacement, timings);
    }

    //- The method
    const MotionMethod& method() const { return *method_; }

    //- The method's state, carried from step to step (may be empty)
    std::vector<double> state() const { return method_->state(); }

    //- Restore a state()
    void setState(const std::vector<double>& s) { method_->setState(s); }

    //- The settings (as the method uses them)
    const Settings& settings() const { return method_->settings(); }

    //- The RBF interpolation of the centres' values (reduced or not)
    const ReducedInterpolator& interpolation() const
    {
        return method_->interpolation();
    }

    //- The centres chosen by the reduction (all without it)
    const std::vector<int>& selection() const { return method_->selection(); }

    //- Restore a selection()
    void setSelection(const std::vector<int>& idx)
    {
        method_->setSelection(idx);
    }

    //- Number of centres
    int nCentres() const { return method_->nCentres(); }

    //- Number of points moved
    int nPoints() const { return method_->nPoints(); }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
