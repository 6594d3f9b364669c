#include "Interface.H"

#include "Error.H"
#include "TimeDirs.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

void marchingSquares(const std::vector<double>& f, std::size_t nx, std::size_t ny, double x0, double y0, double s,
                     double iso, std::vector<std::array<double, 4>>& out)
{
    if (nx < 2 || ny < 2) return;
    for (std::size_t j = 0; j + 1 < ny; ++j)
        for (std::size_t i = 0; i + 1 < nx; ++i)
        {
            // corners counter-clockwise from the lower left: 0 (i,j) 1 (i+1,j) 2 (i+1,j+1) 3 (i,j+1)
            const double v[4] = {f[j * nx + i], f[j * nx + i + 1], f[(j + 1) * nx + i + 1], f[(j + 1) * nx + i]};
            if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(v[3])) continue;
            int code = 0;
            for (int k = 0; k < 4; ++k)
                if (v[k] >= iso) code |= 1 << k;
            if (code == 0 || code == 15) continue;
            const double xs[4] = {x0 + static_cast<double>(i) * s, x0 + static_cast<double>(i + 1) * s,
                                  x0 + static_cast<double>(i + 1) * s, x0 + static_cast<double>(i) * s};
            const double ys[4] = {y0 + static_cast<double>(j) * s, y0 + static_cast<double>(j) * s,
                                  y0 + static_cast<double>(j + 1) * s, y0 + static_cast<double>(j + 1) * s};
            // crossing on edge e (corners e, e+1)
            auto point = [&](int e, double& px, double& py) {
                const int a = e, b = (e + 1) % 4;
                const double t = (iso - v[a]) / (v[b] - v[a]);
                px = xs[a] + t * (xs[b] - xs[a]);
                py = ys[a] + t * (ys[b] - ys[a]);
            };
            // edges crossed: those whose two corners differ
            int edges[4], ne = 0;
            for (int e = 0; e < 4; ++e)
                if (((code >> e) & 1) != ((code >> ((e + 1) % 4)) & 1)) edges[ne++] = e;
            auto add = [&](int ea, int eb) {
                std::array<double, 4> seg;
                point(ea, seg[0], seg[1]);
                point(eb, seg[2], seg[3]);
                out.push_back(seg);
            };
            if (ne == 2) { add(edges[0], edges[1]); continue; }
            // saddle (codes 5 and 10): four crossings; the centre decides which
            // corners are connected
            const bool centreIn = 0.25 * (v[0] + v[1] + v[2] + v[3]) >= iso;
            const bool corner0In = (code & 1) != 0;
            if (centreIn == corner0In) { add(0, 1); add(2, 3); }   // corners 1 and 3 cut off
            else { add(3, 0); add(1, 2); }                        // corners 0 and 2 cut off
        }
}


Interface::Interface(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"phase", "spacing"})
{
    phase_ = readPhase(dict, d, std::max(d.phases.liquid(), 0));
    if (dict.found("spacing")) spacing_ = dict.getInRange<double>("spacing", 1e-9, 1e9);
    const std::string ph = d.phases.size() > 0 ? d.phases[static_cast<std::size_t>(phase_)].name : "fluid";
    table_ = &addTable("interface.dat",
                       {"Contour 0.5 of the volume fraction (two phases) or colour (one phase) of " + ph
                        + ": length [m] and number of segments; the lines are VTK/" + name + ".vtp.series"},
                       {"length", "segments"});
}


void Interface::sample(const SolverData& d)
{
    const ParticleSet& p = d.p;
    const SamplingScales sc = SamplingScales::of(d);
    const double s = spacing_ > 0.0 ? spacing_ : 0.5 * sc.dx;
    // more than one phase among the fluid particles?
    int first = -1;
    bool multi = false;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i)) continue;
        if (first < 0) first = p.phase[i];
        else if (p.phase[i] != first) { multi = true; break; }
    }

    const int ph = phase_;
    if (multi) search_.build(p, sc.support, sc.dx * sc.dx, [&p](std::size_t i) { return p.isFluid(i); });
    else search_.build(p, sc.support, sc.dx * sc.dx, [&p, ph](std::size_t i) { return p.isFluid(i) && p.phase[i] == ph; });

    segments_.clear();
    length_ = 0.0;
    if (!search_.empty())
    {
        const auto& xs = search_.x();
        const auto& ys = search_.y();
        const double x0 = *std::min_element(xs.begin(), xs.end()) - sc.support;
        const double y0 = *std::min_element(ys.begin(), ys.end()) - sc.support;
        const double x1 = *std::max_element(xs.begin(), xs.end()) + sc.support;
        const double y1 = *std::max_element(ys.begin(), ys.end()) + sc.support;
        const auto nx = static_cast<std::size_t>(std::ceil((x1 - x0) / s)) + 1;
        const auto ny = static_cast<std::size_t>(std::ceil((y1 - y0) / s)) + 1;
        if (nx * ny > 50'000'000)
            throw FatalError("function object " + name() + ": the grid would have " + std::to_string(nx * ny)
                             + " nodes; give a larger 'spacing'");
        std::vector<double> f(nx * ny, std::numeric_limits<double>::quiet_NaN());
        const auto& vol = search_.volume();
        const auto& idx = search_.index();
        withKernel(sc.kernel, sc.h, [&](const auto& kernel) {
            #pragma omp parallel for schedule(static)
            for (std::size_t j = 0; j < ny; ++j)
                for (std::size_t i = 0; i < nx; ++i)
                {
                    const double x = x0 + static_cast<double>(i) * s, y = y0 + static_cast<double>(j) * s;
                    double all = 0.0, mine = 0.0;
                    search_.forEachWithin(x, y, [&](std::size_t k, double r) {
                        const double w = vol[k] * kernel.W(r);
                        all += w;
                        if (p.phase[idx[k]] == ph) mine += w;
                    });
                    // two phases: only inside the fluid (its colour >= 0.5), so the line
                    // ends at a wall instead of running on into it
                    if (multi) { if (all >= 0.5) f[j * nx + i] = mine / all; }
                    else f[j * nx + i] = mine;
                }
        });
        marchingSquares(f, nx, ny, x0, y0, s, 0.5, segments_);
        for (const auto& g : segments_) length_ += std::hypot(g[2] - g[0], g[3] - g[1]);
    }
    table_->writeRow(d.info.time, {length_, static_cast<double>(segments_.size())});
    if (!output().toStdout) writeVtp(d);
}


void Interface::writeVtp(const SolverData& d)
{
    // next to the particles' series (VTK/fluid.vtu.series): VTK/<name>.vtp.series, its
    // files in VTK/<name>/ (before 2026-12-24 both were under postProcessing/<name>/<time>/)
    const auto vtkDir = output().caseDir / "VTK";
    const auto dir = vtkDir / name();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw FatalError(dir.string() + ": cannot create directory: " + ec.message());
    const auto seriesFile = vtkDir / (name() + ".vtp.series");
    const double t = d.info.time;
    if (firstWrite_)
    {
        // a restart continues the series without the times it recomputes
        for (auto& e : readVtkSeries(seriesFile))
            if (e.time < t && std::filesystem::exists(vtkDir / e.name, ec)) series_.push_back(std::move(e));
        firstWrite_ = false;
    }
    const std::string file = name() + "/interface_" + std::to_string(d.info.step) + ".vtp";
    writeVtkLines(vtkDir / file, segments_, t);
    std::erase_if(series_, [&](const VtkSeriesEntry& e) { return e.name == file || e.time >= t; });
    series_.push_back({file, t});
    writeVtkSeries(seriesFile, series_);
}

} // namespace sph
