#include "TimeControl.H"

#include <algorithm>

namespace sph
{

TimeControl::TimeControl(const ControlDict& ctrl, double t0, std::int64_t step0)
:   ctrl_(ctrl), step0_(step0), tWrite_(ctrl.nextWriteTime(t0)), eps_(1e-9 * std::max(1.0, ctrl.endTime))
{}

double TimeControl::fitToTarget(double t, double dt) const
{
    double target = ctrl_.endTime;
    if (ctrl_.writeControl == WriteControl::adjustableRunTime) target = std::min(target, tWrite_);
    if (ctrl_.adjustTimeStep || ctrl_.writeControl == WriteControl::adjustableRunTime || target == ctrl_.endTime)
    {
        const double remaining = target - t;
        if (remaining < dt * (1.0 + 1e-9)) dt = remaining;
        else if (ctrl_.adjustTimeStep && remaining < 2.0 * dt) dt = 0.5 * remaining;
    }
    return dt;
}

void TimeControl::reset(double t)
{
    tWrite_ = ctrl_.nextWriteTime(t);
    eps_ = 1e-9 * std::max(1.0, ctrl_.endTime);
}

bool TimeControl::writeNow(double t, std::int64_t step)
{
    if (ctrl_.writeControl == WriteControl::timeStep)
        return (step - step0_) % static_cast<std::int64_t>(ctrl_.writeInterval) == 0;
    if (t >= tWrite_ - eps_)
    {
        tWrite_ = ctrl_.nextWriteTime(t);
        return true;
    }
    return false;
}

} // namespace sph
