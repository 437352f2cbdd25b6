/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MeshMotion

Description
    The whole per-step computation of the core, for one set of points to
    move: the RBF interpolation of the boundary displacements and, for the
    hybrid method, its blend with the closest boundary point's rigid motion
    (METHOD.md sections 1 and 3).

    Methods:
      - rbf:    delta(x) = RBF interpolation of the centres' displacements
      - hybrid: delta(x) = w(d) delta_q(x) + (1 - w(d)) delta_RBF(x), with
                delta_q the rigid motion (quaternion and translation) of the
                closest centre, d the distance to it

    Everything that depends only on the reference geometry is done once, in
    the constructor: the kernel, the factorized RBF system, the closest
    centres and their distances.  Each step (solve) fits the right-hand sides
    and evaluates; nothing of size points x centres is stored.

    For MPI use, the hybrid's Wendland weights need the largest distance over
    ALL processors' points: the caller reduces localMaxDistance() and passes
    the result to setMaxDistance() before the first solve.

Usage
    \verbatim
    rbfq::MeshMotion::Settings s;
    s.method = rbfq::MeshMotion::hybrid;
    s.kernel = "WendlandC2";
    s.kernelParameters.supportRadius = 11;
    s.weight = "Gaussian";
    rbfq::MeshMotion motion(centres, points, s);
    motion.setMaxDistance(motion.localMaxDistance());
    motion.solve(centreDisplacements, centreMotions, displacement, timings);
    \endverbatim

SourceFiles
    MeshMotion.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MeshMotion_H
#define rbfq_MeshMotion_H

#include "rbfqTypes.H"
#include "Kernel.H"
#include "RbfInterpolator.H"
#include "RigidMotion.H"
#include "Weight.H"
#include "HybridBlend.H"

#include <memory>
#include <string>
#include <vector>

namespace rbfq
{

class MeshMotion
{
public:

    //- The interpolation methods
    enum Method
    {
        rbf,        //!< plain RBF interpolation of displacements
        hybrid      //!< RBF blended with the closest point's rigid motion
    };

    //- Names of the methods, as the user writes them
    static std::vector<std::string> methodNames();

    //- Method from its name (InputError "method" if unknown)
    static Method methodFromName(const std::string& name);

    //- Name of a method
    static std::string methodName(Method m);

    //- All settings
    struct Settings
    {
        Method method;
        std::string kernel;
        KernelParameters kernelParameters;
        RbfOptions rbf;
        std::string weight;
        WeightParameters weightParameters;

        Settings();
    };

    //- Wall-clock seconds spent in the parts of one step
    struct Timings
    {
        double fit;
        double evaluate;
        double blend;

        Timings() : fit(0), evaluate(0), blend(0) {}

        double total() const { return fit + evaluate + blend; }
    };

private:

    //- Settings
    Settings settings_;

    //- Reference positions of the points to move
    PointArray points_;

    //- The kernel, shared with the interpolator
    std::shared_ptr<const Kernel> kernel_;

    //- The factorized RBF system
    std::unique_ptr<RbfInterpolator> interpolator_;

    //- Closest centres and weights (hybrid only)
    std::unique_ptr<HybridBlend> blend_;

    //- The weighting function (hybrid only)
    std::unique_ptr<Weight> weight_;

    //- Scratch: RBF displacement at the points
    mutable PointArray rbfDisplacement_;

public:

    //- Set up from reference centres and reference points to move.
    //  Throws InputError for bad settings, NumericalError for a singular
    //  or untrustworthy RBF system.
    MeshMotion
    (
        const PointArray& centres,
        const PointArray& points,
        const Settings& settings
    );

    //- Largest distance from a point to its closest centre, over this
    //  object's points (0 for the rbf method or without points)
    double localMaxDistance() const;

    //- Set the global largest distance and build the weights (hybrid).
    //  For the rbf method it does nothing.
    void setMaxDistance(double maxDistance);

    //- Displacement of the points for the given centre displacements and
    //  centre rigid motions (the latter used by the hybrid only)
    void solve
    (
        const PointArray& centreDisplacements,
        const std::vector<RigidMotion>& centreMotions,
        PointArray& displacement,
        Timings& timings
    );

    //- The settings
    const Settings& settings() const { return settings_; }

    //- The RBF interpolator
    const RbfInterpolator& interpolator() const { return *interpolator_; }

    //- Number of centres
    int nCentres() const { return interpolator_->nCentres(); }

    //- Number of points moved
    int nPoints() const { return static_cast<int>(points_.rows()); }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
