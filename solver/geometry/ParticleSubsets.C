#include "ParticleSubsets.H"

#include "ControlDict.H"
#include "Error.H"
#include "Log.H"
#include "TimeDirs.H"

#include <cmath>
#include <sstream>
#include <cstring>
#include <map>
#include <type_traits>

namespace sph
{

double particleSpacing(const ArgList& args, const SphSchemes& schemes)
{
    if (!args.found("dx")) return schemes.dx;
    const double dx = args.getOrDefault<double>("dx", 0.0);
    if (!(dx > 0.0) || !std::isfinite(dx))
        throw UsageError("-dx " + args.get("dx") + ": the particle spacing must be a positive number");
    return dx;
}

std::filesystem::path initialStateFile(const std::filesystem::path& caseDir)
{
    return caseDir / timeName(ControlDict::readStartTime(caseDir)) / "particles.h5";
}

KeptParticles keepParticles(const std::filesystem::path& stateFile, bool fluid, double dx)
{
    KeptParticles kept;
    if (!std::filesystem::exists(stateFile)) return kept;
    ParticleSet old;
    readState(stateFile, old, kept.info);
    kept.particles = selectFluid(old, fluid);
    if (kept.particles.size() == 0) return kept;
    Info << "Keeping " << kept.particles.size() << (fluid ? " fluid" : " wall/body") << " particles of "
         << stateFile.string() << '\n';
    if (!sameParticleSpacing(kept.info.dx, dx))
    {
        std::ostringstream os;
        if (fluid)
            os << stateFile.string() << ": its fluid particles were seeded with dx = " << kept.info.dx
               << ", the walls now have dx = " << dx << "; rerun seedParticles";
        else
            os << stateFile.string() << ": its wall particles were made with dx = " << kept.info.dx
               << ", the fluid now has dx = " << dx << "; rerun makeBoundaryParticles";
        warning(os.str());
    }
    return kept;
}

StateInfo initialStateInfo(const std::filesystem::path& caseDir, double dx, double h,
                           const std::vector<std::string>& phaseNames)
{
    StateInfo info;
    info.time = ControlDict::readStartTime(caseDir);
    info.step = 0;
    info.dt = 0.0;
    info.dx = dx;
    info.h = h;
    info.phaseNames = phaseNames;
    return info;
}

ParticleSet subset(const ParticleSet& p, const std::vector<std::size_t>& keep)
{
    ParticleSet out;
    out.forEachReal([&](const char* name, std::vector<double>& dst) {
        p.forEachReal([&](const char* pname, const std::vector<double>& src) {
            if (std::strcmp(name, pname) != 0) return;
            dst.reserve(keep.size());
            for (const auto k : keep) dst.push_back(src[k]);
        });
    });
    out.forEachInt([&](const char* name, auto& dst) {
        p.forEachInt([&](const char* pname, const auto& src) {
            if (std::strcmp(name, pname) != 0) return;
            using T = typename std::remove_reference_t<decltype(dst)>::value_type;
            dst.reserve(keep.size());
            for (const auto k : keep) dst.push_back(static_cast<T>(src[k]));
        });
    });
    return out;
}

ParticleSet selectFluid(const ParticleSet& p, bool fluid)
{
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.isFluid(i) == fluid) keep.push_back(i);
    return subset(p, keep);
}

ParticleSet assemble(const ParticleSet& fluid, const ParticleSet& walls)
{
    ParticleSet all = fluid;
    all.append(walls);
    for (std::size_t i = 0; i < all.size(); ++i) all.id[i] = static_cast<std::int64_t>(i);
    return all;
}

std::vector<std::size_t> closerThan(const ParticleSet& a, const ParticleSet& b, double distance)
{
    std::vector<std::size_t> hits;
    if (a.size() == 0 || b.size() == 0 || !(distance > 0.0)) return hits;
    auto cell = [distance](double v) { return static_cast<long>(std::floor(v / distance)); };
    std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
    for (std::size_t j = 0; j < b.size(); ++j) grid[{cell(b.x[j]), cell(b.y[j])}].push_back(j);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const long ci = cell(a.x[i]), cj = cell(a.y[i]);
        bool close = false;
        for (long di = -1; di <= 1 && !close; ++di)
            for (long dj = -1; dj <= 1 && !close; ++dj)
            {
                const auto it = grid.find({ci + di, cj + dj});
                if (it == grid.end()) continue;
                for (const auto j : it->second)
                    if (std::hypot(a.x[i] - b.x[j], a.y[i] - b.y[j]) < distance) { close = true; break; }
            }
        if (close) hits.push_back(i);
    }
    return hits;
}

} // namespace sph
