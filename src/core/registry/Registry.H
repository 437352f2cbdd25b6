/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::Registry

Description
    A name -> factory table for one family of models (kernels, weighting
    functions), filled by static registration objects in each model's .C
    file.

    Why not OpenFOAM's run-time selection tables: the models are part of the
    core, which is plain C++ and unit-tested without OpenFOAM.  A table of
    our own keeps one list of names, in the core; a user library loaded with
    `libs (...)` registers more models the same way (a static Registration
    object), and the OpenFOAM layer turns an unknown name into a FatalIOError
    that lists Registry::names().

Usage
    \verbatim
    // In the model's .C file:
    static const rbfq::Registry<Kernel, KernelParameters>::Registration
        addMyKernel("myKernel", &makeMyKernel);

    // Anywhere:
    std::unique_ptr<Kernel> k =
        rbfq::Registry<Kernel, KernelParameters>::create
        ("myKernel", params, "kernel");
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef rbfq_Registry_H
#define rbfq_Registry_H

#include "rbfqTypes.H"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbfq
{

template<class Base, class Params>
class Registry
{
public:

    //- A factory: parameters -> new model
    typedef std::unique_ptr<Base> (*Factory)(const Params&);

private:

    //- The table, created on first use (safe against static init order)
    static std::map<std::string, Factory>& table()
    {
        static std::map<std::string, Factory> t;
        return t;
    }

public:

    //- Registers a factory for the lifetime of the program (or library)
    class Registration
    {
        std::string name_;

    public:

        Registration(const std::string& name, Factory factory)
        :
            name_(name)
        {
            table()[name] = factory;
        }

        ~Registration()
        {
            table().erase(name_);
        }
    };

    //- Registered names, sorted
    static std::vector<std::string> names()
    {
        std::vector<std::string> n;
        for (const auto& e : table())
        {
            n.push_back(e.first);
        }
        return n;
    }

    //- Is the name registered?
    static bool found(const std::string& name)
    {
        return table().count(name) != 0;
    }

    //- Create by name; an unknown name throws InputError(keyword) that
    //  lists the registered names
    static std::unique_ptr<Base> create
    (
        const std::string& name,
        const Params& params,
        const std::string& keyword
    )
    {
        const auto iter = table().find(name);
        if (iter == table().end())
        {
            throw InputError
            (
                keyword,
                "Unknown " + keyword + " '" + name + "'. Valid choices: "
              + joinNames(names()),
                names()
            );
        }
        return iter->second(params);
    }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
