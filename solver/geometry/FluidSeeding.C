#include "FluidSeeding.H"

#include "Error.H"
#include "CaseGeometry.H"
#include "LatticeSeeder.H"
#include "PolygonRegion.H"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>

namespace sph
{

namespace
{

struct Region
{
    std::string name, surface;
    int phase = 0;
    const Dictionary* dict = nullptr;
    std::optional<PolygonRegion> polygon;
    std::vector<Vector2> points;
};

//- One region of the regions dictionary with its lattice points
Region readRegion(const Dictionary& regionsDict, const std::string& name, const GmshGeometry& geometry,
                  const PhaseProperties& phases, double dx, const std::optional<Vector2>& defaultOrigin)
{
    if (!regionsDict.isDict(name))
        regionsDict.fatal(name, "expected a region sub-dictionary { surface ...; phase ...; }");
    const Dictionary& rd = regionsDict.subDict(name);
    rd.checkKeys({"surface", "phase", "freeSurface", "latticeOrigin"});
    Region r;
    r.name = name;
    r.dict = &rd;
    r.surface = rd.getOrDefault<std::string>("surface", name);
    const std::string phaseName = rd.getOrDefault<std::string>("phase", name);
    try
    {
        r.phase = phases.index(phaseName);
    }
    catch (const FatalError& e)
    {
        rd.fatal("phase", e.what());
    }
    try
    {
        r.polygon.emplace(geometry.surface(r.surface));
    }
    catch (const FatalError& e)
    {
        rd.fatal("surface", e.what());
    }
    // a bow-tie outline: the even-odd fill would seed its lobes without a word
    // (before 2026-12-24); gmsh could not mesh such a surface either
    for (const auto& loop : r.polygon->loops())
        if (const auto x = selfCrossing(loop))
        {
            char buf[96];
            std::snprintf(buf, sizeof buf, "(%g %g)", (*x)[0], (*x)[1]);
            rd.fatal("surface", "the outline of physical surface '" + r.surface + "' of "
                                    + geometry.file().string() + " crosses itself at " + buf
                                    + ": fix its curve loop (a self-intersecting loop is not a region)");
        }
    const std::optional<Vector2> origin =
        rd.found("latticeOrigin") ? std::optional<Vector2>(rd.get<Vector2>("latticeOrigin")) : defaultOrigin;
    r.points = seedLattice(*r.polygon, dx, origin);
    if (r.points.empty())
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", dx);
        rd.fatal("surface", "no lattice node falls inside physical surface '" + r.surface
                 + "' (particle spacing " + buf + " too large for it?)");
    }
    return r;
}

//- FatalError if a particle of one region lies inside the surface of another
void checkNoOverlap(const std::vector<Region>& regions, const Dictionary& regionsDict)
{
    for (std::size_t a = 0; a < regions.size(); ++a)
        for (std::size_t b = 0; b < regions.size(); ++b)
        {
            if (a == b) continue;
            std::size_t n = 0;
            for (const auto& p : regions[a].points) n += regions[b].polygon->contains(p);
            if (n > 0)
                regionsDict.fatal(regions[a].name, "regions '" + regions[a].name + "' and '" + regions[b].name
                                  + "' overlap: " + std::to_string(n) + " particles of '" + regions[a].name
                                  + "' lie inside physical surface '" + regions[b].surface
                                  + "'; the surfaces of two regions must not overlap");
        }
}

//- The regions' hydrostatic columns: the weight above a point
class WeightAbove
{
public:
    WeightAbove(const std::vector<Region>& regions, const PhaseProperties& phases, double gz)
    :
        regions_(regions),
        phases_(phases),
        gz_(gz)
    {
        for (const auto& r : regions)
            tops_.push_back(r.dict->found("freeSurface") ? std::optional<double>(r.dict->get<double>("freeSurface"))
                                                         : std::nullopt);
    }

    //- The freeSurface of region q, if given
    const std::optional<double>& top(std::size_t q) const { return tops_[q]; }

