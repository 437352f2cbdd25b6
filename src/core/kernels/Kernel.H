/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::Kernel

Description
    Abstract base of the radial basis functions phi(r), r >= 0 the distance
    between two points.  The kernels register themselves by name in
    Kernel::registry (rbfq::Registry, keyword "kernel"), one class per file
    pair in kernels/global/ and kernels/compact/ (namespace rbfq::kernels).

    Two families, each reading one of the two KernelParameters:
    - global kernels (Gaussian, multiquadric, inverseQuadratic,
      inverseMultiquadric, exponential) read the shapeParameter eps: phi is a
      function of eps r.  thinPlateSpline r^2 log r is global too but has no
      parameter: a shape parameter would change nothing (see
      ThinPlateSpline.H), so shapeParameter is ignored for it;
    - compact kernels (Wendland, CTPS) read the supportRadius Rs: phi is a
      function of xi = r/Rs and is zero for xi >= 1.

    requiredParameter(name) tells a caller which of the two a kernel needs,
    so that only that one is read from the dictionary.  Only the parameter a
    kernel uses is checked: non-positive or non-finite -> InputError with the
    keyword shapeParameter or supportRadius.

    multiquadric and thinPlateSpline are conditionally positive definite:
    their system is solvable only with the linear polynomial and needs an
    indefinite solve (RbfInterpolator enforces both).  All other kernels are
    positive definite: Cholesky.

Usage
    \verbatim
    rbfq::KernelParameters p;
    p.supportRadius = 11;
    std::unique_ptr<rbfq::Kernel> k = rbfq::Kernel::New("WendlandC2", p);
    double phi = k->value(0.5);
    \endverbatim

    Adding a kernel: a class with its static typeName() and its formula,
    based on kernels::CompactKernelOf (phi of xi = r/Rs, see
    CompactKernel.H) or kernels::GlobalKernelOf (phi of eps and r, see
    GlobalKernel.H), which implement value(), the batched values() (the
    formula inlined, no virtual call per element) and name(); its .C
    registers it with RBFQ_ADD_KERNEL (no semicolon after it):
    \verbatim
    // myKernel.H
    class myKernel : public rbfq::kernels::CompactKernelOf<myKernel>
    {
    public:
        static std::string typeName() { return "myKernel"; }
        static double ofXi(double xi) { return (1 - xi)*(1 - xi); }
        explicit myKernel(const rbfq::KernelParameters& params)
        :
            CompactKernelOf<myKernel>(params)
        {}
    };

    // myKernel.C
    #include "myKernel.H"
    RBFQ_ADD_KERNEL(myKernel)
    \endverbatim
    A user library (libs (...)) registers its kernels the same way.

    \table
        Property       | Description                     | Type   | Reqd | Deflt
        kernel         | kernel name (see names())       | word   | yes  |
        shapeParameter | eps of the global kernels       | scalar | global | 1
        supportRadius  | Rs of the compact kernels       | scalar | compact | 1
    \endtable

SourceFiles
    Kernel.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Kernel_H
#define rbfq_Kernel_H

#include "rbfqTypes.H"
#include "Registry.H"

#include <memory>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * Macros  * * * * * * * * * * * * * * * * //

//- Paste two tokens after expanding them (RBFQ_ADD_KERNEL, RBFQ_ADD_WEIGHT)
#ifndef RBFQ_CONCAT
#define RBFQ_CONCAT_(a, b) a##b
#define RBFQ_CONCAT(a, b) RBFQ_CONCAT_(a, b)
#endif

//- Register the kernel class Type (a qualified name if need be) in
//  rbfq::Kernel::registry under Type::typeName(): an anonymous-namespace
//  Registration object.  At namespace scope in the kernel's .C, without a
//  semicolon after it.
#define RBFQ_ADD_KERNEL(Type)                                                 \
    namespace                                                                 \
    {                                                                         \
        const ::rbfq::Kernel::registry::Registration                          \
        RBFQ_CONCAT(addToKernels, __LINE__)                                   \
        (                                                                     \
            Type::typeName(),                                                 \
            &::rbfq::Kernel::make<Type>                                       \
        );                                                                    \
    }


namespace rbfq
{

//- The parameters a kernel may read (each kernel reads at most one)
struct KernelParameters
{
    //- Shape parameter eps of the global kernels
    double shapeParameter;

    //- Support radius Rs of the compact kernels
    double supportRadius;

    //- Construct from the two parameters (defaults: 1, 1)
    explicit KernelParameters
    (
        double shapeParameter_ = 1.0,
        double supportRadius_ = 1.0
    )
    :
        shapeParameter(shapeParameter_),
        supportRadius(supportRadius_)
    {}
};


class Kernel
{
    // Private data

        //- Support radius; infinity for a global kernel
        double supportRadius_;


protected:

    // Protected constructors

        //- Construct with the support radius (infinity for global kernels)
        explicit Kernel(double supportRadius);


    // Protected member functions

        //- Throw InputError(keyword) unless value is finite and positive
        static void checkPositive
        (
            const std::string& kernelName,
            const std::string& keyword,
            double value
        );


public:

    //- The table of kernels by name
    typedef Registry<Kernel, KernelParameters> registry;

    //- The keyword that selects a kernel (for messages)
    static const char* keyword() { return "kernel"; }

    //- A factory for registry::Registration: new K(params)
    template<class K>
    static std::unique_ptr<Kernel> make(const KernelParameters& params)
    {
        return std::unique_ptr<Kernel>(new K(params));
    }


    // Selectors

        //- Create the named kernel; an unknown name throws
        //  InputError("kernel") listing the valid names
        static std::unique_ptr<Kernel> New
        (
            const std::string& name,
            const KernelParameters& params
        );

        //- The registered kernel names, sorted
        static std::vector<std::string> names();

        //- Is the named kernel compact? (InputError for an unknown name)
        static bool isCompact(const std::string& name);

        //- The parameter the named kernel reads: "shapeParameter",
        //  "supportRadius", or "" (thinPlateSpline); InputError if unknown
        static std::string requiredParameter(const std::string& name);


    //- Destructor
    virtual ~Kernel();


    // Member Functions

        //- phi at distance r >= 0
        virtual double value(double r) const = 0;

        //- phi[i] = value(r[i]) for i < n.  Kernels override it with a
        //  vectorized loop (agreeing with value() to round-off); it is what
        //  RbfInterpolator calls.
        virtual void values(const double* r, double* phi, int n) const;

        //- Is phi zero beyond a finite support radius?
        virtual bool compact() const;

        //- Support radius: infinity for global kernels
        double supportRadius() const
        {
            return supportRadius_;
        }

        //- Conditionally (not strictly) positive definite: needs the
        //  polynomial and an indefinite solve
        virtual bool conditionallyPositiveDefinite() const;

        //- The registered name
        virtual std::string name() const = 0;

        //- The parameter this kernel reads ("shapeParameter",
        //  "supportRadius" or "")
        virtual std::string parameterName() const = 0;

        //- Its value (0 if the kernel has none)
        virtual double parameter() const = 0;

        //- For messages: e.g. "shapeParameter 1", "supportRadius 11",
        //  "no parameter"
        std::string parameterDescription() const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
