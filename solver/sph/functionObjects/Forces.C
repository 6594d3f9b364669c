#include "Forces.H"

#include <cmath>
#include <limits>

namespace sph
{

Forces::Forces(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"body"})
{
    body_ = dict.get<std::string>("body");
    bool found = false;
    std::string list;
    for (const auto& b : d.bodies) { found = found || b.name == body_; list += " " + b.name; }
    if (d.bodies.empty())
        for (const auto& b : d.info.bodies) { found = found || b.name == body_; list += " " + b.name; }
    if (!found)
        dict.fatal("body", "no rigid body '" + body_ + "' under 'bodies' of constant/motionProperties"
                               + (list.empty() ? std::string(" (the case has none)") : "; bodies:" + list)
                               + (d.bodies.empty() ? " (post-processing saved times knows the free bodies of the "
                                                     "state file only; a prescribed body is sampled during the run)"
                                                   : ""));
    const std::vector<std::string> cols = {"total_x", "total_y", "total_z", "pressure_x", "pressure_y", "pressure_z",
                                           "viscous_x", "viscous_y", "viscous_z"};
    forces_ = &addTable("forces.dat", {"Forces of the fluid on body " + body_ + " [N/m]"}, cols);
    moment_ = &addTable("moment.dat", {"Moment of the fluid on body " + body_ + " about its centre of mass [N m/m]"},
                        cols);
    state_ = &addTable("bodyState.dat",
                       {"Motion of body " + body_ + ": centre of mass [m], rotation since t = 0 [rad], velocity "
                        "[m/s, rad/s] (free bodies: half step), acceleration [m/s^2, rad/s^2]"},
                       {"x", "y", "theta", "u", "v", "omega", "ax", "ay", "alpha"});
}

void Forces::sample(const SolverData& d)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& b : d.bodies)
    {
        if (b.name != body_) continue;
        // the load is known once the first step has evaluated the forces: before
        // that (the start time) forces.dat and moment.dat get no row
        if (b.haveLoad)
        {
            const double px = b.forcePressure[0], py = b.forcePressure[1];
            const double vx = b.forceViscous[0], vy = b.forceViscous[1];
            forces_->writeRow(d.info.time, {px + vx, py + vy, 0.0, px, py, 0.0, vx, vy, 0.0});
            const double mp = b.momentPressure, mv = b.momentViscous;
            moment_->writeRow(d.info.time, {0.0, 0.0, mp + mv, 0.0, 0.0, mp, 0.0, 0.0, mv});
        }
        state_->writeRow(d.info.time, {b.X[0], b.X[1], b.theta, b.V[0], b.V[1], b.omega, b.A[0], b.A[1], b.alpha});
        return;
    }
    // post-processing a saved time: the free body's state of the state file
    for (const auto& b : d.info.bodies)
    {
        if (b.name != body_) continue;
        forces_->writeRow(d.info.time, std::vector<double>(9, nan));
        moment_->writeRow(d.info.time, std::vector<double>(9, nan));
        state_->writeRow(d.info.time, {b.x, b.y, b.theta, b.u, b.v, b.omega, b.ax, b.ay, b.alpha});
        return;
    }
    std::vector<double> none(9, nan);
    forces_->writeRow(d.info.time, none);
    moment_->writeRow(d.info.time, none);
    state_->writeRow(d.info.time, none);
}

} // namespace sph
