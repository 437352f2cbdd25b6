/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License version 3 or later.

Class
    rbfq::stopWatch

Description
    Wall-clock lap times for the per-step timings of the log line.

Usage
    \verbatim
    rbfq::stopWatch w;
    fit();       double tFit = w.lap();
    evaluate();  double tEval = w.lap();
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef rbfq_stopWatch_H
#define rbfq_stopWatch_H

#include <chrono>

namespace rbfq
{

class stopWatch
{
    typedef std::chrono::steady_clock clock;

    //- Start of the current lap
    clock::time_point start_;

public:

    //- Start the first lap
    stopWatch() : start_(clock::now()) {}

    //- Seconds since the lap started; starts the next one
    double lap()
    {
        const clock::time_point now = clock::now();
        const double s = std::chrono::duration<double>(now - start_).count();
        start_ = now;
        return s;
    }
};

} // End namespace rbfq

#endif

// ************************************************************************* //
