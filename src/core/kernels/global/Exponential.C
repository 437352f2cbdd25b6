/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "Exponential.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

RBFQ_ADD_KERNEL(rbfq::kernels::Exponential)

// ************************************************************************* //
