/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::GaussianWeight

Description
    Gaussian weighting function: smooth, falls to 1/e at d = 1/eps.

        w(d) = exp(-(eps d)^2)

    A shapeParameter that is not > 0 throws InputError("weightShapeParameter").

Usage
    \verbatim
    weight                Gaussian;
    weightShapeParameter  2;
    \endverbatim

SourceFiles
    GaussianWeight.C

\*---------------------------------------------------------------------------*/

#ifndef rbfq_GaussianWeight_H
#define rbfq_GaussianWeight_H

#include "Weight.H"

namespace rbfq
{

class GaussianWeight
:
    public Weight
{
    // Private data

        //- Shape parameter eps
        const double eps_;


public:

    // Constructors

        //- From parameters
        explicit GaussianWeight(const WeightParameters& params);


    // Member Functions

        //- The registered name: "Gaussian"
        virtual std::string type() const;

        //- w(d) = exp(-(eps d)^2)
        virtual double value(double d) const;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
