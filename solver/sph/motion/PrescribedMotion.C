#include "PrescribedMotion.H"

#include "Error.H"

#include <algorithm>
#include <cmath>

namespace sph
{

PrescribedMotion PrescribedMotion::read(const std::filesystem::path& caseDir,
                                        const std::vector<std::string>& groupNames)
{
    const auto file = caseDir / "constant" / "motionProperties";
    PrescribedMotion m;
    m.moves_.assign(groupNames.size(), 0);
    if (!std::filesystem::exists(file)) return m;
    return fromDictionary(Dictionary::read(file), groupNames, caseDir);
}

PrescribedMotion PrescribedMotion::fromDictionary(const Dictionary& dict, const std::vector<std::string>& groupNames,
                                                  const std::filesystem::path& caseDir)
{
    PrescribedMotion m;
    m.moves_.assign(groupNames.size(), 0);
    dict.checkKeys({"motion", "bodies"});
    if (!dict.found("motion")) return m;
    return fromMotionDict(dict.subDict("motion"), groupNames, caseDir, true);
}

void PrescribedMotion::readPatches(const Dictionary& d, const std::vector<std::string>& groupNames)
{
    if (d.found("patches"))
    {
        explicitPatches_ = true;
        for (const auto& name : d.get<std::vector<std::string>>("patches"))
        {
            bool found = false;
            for (std::size_t g = 0; g < groupNames.size(); ++g)
                if (groupNames[g] == name) { moves_[g] = 1; found = true; }
            if (!found)
            {
                std::string list;
                for (const auto& gn : groupNames) list += " " + gn;
                d.fatal("patches", "no wall patch '" + name + "'; patches in 0/particles.h5:" + list);
            }
        }
    }
    else
    {
        moves_.assign(groupNames.size(), 1);
    }
}

PrescribedMotion PrescribedMotion::fromMotionDict(const Dictionary& d, const std::vector<std::string>& groupNames,
                                                  const std::filesystem::path& caseDir, bool withPatches)
{
    PrescribedMotion m;
    m.moves_.assign(groupNames.size(), 0);
    if (!withPatches && d.found("patches"))
        d.fatal("patches", "a body's motion moves the body's patches: give 'patches' in the body's dictionary");
    const MotionLaw::Table& laws = MotionLaw::table();
    std::vector<std::string> types = laws.types();
    types.insert(types.begin(), "none");
    const std::string t = d.getChoice("type", types);
    if (t == "none")
    {
        d.checkKeys(laws.keys({"type", "patches"}));   // a law switched off keeps its keys
        return m;
    }
    m.law_ = laws.make(t, d, caseDir);
    m.origin_ = m.law_->origin();
    m.readPatches(d, groupNames);
    return m;
}

void PrescribedMotion::moveOnly(const std::vector<char>& groups)
{
    moves_ = groups;
    explicitPatches_ = true;
}

void PrescribedMotion::exclude(const std::vector<char>& groups, const std::vector<std::string>& groupNames)
{
    for (std::size_t g = 0; g < groups.size() && g < moves_.size(); ++g)
    {
        if (!groups[g] || !moves_[g]) continue;
        if (explicitPatches_)
            throw FatalError("constant/motionProperties: motion: patch '" + (g < groupNames.size() ? groupNames[g] : "?")
                             + "' belongs to a body of 'bodies': remove it from motion's patches");
        moves_[g] = 0;
    }
}

RigidMap PrescribedMotion::frameAt(double t) const
{
    RigidMap m;
    m.o = m.c = origin_;
    if (!active()) return m;
    const RigidState s = state(t), s0 = state(0.0);
    m.cosT = std::cos(s.theta - s0.theta);
    m.sinT = std::sin(s.theta - s0.theta);
    m.c = {origin_[0] + s.X[0] - s0.X[0], origin_[1] + s.X[1] - s0.X[1]};
    return m;
}

void PrescribedMotion::setKinematics(SolverData& d, double t) const
{
    if (!active()) return;
    auto& P = d.p;
    const RigidState s = state(t), s0 = state(0.0);
    // centre of rotation now: origin moved by X(t) - X(0)
    const double cx = origin_[0] + s.X[0] - s0.X[0], cy = origin_[1] + s.X[1] - s0.X[1];
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i) || !moves(P.group[i])) continue;
        const double rx = P.x[i] - cx, ry = P.y[i] - cy;
        // v = V + omega z x r ; a = A + alpha z x r - omega^2 r
        P.u[i] = s.V[0] - s.omega * ry;
        P.v[i] = s.V[1] + s.omega * rx;
        P.ax[i] = s.A[0] - s.alpha * ry - s.omega * s.omega * rx;
        P.ay[i] = s.A[1] + s.alpha * rx - s.omega * s.omega * ry;
    }
}

void PrescribedMotion::advance(SolverData& d, double t, double dt) const
{
    if (!active()) return;
    auto& P = d.p;
    const RigidState a = state(t), b = state(t + dt), s0 = state(0.0);
    const double cax = origin_[0] + a.X[0] - s0.X[0], cay = origin_[1] + a.X[1] - s0.X[1];
    const double cbx = origin_[0] + b.X[0] - s0.X[0], cby = origin_[1] + b.X[1] - s0.X[1];
    const double dth = b.theta - a.theta;
    const double c = std::cos(dth), s = std::sin(dth);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i) || !moves(P.group[i])) continue;
        double rx = P.x[i] - cax, ry = P.y[i] - cay;
        P.x[i] = cbx + c * rx - s * ry;
        P.y[i] = cby + s * rx + c * ry;
        rx = P.wx[i] - cax; ry = P.wy[i] - cay;
        P.wx[i] = cbx + c * rx - s * ry;
        P.wy[i] = cby + s * rx + c * ry;
        const double nx = P.nx[i], ny = P.ny[i];
        P.nx[i] = c * nx - s * ny;
        P.ny[i] = s * nx + c * ny;
    }
    setKinematics(d, t + dt);
}

} // namespace sph
