/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    rbfqDictionaryKeywords: the core's rbfq::KeywordSource on an OpenFOAM
    dictionary, through which a motion method reads its own keywords.  An
    entry of the wrong type is OpenFOAM's own FatalIOError, naming the
    keyword and the file.

\*---------------------------------------------------------------------------*/

#ifndef rbfqFoamKeywords_H
#define rbfqFoamKeywords_H

#include "dictionary.H"
#include "KeywordSource.H"

namespace Foam
{

class rbfqDictionaryKeywords
:
    public rbfq::KeywordSource
{
    //- The dictionary
    const dictionary& dict_;

public:

    //- On a dictionary (kept by reference)
    explicit rbfqDictionaryKeywords(const dictionary& dict)
    :
        dict_(dict)
    {}

    virtual bool found(const std::string& keyword) const
    {
        return dict_.found(word(keyword));
    }

    virtual double getScalar(const std::string& keyword, double deflt) const
    {
        return dict_.getOrDefault<scalar>(word(keyword), deflt);
    }

    virtual int getLabel(const std::string& keyword, int deflt) const
    {
        return dict_.getOrDefault<label>(word(keyword), deflt);
    }

    virtual bool getBool(const std::string& keyword, bool deflt) const
    {
        return dict_.getOrDefault<bool>(word(keyword), deflt);
    }

    virtual std::string getWord
    (
        const std::string& keyword,
        const std::string& deflt
    ) const
    {
        return dict_.getOrDefault<word>(word(keyword), word(deflt));
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
