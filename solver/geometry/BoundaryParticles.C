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

//- One patch before its particles are made: its settings, curves and candidates
struct PatchCandidates
{
    BoundaryPatchSummary summary;
    int phase = 0;
    FluidSide side = FluidSide::inside;
    std::vector<Polyline> lines;
    std::vector<WallParticle> wp;
};

//- The pieces (at most dx/8 long) of all patches' curves that face the fluid
//  on at least one side, as two-point polylines
std::vector<Polyline> exposedPieces(const std::vector<PatchCandidates>& patches, const SolidRegions& solid, double dx)
{
    std::vector<Polyline> pieces;
    const double eps = 0.05 * dx;
    for (const auto& pc : patches)
        for (const auto& l : pc.lines)
            for (std::size_t sgi = 0; sgi < l.nSegments(); ++sgi)
            {
                const Vector2 a = l.segmentStart(sgi), b = l.segmentEnd(sgi);
                const double len = norm(b - a);
                if (len <= 0) continue;
                const Vector2 nu = leftNormal((1.0 / len) * (b - a));
                const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / (0.125 * dx))));
                for (std::size_t k = 0; k < n; ++k)
                {
                    const Vector2 p0 = a + (double(k) / double(n)) * (b - a);
                    const Vector2 p1 = a + (double(k + 1) / double(n)) * (b - a);
                    const Vector2 m = 0.5 * (p0 + p1);
                    if (solid.contains(m + eps * nu) && solid.contains(m - eps * nu)) continue;
                    Polyline piece;
                    piece.points = {p0, p1};
                    pieces.push_back(std::move(piece));
                }
            }
    return pieces;
}

//- Buried candidates (their face looks into the solid of a closed patch)
//  take the nearest exposed curve point as their foot, or are dropped when
//  that is farther than the patch's layers (see BoundaryParticles.H)
void settleBuried(std::vector<PatchCandidates>& patches, const SolidRegions& solid, double dx, BoundaryResult& res)
{
    if (solid.empty()) return;
    const double eps = 0.25 * dx;
    const auto buried = [&](const WallParticle& w) { return solid.contains(w.foot + eps * w.normal); };
    bool any = false;
    for (const auto& pc : patches)
        for (const auto& w : pc.wp) any = any || buried(w);
    if (!any) return;
    const SegmentIndex index(exposedPieces(patches, solid, dx), dx);
    for (auto& pc : patches)
    {
        const int nLayers = pc.summary.nLayers;
        std::vector<WallParticle> kept;
        kept.reserve(pc.wp.size());
        for (const auto& w : pc.wp)
        {
            if (!buried(w)) { kept.push_back(w); continue; }
            const auto hit = index.closestWithin(w.position, nLayers * dx * (1 + 1e-9));
            if (!hit.found() || hit.distance <= 1e-12 * dx)
            {
                ++res.nBuriedDropped;
                continue;
            }
            WallParticle m = w;
            m.foot = hit.point;
            m.normal = (1.0 / hit.distance) * (hit.point - w.position);
            m.layer = std::min(nLayers - 1, static_cast<int>(std::floor(hit.distance / dx + 1e-9)));
            kept.push_back(m);
            ++res.nBuriedMoved;
        }
        pc.wp = std::move(kept);
    }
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
    std::vector<PatchCandidates> candidates;
    for (std::size_t ip = 0; ip < names.size(); ++ip)
    {
        const std::string& name = names[ip];
        if (!patchesDict.isDict(name))
            patchesDict.fatal(name, "expected a patch sub-dictionary { curves (...); type wall; fluidSide inside; }");
        const Dictionary& pd = patchesDict.subDict(name);
        pd.checkKeys({"curves", "type", "fluidSide", "layers", "phase"});

        PatchCandidates pc;
        pc.summary = readPatch(pd, name, phases, defaultLayers);
        pc.phase = phaseIndex(pd, phases, pc.summary.phase);
        pc.side = fluidSideFromName(pc.summary.fluidSide);
        pc.lines = patchLines(pd, geometry, pc.summary, pc.side);
        checkResolvable(pd, pc.lines, dx);

        pc.wp = WallLayerGenerator(dx, pc.summary.nLayers).generate(pc.lines, pc.side);
        if (pc.wp.empty()) pd.fatal("curves", "no particle could be placed on the solid side of the curves");
        if (pc.side == FluidSide::inside || pc.side == FluidSide::outside)
            res.solid.add(pc.lines, pc.side == FluidSide::outside);
        candidates.push_back(std::move(pc));
    }
    settleBuried(candidates, res.solid, dx, res);
    for (std::size_t ip = 0; ip < candidates.size(); ++ip)
        if (candidates[ip].wp.empty())
            patchesDict.subDict(names[ip]).fatal("curves", "no particle is left on the solid side of the curves: "
                                                         "every face looks into another patch's solid");

    std::vector<ParticleSet> perPatch;
    for (std::size_t ip = 0; ip < candidates.size(); ++ip)
    {
        auto& pc = candidates[ip];
        perPatch.push_back(patchParticles(pc.wp, phases[std::size_t(pc.phase)], pc.phase, dx, ip, pc.summary));
        res.groupNames.push_back(pc.summary.name);
        res.patches.push_back(pc.summary);
    }

    joinPatches(perPatch, dx, res);
    return res;
}


void SolidRegions::add(std::vector<Polyline> loops, bool solidInside)
{
    (solidInside ? obstacles_ : tanks_).emplace_back(std::move(loops));
}

bool SolidRegions::contains(const Vector2& p) const
{
    for (const auto& o : obstacles_)
        if (o.contains(p)) return true;
    if (tanks_.empty()) return false;
    for (const auto& t : tanks_)
        if (t.contains(p)) return false;
    return true;   // outside every tank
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
