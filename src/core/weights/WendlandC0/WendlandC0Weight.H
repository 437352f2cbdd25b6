/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::WendlandC0Weight

Description
    Wendland C0 weighting function over [0, d_max]: 0 at and beyond d_max.

        w(d) = (1 - xi)^2, xi = min(d/d_max, 1)

    A maxDistance that is not > 0 throws InputError("maxDistance"): the
    caller must not select it when no point lies off the boundary.

Usage
    \verbatim
    weight                WendlandC0;
    \endverbatim

SourceFiles
    WendlandC0Weight.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC0Weight_H
#define rbfq_WendlandC0Weight_H

#include "Weight.H"

namespace rbfq
{

class WendlandC0Weight
:
    public Weight
{
    // Private data

        //- The maximum distance d_max
        const double dMax_;


public:

    // Constructors

        //- From parameters
        explicit WendlandC0Weight(const WeightParameters& params);


    // Member Functions

        //- The registered name: "WendlandC0"
        virtual std::string type() const;

        //- w(d) = (1 - xi)^2, xi = min(d/d_max, 1)
        virtual double value(double d) const;

        //- Uses d_max: true
        virtual bool usesMaxDistance() const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
