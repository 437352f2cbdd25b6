/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::Weight

Description
    Weighting functions w(d) of the hybrid blend (doc/method.md):
    w(0) = 1, decreasing with the distance d of a point from its closest
    boundary point.  The blend gives the quaternion motion the weight w and
    the RBF displacement 1 - w.

    Models register themselves by name in Registry<Weight, WeightParameters>
    (keyword "weight"), one class per file pair in its own folder; see
    Registry.H for why the core keeps its own table rather than OpenFOAM's
    run-time selection.  A user library adds a weight the same way.

    | name        | w(d)                                        |
    | Gaussian    | exp(-(eps d)^2)                             |
    | exponential | exp(-eps d)                                 |
    | WendlandC0  | (1 - xi)^2,           xi = min(d/d_max, 1)  |
    | WendlandC2  | (1 - xi)^4 (4 xi + 1), xi = min(d/d_max, 1) |

    d_max is the largest point-to-closest-boundary-point distance over the
    whole mesh (HybridBlend::localMaxDistance, reduced over processors).

Usage
    \verbatim
    weight                WendlandC2;
    weightShapeParameter  2;    // Gaussian, exponential
    \endverbatim
    \table
        Property             | Description               | Type   | Reqd | Deflt
        weight               | weighting function name   | word   | yes  |
        weightShapeParameter | eps of the weight         | scalar | no   | 1
    \endtable
    maxDistance (d_max) is not a user setting: the solver computes it.

    Adding a weight: a class derived from Weight implementing type() and
    value(), registered in its .C with RBFQ_ADD_WEIGHT (no semicolon after
    it):
    \verbatim
    RBFQ_ADD_WEIGHT(rbfq::WendlandC2Weight, "WendlandC2")
    \endverbatim

SourceFiles
    Weight.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Weight_H
#define rbfq_Weight_H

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

//- Register the weight class Type (a qualified name if need be) under the
//  name Name in rbfq::Weight::WeightRegistry: an anonymous-namespace
//  Registration object.  At namespace scope in the weight's .C, without a
//  semicolon after it.
#define RBFQ_ADD_WEIGHT(Type, Name)                                           \
    namespace                                                                 \
    {                                                                         \
        const ::rbfq::Weight::WeightRegistry::Registration                    \
        RBFQ_CONCAT(addToWeights, __LINE__)                                   \
        (                                                                     \
            Name,                                                             \
            &::rbfq::Weight::make<Type>                                       \
        );                                                                    \
    }


namespace rbfq
{

//- Parameters of a weighting function
struct WeightParameters
{
    //- Shape parameter eps (> 0) of the Gaussian and exponential weights
    double shapeParameter;

    //- d_max (> 0) of the Wendland weights: the largest distance to the
    //  closest boundary point over the mesh
    double maxDistance;

    //- Construct from components, defaults 1 and 1
    explicit WeightParameters
    (
        double eps = 1,
        double dMax = 1
    )
    :
        shapeParameter(eps),
        maxDistance(dMax)
    {}
};


class Weight
{
protected:

    // Protected data

        //- The parameters
        WeightParameters params_;


    // Protected Member Functions

        //- The shape parameter, checked: not > 0 throws
        //  InputError("weightShapeParameter")
        static double checkShapeParameter
        (
            const WeightParameters& p,
            const std::string& type
        );

        //- The maximum distance, checked: not > 0 (or not finite) throws
        //  InputError("maxDistance")
        static double checkMaxDistance
        (
            const WeightParameters& p,
            const std::string& type
        );


public:

    //- The table of weighting functions
    typedef Registry<Weight, WeightParameters> WeightRegistry;

    //- A factory for WeightRegistry::Registration: new W(params)
    template<class W>
    static std::unique_ptr<Weight> make(const WeightParameters& params)
    {
        return std::unique_ptr<Weight>(new W(params));
    }


    // Constructors

        //- From parameters (checked by the models)
        explicit Weight(const WeightParameters& params);

        //- Select by name; an unknown name throws InputError("weight")
        //  listing the valid names
        static std::unique_ptr<Weight> New
        (
            const std::string& name,
            const WeightParameters& params
        );


    //- Destructor
    virtual ~Weight();


    // Member Functions

        //- Registered names, sorted
        static std::vector<std::string> names();

        //- The model's registered name
        virtual std::string type() const = 0;

        //- The parameters
        const WeightParameters& parameters() const { return params_; }

        //- w(d): 1 at d = 0, decreasing; a negative d counts as 0
        virtual double value(double d) const = 0;

        //- Does the weight use WeightParameters::maxDistance?
        virtual bool usesMaxDistance() const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
