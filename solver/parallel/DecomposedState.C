#include "DecomposedState.H"

#include "Error.H"
#include "ParticleBuffer.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <regex>
#include <system_error>

namespace sph
{

std::filesystem::path processorDir(const std::filesystem::path& caseDir, std::size_t n)
{
    return caseDir / ("processor" + std::to_string(n));
}

std::vector<std::filesystem::path> processorDirs(const std::filesystem::path& caseDir)
{
    static const std::regex name("processor(0|[1-9][0-9]*)");
    std::map<std::size_t, std::filesystem::path> found;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(caseDir, ec))
    {
        std::smatch m;
        const std::string s = e.path().filename().string();
        if (e.is_directory() && std::regex_match(s, m, name)) found.emplace(std::stoul(m[1].str()), e.path());
    }
    if (ec) throw FatalError(caseDir.string() + ": cannot list the case directory: " + ec.message());
    std::vector<std::filesystem::path> dirs;
    for (const auto& [n, p] : found)
    {
        if (n != dirs.size())
            throw FatalError(caseDir.string() + ": " + p.filename().string() + " but no "
                             + processorDir(caseDir, dirs.size()).filename().string()
                             + " (processor directories are numbered from 0 without gaps; "
                               "decomposeParticles -force decomposes the case again)");
        dirs.push_back(p);
    }
    return dirs;
}

void sortById(ParticleSet& p)
{
    std::vector<std::size_t> perm(p.size());
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
    const auto apply = [&](const char*, auto& a) {
        auto copy = a;
        for (std::size_t i = 0; i < perm.size(); ++i) a[i] = copy[perm[i]];
    };
    p.forEachReal(apply);
    p.forEachInt(apply);
}

namespace
{
bool sameBodies(const std::vector<BodyRestart>& a, const std::vector<BodyRestart>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const auto& p = a[i]; const auto& q = b[i];
        if (p.name != q.name || p.x != q.x || p.y != q.y || p.theta != q.theta || p.u != q.u || p.v != q.v
            || p.omega != q.omega || p.ax != q.ax || p.ay != q.ay || p.alpha != q.alpha)
            return false;
    }
    return true;
}
} // namespace

std::vector<ProcessorState> decomposeState(const ParticleSet& all, const StateInfo& info, const Decomposition& dec)
{
    std::vector<std::vector<std::size_t>> members(dec.size());
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        const int o = dec.owner(all.x[i], all.y[i]);
        if (o < 0)
            throw FatalError("particle id " + std::to_string(all.id[i]) + " at (" + std::to_string(all.x[i]) + ", "
                             + std::to_string(all.y[i]) + ") lies in no subdomain (its position is not a number)");
        members[static_cast<std::size_t>(o)].push_back(i);
    }
    std::vector<ProcessorState> parts(dec.size());
    const std::vector<double> flat = dec.flat();
    for (std::size_t n = 0; n < dec.size(); ++n)
    {
        parts[n].particles = selectParticles(all, members[n]);
        StateInfo& in = parts[n].info;
        in = info;
        in.processor = static_cast<int>(n);
        in.subdomains = flat;
        if (n > 0)
        {
            // sums over particles: processor 0 carries the serial totals
            in.wallWork = 0.0;
            in.wallImpulse[0] = in.wallImpulse[1] = 0.0;
            in.guardImpulse[0] = in.guardImpulse[1] = 0.0;
            in.guardCorrections = 0;
        }
    }
    return parts;
}

ProcessorState reconstructState(const std::vector<ProcessorState>& parts, const std::vector<std::string>& files)
{
    if (parts.empty()) throw FatalError("reconstructState: no processor states");
    if (files.size() != parts.size()) throw FatalError("reconstructState: one file name per processor state");
    const StateInfo& ref = parts[0].info;
    ProcessorState out;
    out.info = ref;
    out.info.processor = -1;
    out.info.subdomains.clear();
    for (std::size_t n = 0; n < parts.size(); ++n)
    {
        const StateInfo& in = parts[n].info;
        const auto bad = [&](const std::string& what) {
            throw FatalError(files[n] + ": " + what + " (" + files[0] + "; decomposeParticles -force and a new run, "
                             + "or the processor directories of one run)");
        };
        if (in.processor != static_cast<int>(n))
            bad(in.processor < 0 ? std::string("not a processor's state (no attribute 'processor')")
                                 : "attribute 'processor' is " + std::to_string(in.processor) + ", not "
                                       + std::to_string(n));
        if (in.subdomains.size() != 4 * parts.size())
            bad("attribute 'nProcessors' is " + std::to_string(in.subdomains.size() / 4) + " but the case has "
                + std::to_string(parts.size()) + " processor directories");
        if (n == 0) continue;
        if (in.time != ref.time || in.step != ref.step) bad("time " + std::to_string(in.time) + ", step "
                                                            + std::to_string(in.step) + " differ from processor 0's");
        if (in.dt != ref.dt || in.dx != ref.dx || in.h != ref.h || in.liquidDepth != ref.liquidDepth)
            bad("dt, dx, h or liquidDepth differ from processor 0's");
        if (in.phaseNames != ref.phaseNames || in.groupNames != ref.groupNames)
            bad("phase or group names differ from processor 0's");
        if (!sameBodies(in.bodies, ref.bodies)) bad("the bodies' states differ from processor 0's");
        if (in.subdomains != ref.subdomains) bad("the subdomains differ from processor 0's");
        out.info.wallWork += in.wallWork;
        for (int c = 0; c < 2; ++c)
        {
            out.info.wallImpulse[c] += in.wallImpulse[c];
            out.info.guardImpulse[c] += in.guardImpulse[c];
        }
        out.info.guardCorrections += in.guardCorrections;
    }
    for (const auto& part : parts) out.particles.append(part.particles);
    sortById(out.particles);
    for (std::size_t i = 1; i < out.particles.size(); ++i)
        if (out.particles.id[i] == out.particles.id[i - 1])
            throw FatalError("particle id " + std::to_string(out.particles.id[i])
                             + " is in more than one processor's state (" + files[0] + " ...)");
    return out;
}

} // namespace sph
