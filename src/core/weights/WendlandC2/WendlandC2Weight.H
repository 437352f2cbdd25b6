/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::WendlandC2Weight

Description
    Wendland C2 weighting function over [0, d_max]: 0 at and beyond d_max,
    with zero slope at the wall and at d_max.

        w(d) = (1 - xi)^4 (4 xi + 1), xi = min(d/d_max, 1)

    A maxDistance that is not > 0 throws InputError("maxDistance"): the
    caller must not select it when no point lies off the boundary.

Usage
    \verbatim
    weight                WendlandC2;
    \endverbatim

SourceFiles
    WendlandC2Weight.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_WendlandC2Weight_H
#define rbfq_WendlandC2Weight_H

#include "Weight.H"

namespace rbfq
{

class WendlandC2Weight
:
    public Weight
{
    // Private data

        //- The maximum distance d_max
        const double dMax_;


public:

    // Constructors

        //- From parameters
        explicit WendlandC2Weight(const WeightParameters& params);


    // Member Functions

        //- The registered name: "WendlandC2"
        virtual std::string type() const;

        //- w(d) = (1 - xi)^4 (4 xi + 1), xi = min(d/d_max, 1)
        virtual double value(double d) const;

        //- Uses d_max: true
        virtual bool usesMaxDistance() const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
