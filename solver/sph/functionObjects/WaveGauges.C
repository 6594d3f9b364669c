#include "WaveGauges.H"

#include "Error.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace sph
{
namespace
{

//- Parse "((x ymin ymax) ...)" (an OpenFOAM list of triples, optional size
//  prefix); FatalError through dict on anything else
std::vector<std::array<double, 3>> readTriples(const Dictionary& dict, const std::string& key)
{
    const std::string text = dict.rawValue(key);
    const char* s = text.c_str();
    auto fail = [&](const std::string& what) {
        dict.fatal(key, what + "; expected a list of (x ymin ymax) triples, e.g. ((0.05 0 1.2) (0.5 0 1.2)); found '"
                        + text + "'");
    };
    auto skip = [&] { while (*s && std::isspace(static_cast<unsigned char>(*s))) ++s; };
    auto number = [&] {
        skip();
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        if (end == s) fail("expected a number");
        s = end;
        return v;
    };
    auto expect = [&](char c) {
        skip();
        if (*s != c) fail(std::string("expected '") + c + "'");
        ++s;
    };
    skip();
    long prefix = -1;
    if (std::isdigit(static_cast<unsigned char>(*s)))
    {
        char* end = nullptr;
        prefix = std::strtol(s, &end, 10);
        s = end;
    }
    expect('(');
    std::vector<std::array<double, 3>> out;
    for (;;)
    {
        skip();
        if (*s == ')') { ++s; break; }
        expect('(');
        std::array<double, 3> t{number(), number(), number()};
        expect(')');
        out.push_back(t);
    }
    skip();
    if (*s) fail("unexpected text after the list");
    if (prefix >= 0 && static_cast<std::size_t>(prefix) != out.size())
        fail("the size prefix " + std::to_string(prefix) + " does not match the " + std::to_string(out.size())
             + " entries");
    return out;
}


} // namespace


WaveGauges::WaveGauges(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"gaugeLocations", "x", "yRange", "phase", "scan", SamplingFrame::key}),
    frame_(SamplingFrame::read(dict, d, out))
{
    const bool locs = dict.found("gaugeLocations"), xs = dict.found("x");
    if (locs == xs)
        dict.fatal(locs ? "x" : "gaugeLocations",
                   "give either 'gaugeLocations ((x ymin ymax) ...);' or 'x (x1 x2 ...);' (with optional "
                   "'yRange (ymin ymax);')");
    if (locs)
    {
        if (dict.found("yRange"))
            dict.fatal("yRange", "only used with 'x'; gaugeLocations gives each gauge's range");
        for (const auto& t : readTriples(dict, "gaugeLocations"))
        {
            if (!(t[2] > t[1])) dict.fatal("gaugeLocations", "ymax must be above ymin in each (x ymin ymax)");
            gauges_.push_back(Gauge{t[0], t[1], t[2], false});
        }
    }
    else
    {
        std::vector<double> x;
        const std::string raw = dict.rawValue("x");
        if (raw.find('(') == std::string::npos) x.push_back(dict.get<double>("x"));
        else x = dict.get<std::vector<double>>("x");
        const bool range = dict.found("yRange");
        Vector2 yr{0, 0};
        if (range)
        {
            yr = dict.get<Vector2>("yRange");
            if (!(yr[1] > yr[0])) dict.fatal("yRange", "(ymin ymax) with ymax above ymin");
        }
        for (double xi : x) gauges_.push_back(Gauge{xi, yr[0], yr[1], !range});
    }
    if (gauges_.empty()) dict.fatal(locs ? "gaugeLocations" : "x", "give at least one gauge");
    for (const auto& g : gauges_)
        if (!std::isfinite(g.x) || !std::isfinite(g.ymin) || !std::isfinite(g.ymax))
            dict.fatal(locs ? "gaugeLocations" : "x", "gauge positions must be finite");

    const std::string scan = dict.getChoiceOrDefault("scan", {"fromTop", "fromBottom", "wetLength"}, "fromTop");
    scan_ = scan == "fromBottom" ? Scan::fromBottom : scan == "wetLength" ? Scan::wetLength : Scan::fromTop;
    phase_ = readPhase(dict, d, d.phases.liquid());

    std::vector<std::string> header, cols;
    for (std::size_t i = 0; i < gauges_.size(); ++i)
    {
        const auto& g = gauges_[i];
        std::string line = "Gauge " + std::to_string(i);
        line += " x ";
        line += formatNumber(g.x);
        if (g.autoRange)
            line += " y (particles' extent)";
        else
        {
            line += " y (";
            line += formatNumber(g.ymin);
            line += ' ';
            line += formatNumber(g.ymax);
            line += ')';
        }
        header.push_back(line);
        cols.push_back(std::to_string(i));
    }
    if (frame_.isTank()) header.push_back("Gauges and elevations in the tank frame" + frame_.headerNote());
    const std::string of = phase_ >= 0 && d.phases.size() > 0 ? "phase " + d.phases[static_cast<std::size_t>(phase_)].name
                                                              : std::string("the fluid");
    header.push_back(scan_ == Scan::wetLength
                         ? "Floor plus the wetted length of the line y [m]: where the colour of " + of + " is >= 0.5"
                         : "Free-surface elevation y [m] where the colour of " + of + " is 0.5");
    table_ = &addTable("height", header, cols);
    values_.assign(gauges_.size(), std::numeric_limits<double>::quiet_NaN());
}


