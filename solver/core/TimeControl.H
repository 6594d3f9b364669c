/*---------------------------------------------------------------------------*\
  twoPhaseSph: TimeControl

  The run's clock after system/controlDict (as OpenFOAM's Time): the step
  size of each step, and when to write.

  - deltaT: with adjustTimeStep the solver's stable step (CFL eq. 14 and the
    body-force limit, given with maxCo) capped by maxDeltaT, the first step
    at most deltaT; without it deltaT. Write times (adjustableRunTime) and
    the end time are hit exactly: the last step before one is shortened to
    it, and with an adjustable step a remainder shorter than two steps is
    split into two equal steps (no sliver of a step, which would only add
    noise to a written sample).
  - write: every writeInterval steps (timeStep), or at startTime + k
    writeInterval and the extra writeTimes (runTime, adjustableRunTime; a
    restart from a time off that grid writes on the grid), and at the end.

  Times are compared with a tolerance of 1e-9 max(1, endTime) s.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ControlDict.H"

#include <algorithm>
#include <cstdint>

namespace sph
{

class TimeControl
{
    const ControlDict& ctrl_;
    std::int64_t step0_;
    double tWrite_;
    double eps_;

public:
    //- The clock of a run that starts at time t0, step step0
    TimeControl(const ControlDict& ctrl, double t0, std::int64_t step0);

    //- Whether a step remains before endTime
    bool running(double t) const { return t < ctrl_.endTime - eps_; }
    //- Whether t is the end time
    bool atEnd(double t) const { return !running(t); }

    //- The size of the step from time t (time index step); stableDeltaT(maxCo)
    //  gives the solver's stable step (called only with adjustTimeStep)
    template<class StableDeltaT>
    double deltaT(double t, std::int64_t step, StableDeltaT&& stableDeltaT) const
    {
        double dt = ctrl_.adjustTimeStep ? std::min(stableDeltaT(ctrl_.maxCo), ctrl_.maxDeltaT) : ctrl_.deltaT;
        if (step == 0 && ctrl_.adjustTimeStep) dt = std::min(dt, ctrl_.deltaT);
        return fitToTarget(t, dt);
    }

    //- After the step that reached time t (time index step): whether to
    //  write now (the next write time is then the following one)
    bool writeNow(double t, std::int64_t step);

    //- After the controlDict it refers to changed (re-read while running): the
    //  next write time from t and the tolerance from the new values
    void reset(double t);

private:
    //- dt shortened to hit the next write or end time exactly (see the header)
    double fitToTarget(double t, double dt) const;
};

} // namespace sph
