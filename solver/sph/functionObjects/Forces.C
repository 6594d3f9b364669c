#include "Forces.H"

#include "DidYouMean.H"
#include "NumberFormat.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

Forces::Forces(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"body", "patches", "CofR"})
{
    const bool isBody = dict.found("body");
    if (isBody == dict.found("patches"))
        dict.fatal(isBody ? "patches" : "type",
                   isBody ? "give either 'body' (a rigid body) or 'patches' (wall patches), not both"
                          : "forces needs 'body NAME;' (a rigid body of constant/motionProperties) or "
                            "'patches (NAME ...);' (wall patches of system/boundaryDict)");
    if (isBody)
    {
        if (dict.found("CofR"))
            dict.fatal("CofR", "a body's moment is about its centre of mass; CofR is for 'patches'");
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
    }
    else
    {
        patches_ = dict.get<std::vector<std::string>>("patches");
        if (patches_.empty()) dict.fatal("patches", "an empty list: name at least one wall patch");
        for (std::size_t k = 0; k < patches_.size(); ++k)
        {
            const std::string problem = d.patchLoadProblem(patches_[k]);
            if (!problem.empty()) dict.fatal("patches", problem);
            if (std::find(patches_.begin(), patches_.begin() + static_cast<std::ptrdiff_t>(k), patches_[k])
                != patches_.begin() + static_cast<std::ptrdiff_t>(k))
                dict.fatal("patches", "patch '" + patches_[k] + "' is listed twice (its load would count twice)");
        }
        if (dict.found("CofR"))
        {
            const auto c = dict.get<std::vector<double>>("CofR");
            if (c.size() != 2 && c.size() != 3)
                dict.fatal("CofR", "expected (x y) or OpenFOAM's (x y z), found " + std::to_string(c.size())
                                       + " numbers");
            cofR_ = {c[0], c[1]};
        }
    }
    const std::string what = isBody ? "body " + body_ : "patches " + joinWords(patches_, " ");
    const std::vector<std::string> cols = {"total_x", "total_y", "total_z", "pressure_x", "pressure_y", "pressure_z",
                                           "viscous_x", "viscous_y", "viscous_z"};
    forces_ = &addTable("forces.dat", {"Forces of the fluid on " + what + " [N/m]"}, cols);
    moment_ = &addTable("moment.dat", {"Moment of the fluid on " + what
                                           + (isBody ? std::string(" about its centre of mass")
                                                     : " about CofR (" + formatNumber(cofR_[0]) + " "
                                                           + formatNumber(cofR_[1]) + ")")
                                           + " [N m/m]"},
                        cols);
    if (!isBody) return;
    state_ = &addTable("bodyState.dat",
                       {"Motion of body " + body_ + ": centre of mass [m], rotation since t = 0 [rad], velocity "
                        "[m/s, rad/s] (free bodies: half step), acceleration [m/s^2, rad/s^2]"},
                       {"x", "y", "theta", "u", "v", "omega", "ax", "ay", "alpha"});
}

void Forces::samplePatches(const SolverData& d)
{
    // at a saved time (probeParticles) or before the first step: no load
    if (!d.havePatchLoads)
    {
        const std::vector<double> none(9, std::numeric_limits<double>::quiet_NaN());
        if (d.patchLoads.empty())   // post-processing: the loads are never computed
        {
            forces_->writeRow(d.info.time, none);
            moment_->writeRow(d.info.time, none);
        }
        return;
    }
    double px = 0, py = 0, vx = 0, vy = 0, mp = 0, mv = 0;
    for (const auto& pn : patches_)
        for (const auto& l : d.patchLoads)
        {
            if (l.name != pn) continue;
            px += l.forcePressure[0]; py += l.forcePressure[1];
            vx += l.forceViscous[0]; vy += l.forceViscous[1];
            // about CofR: M_C = M_O - C x F
            mp += l.momentPressure - (cofR_[0] * l.forcePressure[1] - cofR_[1] * l.forcePressure[0]);
            mv += l.momentViscous - (cofR_[0] * l.forceViscous[1] - cofR_[1] * l.forceViscous[0]);
        }
    forces_->writeRow(d.info.time, {px + vx, py + vy, 0.0, px, py, 0.0, vx, vy, 0.0});
    moment_->writeRow(d.info.time, {0.0, 0.0, mp + mv, 0.0, 0.0, mp, 0.0, 0.0, mv});
}

void Forces::sample(const SolverData& d)
{
    if (!patches_.empty()) return samplePatches(d);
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
