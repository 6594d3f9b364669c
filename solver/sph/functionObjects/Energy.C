#include "Energy.H"

#include <limits>

namespace sph
{

Energy::Energy(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {})
{
    std::vector<std::string> phaseNames = d.phases.names();
    if (phaseNames.empty()) phaseNames = d.info.phaseNames;
    std::vector<std::string> cols = {"kinetic", "potential", "total"};
    if (phaseNames.size() > 1)
    {
        nPhases_ = phaseNames.size();
        for (const auto& n : phaseNames)
            for (const char* c : {"kinetic_", "potential_", "total_"}) cols.push_back(c + n);
    }
    values_.assign(cols.size(), 0.0);
    table_ = &addTable("energy.dat",
                       {"Energy of the fluid particles per unit depth [J/m]: kinetic sum 1/2 m |u|^2, "
                        "potential sum m (-g).r (zero at the origin), total = kinetic + potential"},
                       cols);
    momentumTable_ = &addTable("momentum.dat",
                               {"Mass [kg/m], momentum [kg/s] and centre of mass [m] of the fluid particles "
                                "(sloshing: the centre of mass follows the antisymmetric modes)"},
                               {"mass", "momentumX", "momentumY", "xCentre", "yCentre"});
    wallTable_ = &addTable("walls.dat",
                           {"What the walls and bodies give the fluid (their particles' pressure and viscous "
                            "forces): force [N/m] and power [W/m] of the last step (nan on saved times), "
                            "impulse [N s/m] and work [J/m] since t = 0; the wall-penetration guard's impulse "
                            "[N s/m] and particle corrections since t = 0 (fluid momentum - its initial value = "
                            "impulse + guardImpulse + gravity's impulse)"},
                           {"forceX", "forceY", "power", "impulseX", "impulseY", "work", "guardImpulseX",
                            "guardImpulseY", "guardCorrections"});
}


void Energy::sample(const SolverData& d)
{
    const ParticleSet& p = d.p;
    const double gx = d.g[0], gy = d.g[1];
    std::vector<double> ek(nPhases_ + 1, 0.0), ep(nPhases_ + 1, 0.0);
    double mass = 0, px = 0, py = 0, mx = 0, my = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i)) continue;
        const double k = 0.5 * p.m[i] * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
        const double e = -p.m[i] * (gx * p.x[i] + gy * p.y[i]);
        ek[0] += k;
        ep[0] += e;
        mass += p.m[i]; px += p.m[i] * p.u[i]; py += p.m[i] * p.v[i];
        mx += p.m[i] * p.x[i]; my += p.m[i] * p.y[i];
        const auto ph = static_cast<std::size_t>(p.phase[i]);
        if (nPhases_ > 0 && p.phase[i] >= 0 && ph < nPhases_)
        {
            ek[ph + 1] += k;
            ep[ph + 1] += e;
        }
    }
    for (std::size_t j = 0; j <= nPhases_; ++j)
    {
        values_[3 * j] = ek[j];
        values_[3 * j + 1] = ep[j];
        values_[3 * j + 2] = ek[j] + ep[j];
    }
    table_->writeRow(d.info.time, values_);
    momentumTable_->writeRow(d.info.time, {mass, px, py, mass > 0 ? mx / mass : 0.0, mass > 0 ? my / mass : 0.0});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool now = d.haveWallForce;
    wallTable_->writeRow(d.info.time, {now ? d.wallForce[0] : nan, now ? d.wallForce[1] : nan,
                                       now ? d.wallPower : nan, d.info.wallImpulse[0], d.info.wallImpulse[1],
                                       d.info.wallWork, d.info.guardImpulse[0], d.info.guardImpulse[1],
                                       static_cast<double>(d.info.guardCorrections)});
}

} // namespace sph
