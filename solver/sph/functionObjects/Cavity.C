#include "Cavity.H"

#include "NumberFormat.H"

#include "Error.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace sph
{
namespace
{

//- Root of member k, halving the path on the way (union-find)
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t k)
{
    while (parent[k] != k)
    {
        parent[k] = parent[parent[k]];
        k = parent[k];
    }
    return k;
}

//- Sums over the particles of one cluster
struct ClusterSums
{
    std::size_t n = 0;
    double volume = 0.0, pressure = 0.0, x = 0.0, y = 0.0;
    double yMax = -std::numeric_limits<double>::infinity();
};

} // namespace


Cavity::Cavity(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"phase", "openAbove", "minParticles", "maxCavities"})
{
    if (d.phases.size() < 2)
    {
        const std::string ph = d.phases.size() == 1 ? " (" + d.phases[0].name + ")" : std::string();
        dict.fatal("phase", "a cavity is a region of a light phase (air) enclosed by the liquid, but "
                            "constant/phaseProperties has " + std::to_string(d.phases.size()) + " phase" + ph
                            + ": the cavity function object needs a two-phase case");
    }
    int lightest = 0;
    for (std::size_t i = 1; i < d.phases.size(); ++i)
        if (d.phases[i].rho0 < d.phases[static_cast<std::size_t>(lightest)].rho0) lightest = static_cast<int>(i);
    phase_ = readPhase(dict, d, lightest);
    const Phase& ph = d.phases[static_cast<std::size_t>(phase_)];
    const Phase& liquid = d.phases[static_cast<std::size_t>(d.phases.liquid())];
    if (ph.rho0 >= liquid.rho0)
        dict.fatal("phase", "'" + ph.name + "' is the densest phase (rho0 " + shortNumber(ph.rho0)
                            + "); cavities are regions of a lighter phase, e.g. '"
                            + d.phases[static_cast<std::size_t>(lightest)].name + "' (the default)");
    fixedOpenAbove_ = dict.found("openAbove");
    if (fixedOpenAbove_) openAbove_ = dict.getInRange<double>("openAbove", -1e9, 1e9);
    minParticles_ = static_cast<std::size_t>(dict.getOrDefaultInRange<int>("minParticles", 3, 1, 1'000'000'000));
    maxCavities_ = static_cast<std::size_t>(dict.getOrDefaultInRange<int>("maxCavities", 4, 0, 1000));

    const SamplingScales sc = SamplingScales::of(d);
    const std::string open = fixedOpenAbove_ ? "y >= " + shortNumber(openAbove_) + " m (openAbove)"
                                             : "y >= the topmost " + ph.name + " particle's y - 2h";
    std::vector<std::string> columns = {"cavities", "volume"};
    for (std::size_t k = 1; k <= maxCavities_; ++k)
        for (const char* c : {"volume_", "p_", "x_", "y_"}) columns.push_back(c + std::to_string(k));
    table_ = &addTable(
        "cavity.dat",
        {"Closed cavities of phase " + ph.name + ": clusters of its particles, two connected when closer than the "
             + "kernel support 2h = " + shortNumber(sc.support) + " m,",
         "of at least " + std::to_string(minParticles_) + " particles and with none at " + open
             + " (those are open: the atmosphere).",
         "cavities: their number; volume: their total volume [m^2 per m depth]; per cavity, largest first: volume "
         "sum m/rho, p volume-weighted mean pressure [Pa], x y volume-weighted centroid [m]; nan: no such cavity"},
        columns);
}


void Cavity::writeRow(double time) const
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double total = 0.0;
    for (const auto& c : cavities_) total += c.volume;
    std::vector<double> row = {static_cast<double>(cavities_.size()), total};
    for (std::size_t k = 0; k < maxCavities_; ++k)
    {
        if (k < cavities_.size())
        {
            const Region& c = cavities_[k];
            row.insert(row.end(), {c.volume, c.meanPressure, c.centroid[0], c.centroid[1]});
        }
        else row.insert(row.end(), {nan, nan, nan, nan});
    }
    table_->writeRow(time, row);
}

void Cavity::sample(const SolverData& d)
{
    const ParticleSet& p = d.p;
    const SamplingScales sc = SamplingScales::of(d);
    const int ph = phase_;
    search_.build(p, sc.support, sc.dx * sc.dx, [&p, ph](std::size_t i) { return p.isFluid(i) && p.phase[i] == ph; });
    const std::size_t n = search_.size();

    // Clusters: union of every pair closer than the support (each pair once)
    parent_.resize(n);
    size_.assign(n, 1);
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    const auto& xs = search_.x();
    const auto& ys = search_.y();
    for (std::size_t k = 0; k < n; ++k)
        search_.forEachWithin(xs[k], ys[k], [&](std::size_t j, double) {
            if (j <= k) return;
            std::uint32_t a = findRoot(parent_, static_cast<std::uint32_t>(k));
            std::uint32_t b = findRoot(parent_, static_cast<std::uint32_t>(j));
            if (a == b) return;
            if (size_[a] < size_[b]) std::swap(a, b);
            parent_[b] = a;
            size_[a] += size_[b];
        });

    // Per-cluster sums, indexed by root
    std::vector<ClusterSums> sums(n);
    const auto& vol = search_.volume();
    const auto& idx = search_.index();
    for (std::size_t k = 0; k < n; ++k)
    {
        ClusterSums& s = sums[findRoot(parent_, static_cast<std::uint32_t>(k))];
        const double v = vol[k];
        ++s.n;
        s.volume += v;
        s.pressure += v * p.p[idx[k]];
        s.x += v * xs[k];
        s.y += v * ys[k];
        s.yMax = std::max(s.yMax, ys[k]);
    }

    // The open height: given, or 2h below the top of the resolved clusters
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k)
        if (sums[k].n >= minParticles_) top = std::max(top, sums[k].yMax);
    openHeight_ = fixedOpenAbove_ ? openAbove_
                                  : (std::isfinite(top) ? top - sc.support : std::numeric_limits<double>::infinity());

    cavities_.clear();
    for (std::size_t k = 0; k < n; ++k)
    {
        const ClusterSums& s = sums[k];
        if (s.n < minParticles_ || s.yMax >= openHeight_) continue;
        Region r;
        r.volume = s.volume;
        r.meanPressure = s.pressure / s.volume;
        r.centroid = {s.x / s.volume, s.y / s.volume};
        r.nParticles = s.n;
        cavities_.push_back(r);
    }
    // largest first; ties by position, so the order does not depend on the particle order
    std::sort(cavities_.begin(), cavities_.end(), [](const Region& a, const Region& b) {
        if (a.volume != b.volume) return a.volume > b.volume;
        if (a.centroid[0] != b.centroid[0]) return a.centroid[0] < b.centroid[0];
        return a.centroid[1] < b.centroid[1];
    });

    writeRow(d.info.time);
}

} // namespace sph
