/*---------------------------------------------------------------------------*\
  twoPhaseSph: ChebyshevFilterSeries

  The chebyshevFilter utility's work, on SeriesBlocks: every block of a
  probe stream is filtered on its own, every column after time.

  Per block:
    1. checks: time finite and strictly increasing (FatalError
       "<source>:<line>: time ... is not after ... (line ...)"); values
       finite (NaN: FatalError "<source>:<line>: column 'p0' is NaN ..."
       unless skipNaN; inf: always an error);
    2. grid: the samples' own times if they are regular (on t0 + i dt,
       dt = (t_last - t0)/(N - 1), within 1e-3 dt) and no dt is given; else
       the uniform grid from t0 with step dt = the given one or the median
       sample interval, values by linear interpolation (UniformResampling);
    3. design at fs = 1/dt: by order and cutoff, or the minimum order for
       passband, stopband, ripple and attenuation (cutoff = passband edge);
    4. each column filtered, zero-phase (default) or causal
       (ChebyshevLowPass_Smith1997). With skipNaN a column's NaN samples are
       dropped before the resampling: gaps are interpolated across, and grid
       times before the column's first or after its last finite sample stay
       NaN (a probe that is dry at the start), the filter running over the
       span between; a column with no finite sample stays NaN (warning).
       With fillNaN v every NaN sample is v before step 1 (a dry pressure
       probe reads the ambient pressure) and the filter runs over the whole
       record. Why (issue 13): with skipNaN a record starts at its first wet
       sample, and the zero-phase filter's start-up there leaves the filtered
       value about equal to that one raw sample, at the wetting instant a
       spike; the "first peak" read from it measured the spike.
  The output block has the input's header lines plus one comment line (what
  filter, which mode, the grid step and where it came from), and rows on the
  grid.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ChebyshevLowPass_Smith1997.H"
#include "SeriesBlocks.H"
#include "UniformResampling.H"

#include <istream>
#include <optional>
#include <ostream>
#include <string>

namespace sph
{

struct ChebyshevFilterSettings
{
    // design by order and cut-off ...
    int order = 0;                  //!< 0: not given
    double cutoff = 0;              //!< [Hz]
    // ... or by band edges (order = the minimum order)
    double passband = 0;            //!< [Hz], 0: not given
    double stopband = 0;            //!< [Hz]
    double attenuationDb = defaultAttenuationDb;
    double rippleDb = 1;

    bool causal = false;            //!< else zero-phase forward-backward
    bool skipNaN = false;
    //- Replace NaN samples by this value before anything else (a dry probe
    //  reads the ambient pressure: 0 Pa gauge, or the background pressure),
    //  so the filter runs over the whole record; excludes skipNaN
    std::optional<double> fillNaN;
    double dt = 0;                  //!< grid step [s]; 0: the median interval

    //- UsageError unless exactly one design (order + cutoff, or passband +
    //  stopband) is given with positive values, ripple > 0, attenuation >
    //  ripple, dt >= 0
    void check() const;

    //- The filter at sampling rate fs (FatalError: Nyquist and the like)
    ChebyshevLowPass_Smith1997 design(double fs) const;
};

//- What filterSeriesBlock did (for the log and the tests)
struct FilteredBlockInfo
{
    UniformGrid grid;
    bool resampled = false;
    int order = 0;
    std::string comment;            //!< the comment line added to the block
};

//- Filter one block (see the header comment); blockName for the messages
//  ("<stdin>, block 2 (wallPressure p)"), log for the report
SeriesBlock filterSeriesBlock(const SeriesBlock& in, const ChebyshevFilterSettings& settings,
                              const std::string& source, const std::string& blockName, std::ostream& log,
                              FilteredBlockInfo* info = nullptr);

//- Read all blocks of is, filter each, return the output text (nothing is
//  returned on an error: the caller writes only a complete result)
std::string filterSeriesStream(std::istream& is, const std::string& source, const ChebyshevFilterSettings& settings,
                               std::ostream& log);

} // namespace sph