double WaveGauges::connectedColumnTop(double x, double y0, double y1, double dx)
{
    // particles of the gauge's phase in the strip |x_b - x| <= 1.5 dx (about
    // three per row), walked up from the floor while the gaps stay below
    // 2 dx: the top particle of the water column standing on the floor
    strip_.clear();
    const auto& xs = search_.x();
    const auto& ys = search_.y();
    for (std::size_t k = 0; k < xs.size(); ++k)
        if (std::abs(xs[k] - x) <= 1.5 * dx && ys[k] >= y0 - 0.5 * dx && ys[k] <= y1) strip_.push_back(ys[k]);
    std::sort(strip_.begin(), strip_.end());
    if (strip_.empty() || strip_.front() > y0 + 1.5 * dx) return y0;    // dry
    double top = strip_.front();
    for (std::size_t k = 1; k < strip_.size() && strip_[k] - top <= 2.0 * dx; ++k) top = strip_[k];
    return top;
}

namespace
{

//- The lowest and highest particle in the gauges' frame (the highest plus
//  the kernel support), (0, support) without particles
template<class ToFrame>
void verticalExtent(const ParticleSet& p, const ToFrame& toFrame, double support, double& ylo, double& yhi)
{
    ylo = std::numeric_limits<double>::max();
    yhi = -ylo;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (std::isfinite(p.x[i]) && std::isfinite(p.y[i]))
        {
            const double yi = toFrame(p.x[i], p.y[i])[1];
            ylo = std::min(ylo, yi);
            yhi = std::max(yhi, yi);
        }
    if (ylo > yhi) ylo = yhi = 0.0;
    yhi += support;
}

//- A dry line's reading: the floor under it, the top of the wall and body particles within
//  dx of the line (their centres lie dx/2 inside the solid, so + dx/2), in [y0, y1]; y0
//  without any (an open bottom). Before 2026-12-17 a dry line read y0, which without a
//  y range is the lowest wall particle: below the floor (-0.05 m at dx 0.02).
template<class ToFrame>
double floorUnder(const ParticleSet& p, const ToFrame& toFrame, double x, double y0, double y1, double dx)
{
    double top = -std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.isFluid(i)) continue;
        const Vector2 r = toFrame(p.x[i], p.y[i]);
        if (std::abs(r[0] - x) <= dx && r[1] <= y1) top = std::max(top, r[1] + 0.5 * dx);
    }
    return top < y0 ? y0 : std::min(top, y1);
}

//- The fromTop scan of the line x from y1 down to y0 in steps dy: the first
//  dry -> wet crossing of colour(x, y) = 0.5 (interpolated), NaN if the line
//  is dry. A thin wet stretch at the top of the line (it starts within the
//  kernel support of y1 and is dry again within the support below its
//  start: a film on a lid, spray hitting it) is not the surface when the
//  line is wet again further down: the scan goes on below it (before
//  2026-12-24 such a gauge read the lid). A thicker stretch at the top is
//  the surface (submerged to the top: y1), whatever lies below it (an air
//  pocket under a crest); so is a thin one with nothing wet below.
template<class Colour>
double scanFromTop(const Colour& colour, double x, double y0, double y1, double dy, double support)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto n = static_cast<long>(std::ceil((y1 - y0) / dy - 1e-9));
    double yPrev = y1, cPrev = colour(x, y1);
    bool wet = cPrev >= 0.5;                 // inside the top stretch
    double topOfStretch = wet ? y1 : nan;    // where the top stretch starts
    bool skipped = false;                    // the top stretch was thin and is behind us
    for (long k = 1; k <= n; ++k)
    {
        const double y = std::max(y0, y1 - static_cast<double>(k) * dy);
        const double c = colour(x, y);
        if (!wet && c >= 0.5)
        {
            const double e = y + (0.5 - c) / (cPrev - c) * (yPrev - y);
            if (skipped || e < y1 - support) return e;   // the surface
            wet = true;                      // a stretch at the top: thin (a film) or the surface?
            topOfStretch = e;
        }
        else if (wet)
        {
            if (c < 0.5)
            {
                wet = false;                 // the gap below the top stretch: it was thin
                skipped = true;
            }
            else if (topOfStretch - y > support)
                return topOfStretch;         // thicker than a film: the surface
        }
        yPrev = y;
        cPrev = c;
    }
    return topOfStretch;                     // nothing wet below the top stretch (or NaN: dry)
}

