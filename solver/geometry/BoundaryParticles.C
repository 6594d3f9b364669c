#include "BoundaryParticles.H"

#include "NumberFormat.H"

#include "CaseGeometry.H"
#include "Error.H"
#include "ParticleSubsets.H"
#include "WallLayerGenerator.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

namespace sph
{

namespace
{

//- The settings of one patch (name, curves, type, fluidSide, layers, phase)
BoundaryPatchSummary readPatch(const Dictionary& pd, const std::string& name, const PhaseProperties& phases,
                               int defaultLayers)
{
    BoundaryPatchSummary s;
    s.name = name;
    if (!pd.found("curves")) pd.fatal("curves", "missing: the physical curves of the patch, e.g. curves (walls);");
    const std::string raw = pd.rawValue("curves");
    s.curves = raw.find('(') != std::string::npos ? pd.get<std::vector<std::string>>("curves")
                                                  : std::vector<std::string>{pd.get<std::string>("curves")};
    if (s.curves.empty()) pd.fatal("curves", "empty list: name at least one physical curve");
    s.type = pd.getChoice("type", {"wall", "body"});
    s.fluidSide = pd.getChoice("fluidSide", fluidSideNames());
    s.nLayers = pd.getOrDefaultInRange<int>("layers", defaultLayers, 1, 100);
    s.phase = pd.getOrDefault<std::string>("phase", phases[0].name);
    return s;
}

//- An unknown phase is reported at the patch's key "phase"
int phaseIndex(const Dictionary& pd, const PhaseProperties& phases, const std::string& phaseName)
{
    int phase = 0;
    try
    {
        phase = phases.index(phaseName);
    }
    catch (const FatalError& e)
    {
        pd.fatal("phase", e.what());
    }
    return phase;
}

//- The polylines of the patch's physical curves (closed ones for fluidSide
//  inside or outside)
std::vector<Polyline> patchLines(const Dictionary& pd, const GmshGeometry& geometry, const BoundaryPatchSummary& s,
                                 FluidSide side)
{
    std::vector<Polyline> lines;
    for (const auto& c : s.curves)
    {
        const std::vector<Polyline>* l = nullptr;
        try
        {
            l = &geometry.curve(c);
        }
        catch (const FatalError& e)
        {
            pd.fatal("curves", e.what());
        }
        for (const auto& pl : *l)
        {
            if ((side == FluidSide::inside || side == FluidSide::outside) && !pl.closed)
                pd.fatal("fluidSide", "'" + s.fluidSide + "' needs closed curves, but physical curve '" + c
                         + "' is open; use fluidSide left or right (relative to the curve's direction)");
            lines.push_back(pl);
        }
    }
    return lines;
}

//- A patch spanning less than 2 dx each way (a tank smaller than the spacing, an obstacle
//  that would be one particle) cannot be resolved: a FatalError naming the sizes (before
//  2026-12-17 it was made silently)
void checkResolvable(const Dictionary& pd, const std::vector<Polyline>& lines, double dx)
{
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& l : lines)
        for (const auto& q : l.points)
        {
            x0 = std::min(x0, q[0]); x1 = std::max(x1, q[0]);
            y0 = std::min(y0, q[1]); y1 = std::max(y1, q[1]);
        }
    if (x1 < x0 || std::max(x1 - x0, y1 - y0) >= 2.0 * dx) return;
    pd.fatal("curves", "the patch spans " + formatNumber(x1 - x0) + " x " + formatNumber(y1 - y0)
                       + " m, less than 2 dx (dx " + formatNumber(dx) + " m) each way: it cannot be resolved "
                         "with this particle spacing; refine particleSpacing or enlarge the geometry");
}

//- The wall particles of patch (group) ip at rest: rho0, chi; counts them
//  per layer in s
ParticleSet patchParticles(const std::vector<WallParticle>& wp, const Phase& ph, int phase, double dx, std::size_t ip,
                           BoundaryPatchSummary& s)
{
    const ParticleKind kind = s.type == "wall" ? ParticleKind::wall : ParticleKind::body;
    ParticleSet ps;
    s.perLayer.assign(std::size_t(s.nLayers), 0);
    for (const auto& w : wp)
    {
        const std::size_t i = ps.push(w.position[0], w.position[1], ph.rho0 * dx * dx, ph.rho0, kind, phase);
        ps.p[i] = ph.chi;
        ps.nx[i] = w.normal[0];
        ps.ny[i] = w.normal[1];
        ps.wx[i] = w.foot[0];
        ps.wy[i] = w.foot[1];
        ps.layer[i] = w.layer;
        ps.group[i] = static_cast<std::int32_t>(ip);
        s.perLayer[std::size_t(w.layer)]++;
    }
    s.nParticles = ps.size();
    return ps;
}

//- All patches' particles in one set (ids 0..N-1), counting the particles
//  closer than dx/2 to another patch's
void joinPatches(const std::vector<ParticleSet>& perPatch, double dx, BoundaryResult& res)
{
    for (std::size_t a = 0; a < perPatch.size(); ++a)
    {
        for (std::size_t b = a + 1; b < perPatch.size(); ++b)
            res.nCrossPatchClose += closerThan(perPatch[a], perPatch[b], 0.5 * dx).size();
        res.walls.append(perPatch[a]);
    }
    for (std::size_t i = 0; i < res.walls.size(); ++i) res.walls.id[i] = static_cast<std::int64_t>(i);
}

} // namespace


