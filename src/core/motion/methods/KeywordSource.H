/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::KeywordSource

Description
    Where a motion method reads its own keywords from, without knowing the
    file format: the OpenFOAM layer implements it on the coefficients
    dictionary (a missing or mistyped entry is then OpenFOAM's own error,
    naming the keyword and the file).

    A method declares the keywords it reads in its registration
    (MotionMethod::keywords(): their names, and the function that reads
    and checks them), so the reader of the dictionary holds no list of a
    method's keywords, and a method that a user library registers can have
    keywords of its own.

SourceFiles
    KeywordSource.H (abstract interface only)

\*---------------------------------------------------------------------------*/

#ifndef rbfq_KeywordSource_H
#define rbfq_KeywordSource_H

#include <string>

namespace rbfq
{

class KeywordSource
{
public:

    //- Destructor
    virtual ~KeywordSource() = default;

    //- Is the keyword given?
    virtual bool found(const std::string& keyword) const = 0;

    //- A number, or deflt if the keyword is not given
    virtual double getScalar(const std::string& keyword, double deflt) const = 0;

    //- An integer, or deflt if the keyword is not given
    virtual int getLabel(const std::string& keyword, int deflt) const = 0;

    //- A switch, or deflt if the keyword is not given
    virtual bool getBool(const std::string& keyword, bool deflt) const = 0;

    //- A word, or deflt if the keyword is not given
    virtual std::string getWord
    (
        const std::string& keyword,
        const std::string& deflt
    ) const = 0;
};

} // End namespace rbfq

#endif

// ************************************************************************* //
