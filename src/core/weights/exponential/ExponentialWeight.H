/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::ExponentialWeight

Description
    Exponential weighting function: falls to 1/e at d = 1/eps, with a
    kink (non-zero slope) at the wall.

        w(d) = exp(-eps d)

    A shapeParameter that is not > 0 throws InputError("weightShapeParameter").

Usage
    \verbatim
    weight                exponential;
    weightShapeParameter  2;
    \endverbatim

SourceFiles
    ExponentialWeight.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_ExponentialWeight_H
#define rbfq_ExponentialWeight_H

#include "Weight.H"

namespace rbfq
{

class ExponentialWeight
:
    public Weight
{
    // Private data

        //- Shape parameter eps
        const double eps_;


public:

    // Constructors

        //- From parameters
        explicit ExponentialWeight(const WeightParameters& params);


    // Member Functions

        //- The registered name: "exponential"
        virtual std::string type() const;

        //- w(d) = exp(-eps d)
        virtual double value(double d) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