BoundaryResult makeBoundary(const Dictionary& dict, const std::filesystem::path& caseDir,
                            const PhaseProperties& phases, double dx, double h, bool verbose)
{
    dict.checkKeys({"geometry", "patches"});
    const Dictionary& patchesDict = dict.subDict("patches");
    const std::vector<std::string> names = patchesDict.keys();
    if (names.empty())
        patchesDict.fatal("", "no patches: give one sub-dictionary per patch, e.g. "
                              "tank { curves (walls); type wall; fluidSide inside; }");

    const GmshGeometry geometry = readCaseGeometry(dict, caseDir, dx, verbose);
    const int defaultLayers = std::max(1, static_cast<int>(std::ceil(2.0 * h / dx - 1e-9)));

    BoundaryResult res;
    std::vector<ParticleSet> perPatch;
    for (std::size_t ip = 0; ip < names.size(); ++ip)
    {
        const std::string& name = names[ip];
        if (!patchesDict.isDict(name))
            patchesDict.fatal(name, "expected a patch sub-dictionary { curves (...); type wall; fluidSide inside; }");
        const Dictionary& pd = patchesDict.subDict(name);
        pd.checkKeys({"curves", "type", "fluidSide", "layers", "phase"});

        BoundaryPatchSummary s = readPatch(pd, name, phases, defaultLayers);
        const int phase = phaseIndex(pd, phases, s.phase);
        const FluidSide side = fluidSideFromName(s.fluidSide);
        const std::vector<Polyline> lines = patchLines(pd, geometry, s, side);
        checkResolvable(pd, lines, dx);

        const auto wp = WallLayerGenerator(dx, s.nLayers).generate(lines, side);
        if (wp.empty()) pd.fatal("curves", "no particle could be placed on the solid side of the curves");

        perPatch.push_back(patchParticles(wp, phases[std::size_t(phase)], phase, dx, ip, s));
        res.groupNames.push_back(name);
        res.patches.push_back(s);
    }

    joinPatches(perPatch, dx, res);
    return res;
}


void BoundaryResult::print(std::ostream& os) const
{
    char line[512];
    std::snprintf(line, sizeof line, "%-14s %-5s %-8s %-10s %7s %10s   %s\n", "patch", "type", "side", "phase",
                  "layers", "particles", "per layer (0 = next to the fluid)");
    os << line;
    std::size_t n = 0;
    for (const auto& p : patches)
    {
        std::string per;
        for (const auto k : p.perLayer)
        {
            if (!per.empty()) per += ' ';
            per += std::to_string(k);
        }
        std::snprintf(line, sizeof line, "%-14s %-5s %-8s %-10s %7d %10zu   %s\n", p.name.c_str(), p.type.c_str(),
                      p.fluidSide.c_str(), p.phase.c_str(), p.nLayers, p.nParticles, per.c_str());
        os << line;
        n += p.nParticles;
    }
    std::snprintf(line, sizeof line, "%-49s %10zu\n", "total", n);
    os << line;
}

} // namespace sph
