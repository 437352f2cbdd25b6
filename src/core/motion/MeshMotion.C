/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "MeshMotion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

rbfq::MeshMotion::MeshMotion
(
    const PointArray& centres,
    const PointArray& points,
    const Settings& settings,
    const std::vector<int>& centreBodies,
    const KeywordSource* keywords
)
:
    method_
    (
        MotionMethod::New
        (
            MethodContext(centres, points, settings, centreBodies, keywords)
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<std::string> rbfq::MeshMotion::methodNames()
{
    return MotionMethod::names();
}

// ************************************************************************* //
