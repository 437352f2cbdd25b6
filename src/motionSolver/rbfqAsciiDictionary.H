/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    Foam::rbfqAsciiDictionary

Description
    An IOdictionary that is always written in ascii, whatever the case's
    writeFormat: the motion solver's state (uniform/rbfQuaternionState),
    whose lists a dictionary cannot read back from a binary file (OpenFOAM
    stops in ITstream::readRaw, "Not implemented", on a restart).  Reading
    is IOdictionary's.

    The write signature changed in OpenFOAM v2006 (IOstreamOption): both
    are handled here, behind the OPENFOAM version macro.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef rbfqAsciiDictionary_H
#define rbfqAsciiDictionary_H

#include "IOdictionary.H"

namespace Foam
{

class rbfqAsciiDictionary
:
    public IOdictionary
{
public:

    //- Construct from an IOobject (reads it if MUST_READ)
    explicit rbfqAsciiDictionary(const IOobject& io)
    :
        IOdictionary(io)
    {}

#if (OPENFOAM >= 2006)
    //- Write in ascii, with the given version and compression
    virtual bool writeObject
    (
        IOstreamOption streamOpt,
        const bool valid
    ) const
    {
        streamOpt.format(IOstream::ASCII);
        return IOdictionary::writeObject(streamOpt, valid);
    }
#else
    //- Write in ascii, with the given version and compression
    virtual bool writeObject
    (
        IOstream::streamFormat,
        IOstream::versionNumber ver,
        IOstream::compressionType cmp,
        const bool valid
    ) const
    {
        return IOdictionary::writeObject(IOstream::ASCII, ver, cmp, valid);
    }
#endif
};

} // End namespace Foam

#endif

// ************************************************************************* //
