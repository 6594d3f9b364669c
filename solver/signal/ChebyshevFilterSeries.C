#include "ChebyshevFilterSeries.H"

#include "Error.H"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

namespace sph
{
namespace
{


std::string at(const std::string& source, std::size_t line) { return source + ":" + std::to_string(line) + ": "; }

//- Times finite and strictly increasing, values finite (NaN allowed with
//  skipNaN), at least two samples
void checkSamples(const SeriesBlock& in, const ChebyshevFilterSettings& settings, const std::string& source,
                  const std::string& where)
{
    const std::size_t n = in.nRows();
    for (std::size_t i = 0; i < n; ++i)
    {
        const double t = in.time[i];
        if (!std::isfinite(t)) throw FatalError(at(source, in.line(i)) + "time is " + shortNumber(t) + ", expected a number");
        if (i > 0 && !(t > in.time[i - 1]))
            throw FatalError(at(source, in.line(i)) + "time " + shortNumber(t) + " is not after the previous time "
                             + shortNumber(in.time[i - 1]) + " (line " + std::to_string(in.line(i - 1))
                             + "): the time column must increase strictly");
        for (std::size_t k = 0; k < in.values.size(); ++k)
        {
            const double v = in.values[k][i];
            if (std::isinf(v))
                throw FatalError(at(source, in.line(i)) + "column '" + in.valueName(k) + "' is " + shortNumber(v)
                                 + ", expected a finite number");
            if (std::isnan(v) && !settings.skipNaN)
                throw FatalError(at(source, in.line(i)) + "column '" + in.valueName(k)
                                 + "' is NaN (a dry probe: use -fillNaN VALUE to read it as VALUE, e.g. 0 Pa "
                                   "gauge, or -skipNaN to drop NaN samples before resampling)");
        }
    }
    if (n < 2)
        throw FatalError(where + ": " + std::to_string(n)
                         + " sample(s); the filter needs a series (at least two samples to find the step, and at "
                           "least its effective length to filter)");
}

struct GridChoice
{
    UniformGrid grid;
    bool resampled = false;
    std::string note;               // where the step came from, for the comment
};

//- The samples' own times if regular and no dt is given, else the uniform
//  grid of step dt or the median interval
GridChoice chooseGrid(const SeriesBlock& in, const ChebyshevFilterSettings& settings, const std::string& where,
                      std::ostream& log)
{
    const std::size_t n = in.nRows();
    GridChoice g;
    const double dtRegular = (in.time.back() - in.time.front()) / static_cast<double>(n - 1);
    if (settings.dt == 0 && onUniformGrid(in.time, dtRegular, 1e-3))
    {
        g.grid = {in.time.front(), dtRegular, n};
        g.note = "regular input";
        return g;
    }
    const double median = medianInterval(in.time);
    const double dt = settings.dt > 0 ? settings.dt : median;
    g.grid = uniformGrid(in.time.front(), in.time.back(), dt);
    g.resampled = true;
    g.note = settings.dt > 0 ? "resampled by linear interpolation onto -dt"
                             : "resampled by linear interpolation: irregular input, median interval";
    if (settings.dt > median * (1 + 1e-6))
        log << "--> WARNING: " << where << ": -dt " << shortNumber(settings.dt) << " s is longer than the median sample "
            << "interval " << shortNumber(median) << " s: linear interpolation onto it aliases content above "
            << shortNumber(0.5 / settings.dt) << " Hz\n";
    return g;
}

//- The filter at fs = 1/dt, a design error naming the block and the step
ChebyshevLowPass_Smith1997 designFilter(const ChebyshevFilterSettings& settings, double fs, double dt,
                                        const std::string& where)
{
    try
    {
        return settings.design(fs);
    }
    catch (const FatalError& e)
    {
        throw FatalError(where + ": grid step " + shortNumber(dt) + " s: " + e.what());
    }
}

//- The filter's description for the comment line; a minimum-order design
//  also reports the order found on the log
std::string describeDesign(const ChebyshevLowPass_Smith1997& filter, const ChebyshevFilterSettings& settings, double fs,
                           const std::string& where, std::ostream& log)
{
    std::string design = filter.describe();
    if (settings.order == 0)
    {
        design += " (minimum order for passband " + shortNumber(settings.passband) + " Hz, stopband " + shortNumber(settings.stopband)
                + " Hz, attenuation " + shortNumber(settings.attenuationDb) + " dB)";
        log << where << ": designed order " << filter.order() << " (passband " << shortNumber(settings.passband)
            << " Hz, stopband " << shortNumber(settings.stopband) << " Hz, ripple " << shortNumber(settings.rippleDb)
            << " dB, attenuation " << shortNumber(settings.attenuationDb) << " dB at fs = " << shortNumber(fs) << " Hz; "
            << shortNumber(-20 * std::log10(filter.magnitude(settings.stopband))) << " dB at the stopband edge per pass)\n";
    }
    return design;
}

//- Column k on the grid (gridTime: its times); nullopt if skipNaN leaves it
//  no sample
std::optional<std::vector<double>> columnOnGrid(const SeriesBlock& in, std::size_t k, bool skipNaN, const GridChoice& g,
                                                const std::vector<double>& gridTime)
{
    const auto& x = in.values[k];
    if (!skipNaN) return g.resampled ? resampleLinear(in.time, x, g.grid) : x;
    std::vector<double> tt, xx;
    for (std::size_t i = 0; i < in.nRows(); ++i)
        if (!std::isnan(x[i])) { tt.push_back(in.time[i]); xx.push_back(x[i]); }
    if (tt.empty()) return std::nullopt;
    return interpolateLinear(tt, xx, gridTime, 1e-9 * g.grid.dt);
}

//- Filter the finite span of g in place (all of it unless skipNaN left NaN
//  at the ends)
void filterFiniteSpan(std::vector<double>& g, const ChebyshevLowPass_Smith1997& filter, bool causal, double dt,
                      const std::string& column, const std::string& where)
{
    std::size_t b = 0, e = g.size();
    while (b < e && std::isnan(g[b])) ++b;
    while (e > b && std::isnan(g[e - 1])) --e;
    const auto x = std::span<const double>(g).subspan(b, e - b);
    if (x.size() < filter.minSamples())
        throw FatalError(where + ": column '" + column + "': " + std::to_string(x.size())
                         + " samples on the grid (step " + shortNumber(dt) + " s), the filter (" + filter.describe()
                         + ") needs at least " + std::to_string(filter.minSamples()) + " ("
                         + shortNumber(filter.minSamples() * dt) + " s: its effective length)");
    const auto y = causal ? filter.filterCausal(x) : filter.filterZeroPhase(x);
    std::copy(y.begin(), y.end(), g.begin() + static_cast<std::ptrdiff_t>(b));
}

} // namespace


void ChebyshevFilterSettings::check() const
{
    const bool byOrder = order != 0 || cutoff != 0;
    const bool byBands = passband != 0 || stopband != 0;
    if (byOrder && byBands)
        throw UsageError("give either -order and -cutoff, or -passband and -stopband (with -attenuation), not both");
    if (!byOrder && !byBands)
        throw UsageError("no filter given: use -order N -cutoff Hz, or -passband Hz -stopband Hz");
    if (fillNaN && skipNaN) throw UsageError("give either -fillNaN VALUE or -skipNaN, not both");
    if (fillNaN && !std::isfinite(*fillNaN)) throw UsageError("-fillNaN: expected a finite value");
    if (byOrder)
    {
        if (order == 0) throw UsageError("-cutoff needs -order N (the filter order)");
        if (cutoff == 0) throw UsageError("-order needs -cutoff Hz (the edge of the ripple band)");
        if (order < 1 || order > 40) throw UsageError("-order " + std::to_string(order) + ": expected 1 to 40");
        if (!(cutoff > 0) || !std::isfinite(cutoff)) throw UsageError("-cutoff " + shortNumber(cutoff) + ": expected > 0 Hz");
    }
    else
    {
        if (passband == 0) throw UsageError("-stopband needs -passband Hz (the passband edge)");
        if (stopband == 0) throw UsageError("-passband needs -stopband Hz (the stopband edge)");
        if (!(passband > 0) || !std::isfinite(passband))
            throw UsageError("-passband " + shortNumber(passband) + ": expected > 0 Hz");
        if (!(stopband > passband) || !std::isfinite(stopband))
            throw UsageError("-stopband " + shortNumber(stopband) + ": expected above the passband edge " + shortNumber(passband)
                             + " Hz");
        if (!(attenuationDb > rippleDb) || !std::isfinite(attenuationDb))
            throw UsageError("-attenuation " + shortNumber(attenuationDb) + ": expected above the ripple " + shortNumber(rippleDb)
                             + " dB");
    }
    if (!(rippleDb > 0) || !std::isfinite(rippleDb)) throw UsageError("-ripple " + shortNumber(rippleDb) + ": expected > 0 dB");
    if (!(dt >= 0) || !std::isfinite(dt)) throw UsageError("-dt " + shortNumber(dt) + ": expected > 0 s");
}


ChebyshevLowPass_Smith1997 ChebyshevFilterSettings::design(double fs) const
{
    if (order > 0) return ChebyshevLowPass_Smith1997(order, cutoff, rippleDb, fs);
    const int n = ChebyshevLowPass_Smith1997::minimumOrder(passband, stopband, rippleDb, attenuationDb, fs);
    return ChebyshevLowPass_Smith1997(n, passband, rippleDb, fs);
}


SeriesBlock filterSeriesBlock(const SeriesBlock& in, const ChebyshevFilterSettings& settings,
                              const std::string& source, const std::string& blockName, std::ostream& log,
                              FilteredBlockInfo* info)
{
    const std::string where = blockName.empty() ? source : blockName;
    if (settings.fillNaN)
    {
        // a dry probe reads the ambient value: the filter then runs over the whole record
        SeriesBlock filled = in;
        for (auto& column : filled.values)
            for (double& v : column)
                if (std::isnan(v)) v = *settings.fillNaN;
        ChebyshevFilterSettings s = settings;
        s.fillNaN.reset();
        return filterSeriesBlock(filled, s, source, blockName, log, info);
    }
    const std::size_t n = in.nRows();

    // 1. checks
    checkSamples(in, settings, source, where);

    // 2. grid
    SeriesBlock out = in;
    const GridChoice g = chooseGrid(in, settings, where, log);
    const UniformGrid& grid = g.grid;
    if (g.resampled)
    {
        out.time.resize(grid.n);
        for (std::size_t k = 0; k < grid.n; ++k) out.time[k] = grid.time(k);
        out.lines.clear();
    }
    const double fs = 1.0 / grid.dt;

    // 3. design
    const ChebyshevLowPass_Smith1997 filter = designFilter(settings, fs, grid.dt, where);
    const std::string design = describeDesign(filter, settings, fs, where, log);
    const std::string mode = settings.causal ? "causal (one forward pass)"
                                             : "zero-phase (forward-backward: magnitude |H|^2)";
    const std::string comment = "chebyshevFilter: " + design + ", " + mode + ", grid step " + shortNumber(grid.dt) + " s ("
                              + g.note + "), " + std::to_string(grid.n) + " samples";
    log << where << ": " << n << " samples, " << in.values.size() << " column(s); grid step " << shortNumber(grid.dt)
        << " s (" << g.note << "), " << grid.n << " samples on output, fs = " << shortNumber(fs) << " Hz; "
        << filter.describe() << ", " << mode << "\n";

    // 4. filter the columns
    for (std::size_t k = 0; k < in.values.size(); ++k)
    {
        auto column = columnOnGrid(in, k, settings.skipNaN, g, out.time);
        if (!column)
        {
            log << "--> WARNING: " << where << ": column '" << in.valueName(k)
                << "' has no finite sample; written as nan\n";
            out.values[k].assign(grid.n, std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        filterFiniteSpan(*column, filter, settings.causal, grid.dt, in.valueName(k), where);
        out.values[k] = std::move(*column);
    }

    if (info) *info = {grid, g.resampled, filter.order(), comment};
    out.headerLines = in.headerLines;
    out.lines.clear();
    return out;
}


std::string filterSeriesStream(std::istream& is, const std::string& source, const ChebyshevFilterSettings& settings,
                               std::ostream& log)
{
    settings.check();
    const auto blocks = readSeriesBlocks(is, source);
    std::size_t nData = 0;
    for (const auto& b : blocks) nData += b.nRows() > 0;
    if (nData == 0) throw FatalError(source + ": no data rows (expected rows 'time value ...')");

    std::ostringstream os;
    for (std::size_t i = 0; i < blocks.size(); ++i)
    {
        const auto& b = blocks[i];
        if (b.nRows() == 0)
        {
            writeSeriesBlock(os, b, {});   // comment-only block: passed through
            continue;
        }
        std::string name = source;
        if (blocks.size() > 1)
        {
            name += ", block " + std::to_string(i + 1);
            if (const auto t = b.title(); !t.empty()) name += " (" + t + ")";
        }
        FilteredBlockInfo info;
        const SeriesBlock f = filterSeriesBlock(b, settings, source, name, log, &info);
        writeSeriesBlock(os, f, {info.comment});
    }
    return os.str();
}

} // namespace sph