    //- gz * sum_R rho0_R * (length of R's inside intervals above y on the line x)
    double operator()(double x, double y, std::size_t own) const
    {
        double w = 0.0;
        for (std::size_t q = 0; q < regions_.size(); ++q)
        {
            const double rg = phases_[std::size_t(regions_[q].phase)].rho0 * gz_;
            if (tops_[q])
            {
                // filled from below up to freeSurface where the line meets the region;
                // its own particles above freeSurface get p < chi (linear, as given)
                if (q == own || (*tops_[q] > y && !regions_[q].polygon->verticalCrossings(x).empty()))
                    w += rg * (*tops_[q] - y);
                continue;
            }
            const auto ys = regions_[q].polygon->verticalCrossings(x);
            for (std::size_t k = 0; k + 1 < ys.size(); k += 2)
                if (ys[k + 1] > y) w += rg * (ys[k + 1] - std::max(ys[k], y));
        }
        return w;
    }

private:
    const std::vector<Region>& regions_;
    const PhaseProperties& phases_;
    double gz_;
    std::vector<std::optional<double>> tops_;
};

//- The particles of region ri appended to fluid, with their hydrostatic
//  state; returns the region's summary
SeedRegionSummary seedRegion(const std::vector<Region>& regions, std::size_t ri, const PhaseProperties& phases,
                             const WeightAbove& weightAbove, bool hydrostatic, double dx, ParticleSet& fluid)
{
    const auto& r = regions[ri];
    const Phase& ph = phases[std::size_t(r.phase)];
    SeedRegionSummary s;
    s.name = r.name;
    s.surface = r.surface;
    s.phase = ph.name;
    s.freeSurface = weightAbove.top(ri) ? *weightAbove.top(ri) : r.polygon->bounds().max[1];
    s.surfaceArea = r.polygon->area();
    for (const auto& p : r.points)
    {
        const double pressure = hydrostatic ? ph.chi + weightAbove(p[0], p[1], ri) : ph.chi;
        const double rho = hydrostatic ? ph.density(pressure) : ph.rho0;
        const double m = rho * dx * dx;
        const std::size_t i = fluid.push(p[0], p[1], m, rho, ParticleKind::fluid, r.phase);
        fluid.p[i] = pressure;
        s.mass += m;
    }
    s.nParticles = r.points.size();
    s.latticeArea = double(s.nParticles) * dx * dx;
    return s;
}

} // namespace


FluidSeedResult seedFluid(const Dictionary& seedDict, const std::filesystem::path& caseDir,
                          const PhaseProperties& phases, const Vector2& gravity, double dx, bool verbose)
{
    seedDict.checkKeys({"geometry", "regions", "hydrostatic", "latticeOrigin"});
    const bool hydrostatic = seedDict.getOrDefault<bool>("hydrostatic", true);
    const std::optional<Vector2> defaultOrigin =
        seedDict.found("latticeOrigin") ? std::optional<Vector2>(seedDict.get<Vector2>("latticeOrigin")) : std::nullopt;
    const Dictionary& regionsDict = seedDict.subDict("regions");
    const std::vector<std::string> names = regionsDict.keys();
    if (names.empty()) regionsDict.fatal("", "no regions: give one sub-dictionary per region, e.g. water { surface water; phase water; }");

    const GmshGeometry geometry = readCaseGeometry(seedDict, caseDir, dx, verbose);

    // 1. lattice points of every region
    std::vector<Region> regions;
    for (const auto& name : names)
        regions.push_back(readRegion(regionsDict, name, geometry, phases, dx, defaultOrigin));

    // 2. regions must not overlap
    checkNoOverlap(regions, regionsDict);

    // 3. the liquid's depth, for a sound speed from it
    FluidSeedResult res;
    double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
    for (const auto& r : regions)
    {
        if (r.phase != phases.liquid()) continue;
        bottom = std::min(bottom, r.polygon->bounds().min[1]);
        top = std::max(top, r.dict->found("freeSurface") ? r.dict->get<double>("freeSurface")
                                                         : r.polygon->bounds().max[1]);
    }
    res.liquidDepth = top > bottom ? top - bottom : 0.0;
    res.phases = phases;
    res.phases.resolveSoundSpeeds(res.liquidDepth, gravity, "the seeded regions (" + seedDict.file() + ")");

    // 4. particles with their hydrostatic state: the weight of the column above
    const WeightAbove weightAbove(regions, res.phases, -gravity[1]);
    for (std::size_t ri = 0; ri < regions.size(); ++ri)
        res.regions.push_back(seedRegion(regions, ri, res.phases, weightAbove, hydrostatic, dx, res.fluid));
    return res;
}


void FluidSeedResult::print(std::ostream& os, double dx) const
{
    char line[512];
    std::snprintf(line, sizeof line, "%-14s %-14s %-10s %10s %14s %12s %12s %8s\n", "region", "surface", "phase",
                  "particles", "mass [kg/m]", "area [m2]", "N dx^2 [m2]", "ratio");
    os << line;
    std::size_t n = 0;
    double mass = 0.0;
    for (const auto& r : regions)
    {
        std::snprintf(line, sizeof line, "%-14s %-14s %-10s %10zu %14.6g %12.6g %12.6g %8.4f\n", r.name.c_str(),
                      r.surface.c_str(), r.phase.c_str(), r.nParticles, r.mass, r.surfaceArea, r.latticeArea,
                      r.surfaceArea > 0.0 ? r.latticeArea / r.surfaceArea : 0.0);
        os << line;
        n += r.nParticles;
        mass += r.mass;
    }
    std::snprintf(line, sizeof line, "%-41s %10zu %14.6g   (dx = %g)\n", "total", n, mass, dx);
    os << line;
}

} // namespace sph