//- scan wetLength above the floor's zone: the length of [ys, y1] where colour(x, y) >= 0.5,
//  sampled every dy (the last sample at y1), each crossing interpolated linearly
template<class Colour>
double wetLengthAbove(const Colour& colour, double x, double ys, double y1, double dy)
{
    double length = 0.0, yPrev = ys, cPrev = colour(x, ys);
    while (yPrev < y1)
    {
        const double y = std::min(y1, yPrev + dy);
        const double c = colour(x, y);
        const bool wetPrev = cPrev >= 0.5, wet = c >= 0.5;
        if (wetPrev && wet) length += y - yPrev;
        else if (wetPrev != wet)
        {
            const double t = (0.5 - cPrev) / (c - cPrev);   // the crossing, a fraction of the interval
            length += (wetPrev ? t : 1.0 - t) * (y - yPrev);
        }
        yPrev = y;
        cPrev = c;
    }
    return length;
}

} // namespace

void WaveGauges::sample(const SolverData& d)
{
    const ParticleSet& p = d.p;
    const SamplingScales sc = SamplingScales::of(d);
    const int ph = phase_;
    // the search works in the gauges' frame (lab, or the moving tank's)
    const RigidMap map = frame_.at(d.info.time);
    const auto toFrame = [&map](double x, double y) { return map.toTank({x, y}); };
    search_.build(p, sc.support, sc.dx * sc.dx,
                  [&p, ph](std::size_t i) { return p.isFluid(i) && (ph < 0 || p.phase[i] == ph); }, toFrame);

    // vertical extent of all particles (for gauges without a range)
    double ylo = 0.0, yhi = 0.0;
    if (std::any_of(gauges_.begin(), gauges_.end(), [](const auto& g) { return g.autoRange; }))
        verticalExtent(p, toFrame, sc.support, ylo, yhi);

    const double dy = 0.25 * sc.dx;
    withKernel(sc.kernel, sc.h, [&](const auto& kernel) {
        auto colour = [&](double x, double y) {
            double c = 0.0;
            search_.forEachWithin(x, y, [&](std::size_t k, double r) { c += search_.volume()[k] * kernel.W(r); });
            return c;
        };
        for (std::size_t gi = 0; gi < gauges_.size(); ++gi)
        {
            const auto& g = gauges_[gi];
            const double y0 = g.autoRange ? ylo : g.ymin, y1 = g.autoRange ? yhi : g.ymax;
            const auto dry = [&] { return floorUnder(p, toFrame, g.x, y0, y1, sc.dx); };
            double elevation = std::numeric_limits<double>::quiet_NaN();   // dry until found
            if (scan_ == Scan::wetLength)
            {
                // the floor's zone (the colour truncated within the support above the floor):
                // the column standing on it, walked up by particles; above it, the colour
                const double yF = dry();
                const double top = connectedColumnTop(g.x, yF, y1, sc.dx);
                const double zone = std::min(yF + sc.support, y1);
                const double inZone = top > yF ? std::min(top + 0.5 * sc.dx, zone) - yF : 0.0;
                values_[gi] = std::min(y1, yF + inZone + wetLengthAbove(colour, g.x, zone, y1, dy));
                continue;
            }
            if (scan_ == Scan::fromBottom)
            {
                const double top = connectedColumnTop(g.x, y0, y1, sc.dx);
                double e = top <= y0 ? dry() : std::min(top + 0.5 * sc.dx, y1);
                // a column thick enough for the colour function (whose floor
                // truncation is gone 2h above y0): refine to its C = 0.5 crossing,
                // scanned up from below the top particle
                double yPrev = top - sc.dx;
                if (top > y0 && yPrev > y0 + sc.support)
                {
                    double cPrev = colour(g.x, yPrev);
                    for (double y = yPrev + dy; cPrev >= 0.5 && y <= std::min(top + 2.0 * sc.dx, y1); y += dy)
                    {
                        const double c = colour(g.x, y);
                        if (c < 0.5) { e = yPrev + (cPrev - 0.5) / (cPrev - c) * (y - yPrev); break; }
                        yPrev = y;
                        cPrev = c;
                    }
                }
                values_[gi] = e;
                continue;
            }
            elevation = scanFromTop(colour, g.x, y0, y1, dy, sc.support);
            values_[gi] = std::isnan(elevation) ? dry() : elevation;
        }
    });
    table_->writeRow(d.info.time, values_);
}

} // namespace sph
