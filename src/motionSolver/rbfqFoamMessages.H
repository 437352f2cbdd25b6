/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    Helpers for the rbfQuaternion motion solver's messages: core name lists
    as wordLists, a core InputError as a FatalIOError on its dictionary,
    short numbers for log lines, the patch names a user can give.

\*---------------------------------------------------------------------------*/

#ifndef rbfqFoamMessages_H
#define rbfqFoamMessages_H

#include "dictionary.H"
#include "polyBoundaryMesh.H"
#include "processorPolyPatch.H"
#include "wordList.H"
#include "DynamicList.H"

#include "rbfqTypes.H"

#include <cstdio>
#include <string>
#include <vector>

namespace Foam
{

//- Names for messages, from the core's name lists
inline wordList toWordList(const std::vector<std::string>& names)
{
    wordList w(label(names.size()));
    forAll(w, i)
    {
        w[i] = names[i];
    }
    return w;
}


//- A core InputError as an OpenFOAM FatalIOError on the dictionary
inline void fatalInput(const dictionary& dict, const rbfq::InputError& err)
{
    FatalIOErrorInFunction(dict)
        << "rbfQuaternion: keyword '" << err.keyword().c_str() << "': "
        << err.what() << nl;
    if (!err.choices().empty())
    {
        FatalIOError
            << "Valid choices for " << err.keyword().c_str() << ": "
            << flatOutput(toWordList(err.choices())) << nl;
    }
    FatalIOError << exit(FatalIOError);
}


//- A number with a few significant digits, for log lines
inline std::string sig(const double x, const int digits = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
    return buf;
}


//- Non-constraint, non-processor patch names (for messages)
inline wordList userPatchNames(const polyBoundaryMesh& pbm)
{
    DynamicList<word> names;
    forAll(pbm, patchi)
    {
        if (!isA<processorPolyPatch>(pbm[patchi]))
        {
            names.append(pbm[patchi].name());
        }
    }
    return wordList(names);
}

} // End namespace Foam
#endif

// ************************************************************************* //
