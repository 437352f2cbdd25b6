/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::MotionMethod

Description
    Base of the motion methods: how the interior points follow the motion
    of the boundary centres.  A method is set up once from the reference
    centres and the reference points to move (its RBF system is factorized
    there) and then, every step, turns the centres' displacements and rigid
    motions into the points' displacements.

    The methods are a family like the kernels and the weights: each model
    in its own folder, registered by name in MethodRegistry with
    RBFQ_ADD_METHOD; the registry is the one list of names (the OpenFOAM
    layer's error for an unknown `method` lists it).  The library's:

      - rbf:            RBF interpolation of the displacements;
      - hybrid:         RBF blended with the closest boundary point's rigid
                        motion (the thesis's method, repaired where the
                        closest point switches between bodies);
      - rigidMotionRbf: RBF interpolation of the rigid motions themselves
                        (screw motions), applied at every point.

    A method owns its keywords: its class declares them with a static
    keywords() (their names, the function that reads and checks them, its
    default for the polynomial), which RBFQ_ADD_METHOD registers with the
    method.  The OpenFOAM layer reads the general keywords (kernel, solver,
    reduction, ...), then has the selected method read its own through a
    KeywordSource (readKeywords()); its check of unknown keywords accepts
    those every registered method declares (allKeywordNames()).  hybrid
    reads weight, weightShapeParameter and hybridBlend, rigidMotionRbf
    rotationTaper.

    A method may carry a state from step to step (rigidMotionRbf: the branch
    of each centre's rotation, for rotations beyond 180 degrees); state()
    and setState() let the caller write it with the time and read it back
    on a restart.

SourceFiles
    MotionMethod.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_MotionMethod_H
#define rbfq_MotionMethod_H

#include "rbfqTypes.H"
#include "Registry.H"
#include "Kernel.H"
#include "ReducedInterpolator.H"
#include "RigidMotion.H"
#include "Weight.H"
#include "KeywordSource.H"

#include <memory>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * Macros  * * * * * * * * * * * * * * * * //

#ifndef RBFQ_CONCAT
#define RBFQ_CONCAT_(a, b) a##b
#define RBFQ_CONCAT(a, b) RBFQ_CONCAT_(a, b)
#endif

//- Register the method class Type under Name in
//  rbfq::MotionMethod::MethodRegistry, with the keywords Type::keywords()
//  declares (at namespace scope in its .C, no semicolon after it)
#define RBFQ_ADD_METHOD(Type, Name)                                           \
    namespace                                                                 \
    {                                                                         \
        const ::rbfq::MotionMethod::MethodRegistry::Registration              \
        RBFQ_CONCAT(addToMethods, __LINE__)                                   \
        (                                                                     \
            Name,                                                             \
            &::rbfq::MotionMethod::make<Type>                                 \
        );                                                                    \
        const ::rbfq::MotionMethod::KeywordRegistration                       \
        RBFQ_CONCAT(addMethodKeywords, __LINE__)                              \
        (                                                                     \
            Name,                                                             \
            Type::keywords()                                                  \
        );                                                                    \
    }


namespace rbfq
{

//- All settings of a mesh motion
struct MotionSettings
{
    //- The method's name (MotionMethod::MethodRegistry)
    std::string method;

    //- The RBF kernel and its parameter
    std::string kernel;
    KernelParameters kernelParameters;

    //- Polynomial, solver, regularization, conditioning
    RbfOptions rbf;

    //- Data reduction (off by default here; the OpenFOAM layer's default
    //  depends on the case)
    ReductionOptions reduction;

    //- The built-in methods' own settings, read by the methods themselves
    //  (MotionMethod::readKeywords)

    //- Hybrid: the weighting function and its parameters
    std::string weight;
    WeightParameters weightParameters;

    //- Hybrid: gapAware (the weight also falls to 0 where the closest
    //  point switches to another body) or thesis (w(d) alone)
    std::string hybridBlend;

    //- rigidMotionRbf: taper length of the rotations near a body that
    //  turns differently (RotationTaper); 0: no taper
    double rotationTaper;

    //- rigidMotionRbf: where bodies turn differently, the rotations fade
    //  into the rbf method's displacements between this distance from the
    //  moving patches and three times it; hybrid: where a body bends, its
    //  blend with the closest point's rigid motion ends there (0: nowhere;
    //  negative, the default: the caller sets it from the geometry)
    double rotationReach;

    //- Defaults: hybrid, WendlandC2, Gaussian weight, gapAware, no taper
    MotionSettings();
};


//- Wall-clock seconds spent in the parts of one step
struct MotionTimings
{
    double fit;
    double evaluate;
    double blend;

    MotionTimings() : fit(0), evaluate(0), blend(0) {}

    double total() const { return fit + evaluate + blend; }
};


//- The keywords a method reads, declared in its registration
struct MethodKeywords
{
    //- The keywords' names (the reader's check of unknown keywords
    //  accepts those of every registered method)
    std::vector<std::string> names;

    //- Reads and checks them into the settings, or null.  Throws
    //  InputError naming the keyword for a bad value.  A method with
    //  settings that MotionSettings has no place for reads them in its
    //  constructor instead, from MethodContext::keywords.
    void (*read)(const KeywordSource&, MotionSettings&);

    //- The method's default for the polynomial: on, whatever the kernel
    //  (otherwise: on for conditionally positive definite kernels)
    bool polynomialByDefault;

    MethodKeywords() : names(), read(nullptr), polynomialByDefault(false) {}
};


//- What a method is constructed from (references: valid during the
//  construction only)
struct MethodContext
{
    //- Reference positions of the centres
    const PointArray& centres;

    //- Reference positions of the points to move
    const PointArray& points;

    //- The settings
    const MotionSettings& settings;

    //- Body of each centre (hybrid gapAware, rigidMotionRbf's taper):
    //  centres of one body move alike; empty: each centre is its own body
    const std::vector<int>& centreBodies;

    //- Where the settings came from, for a method's own keywords (may be
    //  null: none given)
    const KeywordSource* keywords;

    MethodContext
    (
        const PointArray& c,
        const PointArray& p,
        const MotionSettings& s,
        const std::vector<int>& b,
        const KeywordSource* k = nullptr
    )
    :
        centres(c),
        points(p),
        settings(s),
        centreBodies(b),
        keywords(k)
    {}
};


class MotionMethod
{
public:

    //- The table of methods
    typedef Registry<MotionMethod, MethodContext> MethodRegistry;

    //- A factory for MethodRegistry::Registration: new M(context)
    template<class M>
    static std::unique_ptr<MotionMethod> make(const MethodContext& c)
    {
        return std::unique_ptr<MotionMethod>(new M(c));
    }

    //- Registers a method's keywords under its name for the lifetime of
    //  the program (or library): RBFQ_ADD_METHOD makes one
    class KeywordRegistration
    {
        std::string name_;

    public:

        KeywordRegistration(const std::string& name, const MethodKeywords& k);

        ~KeywordRegistration();
    };


protected:

    // Protected data

        //- Settings
        MotionSettings settings_;

        //- Reference positions of the points to move
        PointArray points_;

        //- The kernel, shared with the interpolator
        std::shared_ptr<const Kernel> kernel_;

        //- The RBF interpolation of the centres' values (reduced or not)
        std::unique_ptr<ReducedInterpolator> interpolator_;


    // Protected Member Functions

        //- Check the sizes of one step's input (Error if wrong)
        void checkInput
        (
            const PointArray& centreDisplacements,
            const std::vector<RigidMotion>& centreMotions,
            bool needMotions
        ) const;


public:

    // Constructors

        //- Set up the RBF system of the context's centres with the given
        //  RBF options (a method may change the user's, e.g. a default)
        MotionMethod(const MethodContext& context, const RbfOptions& options);

        MotionMethod(const MotionMethod&) = delete;
        MotionMethod& operator=(const MotionMethod&) = delete;


    //- Select by context.settings.method (InputError "method" listing the
    //  names if unknown)
    static std::unique_ptr<MotionMethod> New(const MethodContext& context);

    //- Registered method names
    static std::vector<std::string> names();

    //- The keywords of a method that declares none (a method class
    //  declares its own with a static keywords() of its own)
    static MethodKeywords keywords();

    //- The keywords the named method declares (none if unknown)
    static MethodKeywords keywordsOf(const std::string& method);

    //- The keywords every registered method declares, sorted
    static std::vector<std::string> allKeywordNames();

    //- Read the keywords of method settings.method into settings
    //  (InputError naming the keyword for a bad value)
    static void readKeywords
    (
        const KeywordSource& source,
        MotionSettings& settings
    );

    //- Read rotationReach into settings (negative when not given: the
    //  caller's default from the geometry); methods hybrid and
    //  rigidMotionRbf
    static void readRotationReach
    (
        const KeywordSource& source,
        MotionSettings& settings
    );

    //- rotationReach's share at distance D from the moving centres: 1 up
    //  to reach, smoothly (C1) down to 0 at 3 reach (reach <= 0: 1)
    static double reachShare(double D, double reach);

    //- The moving bodies of centreBodies (labels >= 0) numbered 0, 1, ...
    //  in order of appearance: index[j] centre j's number (-1: static),
    //  first[b] body b's first centre.  Returns the number of bodies.
    static int numberBodies
    (
        const std::vector<int>& centreBodies,
        std::vector<int>& index,
        std::vector<int>& first
    );


    //- Destructor
    virtual ~MotionMethod();


    // Member Functions

        //- The method's name
        virtual std::string type() const = 0;

        //- Extra words for the set-up log line (e.g. ", weight Gaussian")
        virtual std::string description() const;

        //- What to try when a step gives an invalid mesh (for the message
        //  that stops the run)
        virtual std::string remedies() const;

        //- Does solve() use the centres' rigid motions?
        virtual bool usesCentreMotions() const = 0;

        //- Largest distance from a point to its closest centre (hybrid;
        //  0 otherwise)
        virtual double localMaxDistance() const;

        //- Set the global largest distance (hybrid's Wendland weights)
        virtual void setMaxDistance(double maxDistance);

        //- Displacement of the points for the centres' displacements and
        //  rigid motions
        virtual void solve
        (
            const PointArray& centreDisplacements,
            const std::vector<RigidMotion>& centreMotions,
            PointArray& displacement,
            MotionTimings& timings
        ) = 0;

        //- The state carried from step to step (empty if none)
        virtual std::vector<double> state() const;

        //- Restore a state() (InputError "state" if it does not fit)
        virtual void setState(const std::vector<double>& s);

        //- The settings
        const MotionSettings& settings() const { return settings_; }

        //- The RBF interpolation of the centres' values
        const ReducedInterpolator& interpolation() const
        {
            return *interpolator_;
        }

        //- The centres chosen by the reduction (all without it)
        const std::vector<int>& selection() const
        {
            return interpolator_->selection();
        }

        //- Restore a selection() (InputError "selection" if it does not
        //  fit)
        void setSelection(const std::vector<int>& idx)
        {
            interpolator_->setSelection(idx);
        }

        //- The kernel
        const Kernel& kernel() const { return *kernel_; }

        //- Number of centres (every boundary point given)
        int nCentres() const { return interpolator_->nBoundary(); }

        //- Number of points moved
        int nPoints() const { return static_cast<int>(points_.rows()); }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
