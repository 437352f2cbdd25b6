/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Description
    The method's state carried from step to step (rigidMotionRbf's rotation
    branches, the reduction's centres): written with every time to
    <time>/uniform/rbfQuaternionState and read back on a restart.

\*---------------------------------------------------------------------------*/

#include "rbfQuaternionMotionSolver.H"
#include "primitiveEntry.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rbfQuaternionMotionSolver::readState()
{
    // What is carried from step to step: the method's state (e.g. the
    // rotation branches of rigidMotionRbf) and the reduction's centres
    const bool hasState = !motion_->state().empty();
    const bool reduced = motion_->interpolation().reduced();
    if (!hasState && !reduced)
    {
        state_.clear();
        return;
    }

    const Time& runTime = mesh().time();
    IOobject io
    (
        "rbfQuaternionState",
        runTime.timeName(),
        "uniform",
        mesh(),
        IOobject::NO_READ,
        IOobject::AUTO_WRITE,
        true
    );
    const bool found = io.typeHeaderOk<IOdictionary>(true);
    if (found)
    {
        io.readOpt() = IOobject::MUST_READ;
    }
    state_.reset(new rbfqAsciiDictionary(io));
    const fileName where(runTime.timeName()/"uniform"/io.name());

    if (found && hasState)
    {
        const word method(state_->getOrDefault<word>("method", word::null));
        const scalarList values
        (
            state_->getOrDefault<scalarList>("state", scalarList())
        );
        std::vector<double> s(values.begin(), values.end());
        if (method != motion_->settings().method)
        {
            WarningInFunction
                << "rbfQuaternion: " << state_->objectPath() << " was written"
                << " by method '" << method << "', not '"
                << motion_->settings().method.c_str() << "': not used;"
                << " rotations start on their principal branch"
                << " (|angle| <= 180 degrees)." << endl;
        }
        else
        {
            try
            {
                motion_->setState(s);
                Info<< "rbfQuaternion: state read from " << where << endl;
            }
            catch (const rbfq::InputError& err)
            {
                WarningInFunction
                    << "rbfQuaternion: " << state_->objectPath()
                    << " not used: " << err.what() << nl
                    << "    Rotations start on their principal branch"
                    << " (|angle| <= 180 degrees)." << endl;
            }
        }
    }
    if (found && reduced && state_->found("selection"))
    {
        const labelList sel(state_->get<labelList>("selection"));
        try
        {
            motion_->setSelection(std::vector<int>(sel.begin(), sel.end()));
            Info<< "rbfQuaternion: " << sel.size()
                << " reduced centres read from " << where << endl;
        }
        catch (const rbfq::InputError& err)
        {
            WarningInFunction
                << "rbfQuaternion: the reduced centres of "
                << state_->objectPath() << " not used: " << err.what() << nl
                << "    They are chosen again at the first step." << endl;
        }
        catch (const rbfq::NumericalError& err)
        {
            FatalErrorInFunction
                << "rbfQuaternion: the reduced centres of "
                << state_->objectPath() << " give a system that cannot be"
                << " trusted:" << nl << err.what() << nl
                << exit(FatalError);
        }
    }
    if (!found && runTime.value() > 0)
    {
        WarningInFunction
            << "rbfQuaternion: no " << where << " at the start time "
            << runTime.timeName() << ":"
            << (
                   hasState
                 ? " the rotations of the boundary start on their principal"
                   " branch (|angle| <= 180 degrees)."
                 : ""
               )
            << (
                   reduced
                 ? " the reduced centres are chosen again at the first step"
                   " (the motion differs slightly from an uninterrupted"
                   " run's)."
                 : ""
               )
            << "  A restart from a time this solver wrote finds it there."
            << endl;
    }
    storeState();
}


void Foam::rbfQuaternionMotionSolver::storeState()
{
    if (!state_.valid())
    {
        return;
    }
    state_->set("method", word(motion_->settings().method));
    state_->set("nCentres", label(motion_->nCentres()));

    const std::vector<double> s(motion_->state());
    if (!s.empty())
    {
        // The tokens of the list "N (s0 s1 ...)" directly: set() with a
        // scalarList would print it to a string and parse that back, every
        // step (6 values per boundary point; what is written is the same)
        List<token> tokens(label(s.size()) + 3);
        label k = 0;
        tokens[k++] = token(label(s.size()));
        tokens[k++] = token(token::BEGIN_LIST);
        for (const double v : s)
        {
            tokens[k++] = token(scalar(v));
        }
        tokens[k++] = token(token::END_LIST);
        state_->set(new primitiveEntry("state", std::move(tokens)));
    }
    if (motion_->interpolation().reduced())
    {
        const std::vector<int>& sel = motion_->selection();
        labelList selection(label(sel.size()));
        std::copy(sel.begin(), sel.end(), selection.begin());
        state_->set("selection", selection);
    }
}

// ************************************************************************* //
