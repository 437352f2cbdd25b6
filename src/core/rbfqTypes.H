/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of rbfQuaternion, distributed under the GNU General
    Public License version 3 or later (the licence of OpenFOAM).

Namespace
    rbfq

Description
    Basic types of the rbfQuaternion core, a plain C++ library (Eigen and
    nanoflann, no OpenFOAM header) that the OpenFOAM motion solver drives.

    Point clouds are N x 3 row-major arrays: the memory layout of OpenFOAM's
    pointField, so the adapter can view a pointField with Eigen::Map without
    copying.  One-cell-thick 2D cases are handled in 3D coordinates, with the
    empty direction held constant by the caller.

    Errors are exceptions: InputError for a bad setting (it names the keyword
    and, for names, the valid choices), NumericalError for a failed or
    untrustworthy computation.  The OpenFOAM layer turns both into
    FatalIOError / FatalError with the dictionary they came from.

SourceFiles
    rbfqTypes.C

\*---------------------------------------------------------------------------*/

#ifndef rbfqTypes_H
#define rbfqTypes_H

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace rbfq
{

//- A point or vector in 3D
typedef Eigen::Vector3d Vec3;

//- N points (or vectors), one per row, row-major like OpenFOAM's pointField
typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> PointArray;

//- Read-only view of contiguous x y z triples (e.g. a pointField)
typedef Eigen::Map<const PointArray> ConstPointMap;

//- Writable view of contiguous x y z triples
typedef Eigen::Map<PointArray> PointMap;

//- N rows of any number of values, row-major (several fields at once)
typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
    RowMatrix;


//- Base of the core's exceptions
class Error
:
    public std::runtime_error
{
public:

    explicit Error(const std::string& message)
    :
        std::runtime_error(message)
    {}
};


//- A setting that is missing, of the wrong value, or an unknown name
class InputError
:
    public Error
{
    //- The keyword the error is about
    std::string keyword_;

    //- Valid names, when the keyword selects a name
    std::vector<std::string> choices_;

public:

    InputError
    (
        const std::string& keyword,
        const std::string& message,
        const std::vector<std::string>& choices = std::vector<std::string>()
    )
    :
        Error(message),
        keyword_(keyword),
        choices_(choices)
    {}

    //- The keyword concerned
    const std::string& keyword() const { return keyword_; }

    //- The valid choices (empty unless the keyword selects a name)
    const std::vector<std::string>& choices() const { return choices_; }
};


//- A failed or untrustworthy numerical step (e.g. a singular RBF system)
class NumericalError
:
    public Error
{
public:

    explicit NumericalError(const std::string& message)
    :
        Error(message)
    {}
};


//- Join names for messages: "a, b, c"
std::string joinNames(const std::vector<std::string>& names);

} // End namespace rbfq

#endif

// ************************************************************************* //
