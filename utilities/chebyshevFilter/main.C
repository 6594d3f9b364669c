/*---------------------------------------------------------------------------*\
Application
    chebyshevFilter

Description
    Type-I Chebyshev low-pass filter of time series: the noise filter of
    Gong et al. (2016, appendix) for SPH probe pressures. Reads an OpenFOAM
    postProcessing / probe file ('#' lines are header comments, the last
    '#' line before the data names the columns, e.g. "# Time p0 p1") or
    plain whitespace columns (time first), from FILE or from stdin (FILE
    "-" or none), and writes the same layout to stdout (or -output FILE):
    the comment lines are kept, one comment line is added saying what
    filter was applied and the grid step, and every column after time is
    filtered. A stream of several blocks, as probeParticles -stdout writes
    (each starting with a "# <name> <file>" line and its header), is
    filtered block by block; a '#' line after data rows starts a new block.

    The filter: eq. (A1), G(w) = 1/sqrt(1 + eps^2 T_n^2(w/w0)), eps =
    sqrt(10^(ripple/10) - 1), w0 the cut-off (the edge of the ripple band,
    where G = 10^(-ripple/20)). Designed either
      - from -order N and -cutoff Hz, or
      - from -passband Hz, -stopband Hz (and -attenuation dB): the minimum
        order n = ceil(acosh(sqrt((10^(As/10)-1)/(10^(Rp/10)-1)))
        / acosh(Ws/Wp)) with the pre-warped Wx = tan(pi fx/fs), cut-off =
        the passband edge. The default As = 40 dB makes the paper's
        -passband 10 -stopband 20 -ripple 1 an order-5 filter (at any
        sampling rate above 88 Hz); the designed order is printed on
        stderr.
    Bilinear transform with pre-warping, cascaded second-order sections
    (plus one first-order section for an odd order), double precision.

    Zero-phase is the default: forward-backward filtering (as filtfilt),
    no phase shift, but the magnitude response is squared: the ripple and
    the attenuation in dB apply twice (1 dB ripple -> up to 2 dB). Edges:
    odd reflection padding of 3 effective lengths of the filter (the
    impulse response's decay to 1 %; at most N - 1 samples) at both ends,
    and each pass starts from the steady state of its first sample. With
    -causal: one forward pass (phase lag, as a real-time filter), starting
    from the steady state of the first sample.

    The filter needs a uniform time step. Regular input (times on
    t0 + i dt within 1e-3 dt) is filtered as it is; irregular input (the
    solver's variable time step: the limitation the paper states for its
    Fig. 11) is first resampled onto a uniform grid by linear
    interpolation, grid step = the median sample interval (or -dt), from
    the first sample time up to the last. The output is then on that
    uniform grid, not at the input times. The grid step is reported on
    stderr and in the added comment line.

    Bad input is an error (exit 1) that names the line: a non-numeric
    entry, a row with another number of values, a time that does not
    increase, a NaN sample (probes write nan where they are dry; -skipNaN
    drops them before resampling: gaps are interpolated across, grid times
    before a column's first or after its last finite sample stay nan;
    -fillNaN VALUE reads them as VALUE).
    Also errors: fewer samples than the filter needs (its effective
    length; the message says how many), a cut-off or stopband at or above
    the Nyquist frequency 1/(2 dt) (the message gives it). Nothing is
    written on an error.

    File names are relative to the current directory, or to the case
    directory when -case is given. Log on stderr; data on stdout.

    References: K. Gong, S. Shao, H. Liu, B. Wang, S.-K. Tan (2016),
    Two-phase SPH simulation of fluid-structure interactions, J. Fluids
    Struct. 65, 155-179, appendix; S. W. Smith (1997), The Scientist and
    Engineer's Guide to Digital Signal Processing, ch. 20 "Chebyshev
    filters". Library: solver/signal/ChebyshevLowPass_Smith1997.H.

Usage
    chebyshevFilter (-order N -cutoff HZ | -passband HZ -stopband HZ
                    [-attenuation DB]) [-ripple DB] [-causal] [-dt S]
                    [-skipNaN | -fillNaN VALUE] [-output FILE] [FILE | -]

    -order N          filter order (1 to 40), with -cutoff
    -cutoff HZ        cut-off w0 of eq. (A1): the edge of the ripple band
    -passband HZ      passband edge (= cut-off), with -stopband
    -stopband HZ      stopband edge: the order is the minimum for which
                      the attenuation there is at least -attenuation
    -attenuation DB   stopband attenuation (default 40)
    -ripple DB        passband ripple (default 1)
    -causal           one forward pass instead of zero-phase
    -dt S             grid step: resample onto t0 + k S (default: the
                      input's own times if regular, else the median
                      interval)
    -skipNaN          drop NaN samples before resampling
    -fillNaN VALUE    read NaN samples as VALUE before anything else: a dry
                      pressure probe reads the ambient pressure (0 Pa gauge,
                      or the background pressure), and the filter runs over
                      the whole record. Use it for impact peaks: with
                      -skipNaN a record starts at its first wet sample, and
                      the zero-phase filter's start-up there returns about
                      that one raw sample (at the wetting instant a spike)
    -output FILE      write FILE (atomically) instead of stdout

    Exit status: 0 success, 1 fatal error (missing or bad input file), 2
    bad command line.

Examples
    # the paper's filter, on a probe stream
    probeParticles -func wallPressure -stdout \
        | chebyshevFilter -passband 10 -stopband 20 -ripple 1 > p.filtered
    chebyshevFilter -order 5 -cutoff 10 postProcessing/probes/0/p
    chebyshevFilter -order 4 -cutoff 50 -causal -dt 1e-4 -skipNaN \
        -output p.filtered postProcessing/wallPressure/0/p
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "AtomicFile.H"
#include "ChebyshevFilterSeries.H"
#include "Error.H"
#include "Log.H"
#include "chebyshevFilterUsage.H"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

namespace
{

namespace fs = std::filesystem;
using namespace sph;

fs::path resolve(const ArgList& args, const std::string& name)
{
    const fs::path p(name);
    return args.found("case") && p.is_relative() ? args.caseDir() / p : p;
}

void writeAtomically(const fs::path& file, const std::string& text)
{
    writeFileAtomically(file, text.data(), text.size(), "output file '" + file.string() + "'");
}

} // namespace


int main(int argc, char** argv)
{
    const std::vector<OptionSpec> options{
        {"order", "N", "Filter order (1 to 40), with -cutoff"},
        {"cutoff", "Hz", "Cut-off w0 of eq. (A1): edge of the ripple band"},
        {"passband", "Hz", "Passband edge (= cut-off), with -stopband: minimum order"},
        {"stopband", "Hz", "Stopband edge, attenuated by at least -attenuation"},
        {"attenuation", "dB", "Stopband attenuation of the -stopband design (default 40)"},
        {"ripple", "dB", "Passband ripple (default 1)"},
        {"causal", "", "One forward pass instead of the zero-phase default"},
        {"dt", "s", "Grid step (default: regular input as is, else the median interval)"},
        {"skipNaN", "", "Drop NaN samples before resampling (else NaN is an error)"},
        {"fillNaN", "VALUE", "Read NaN samples (a dry probe) as VALUE, e.g. 0 Pa gauge: the whole record is filtered"},
        {"output", "file", "Write this file (atomically) instead of stdout"},
    };
    return runApplication(argc, argv, applicationUsage, options, [](const ArgList& args) {
        if (args.positional().size() > 1)
        {
            std::string msg = "expected at most one input file, found " + std::to_string(args.positional().size());
            for (std::size_t i = 0; i < args.positional().size(); ++i)
                msg += (i ? " '" : ": '") + args.positional()[i] + "'";
            throw UsageError(msg);
        }
        ChebyshevFilterSettings s;
        s.order = args.getOrDefault<int>("order", 0);
        s.cutoff = args.getOrDefault<double>("cutoff", 0.0);
        s.passband = args.getOrDefault<double>("passband", 0.0);
        s.stopband = args.getOrDefault<double>("stopband", 0.0);
        s.attenuationDb = args.getOrDefault<double>("attenuation", defaultAttenuationDb);
        s.rippleDb = args.getOrDefault<double>("ripple", 1.0);
        s.causal = args.found("causal");
        s.skipNaN = args.found("skipNaN");
        if (args.found("fillNaN")) s.fillNaN = args.getOrDefault<double>("fillNaN", 0.0);
        s.dt = args.getOrDefault<double>("dt", 0.0);
        if (args.found("order") && s.order == 0) throw UsageError("-order 0: expected 1 to 40");
        if (args.found("cutoff") && s.cutoff == 0) throw UsageError("-cutoff 0: expected > 0 Hz");
        if (args.found("passband") && s.passband == 0) throw UsageError("-passband 0: expected > 0 Hz");
        if (args.found("stopband") && s.stopband == 0) throw UsageError("-stopband 0: expected > 0 Hz");
        if (args.found("dt") && !(s.dt > 0)) throw UsageError("-dt " + args.get("dt") + ": expected > 0 s");
        if (args.found("attenuation") && !args.found("stopband"))
            throw UsageError("-attenuation applies to the -passband/-stopband design only");
        s.check();

        printBanner(args.executable(), args);

        const std::string in = args.positional().empty() ? "-" : args.positional()[0];
        std::string text;
        if (in == "-")
        {
            Info << "Reading stdin\n";
            text = filterSeriesStream(std::cin, "<stdin>", s, Info);
        }
        else
        {
            const fs::path file = resolve(args, in);
            std::error_code ec;
            if (fs::is_directory(file, ec))
                throw FatalError("input file '" + file.string() + "' is a directory");
            std::ifstream is(file);
            if (!is)
                throw FatalError("cannot open input file '" + file.string() + "': " + std::strerror(errno));
            Info << "Reading " << file.string() << "\n";
            text = filterSeriesStream(is, file.string(), s, Info);
        }

        if (args.found("output"))
        {
            const fs::path out = resolve(args, args.get("output"));
            writeAtomically(out, text);
            Info << "Wrote " << out.string() << "\n";
        }
        else
        {
            std::cout << text << std::flush;
            if (!std::cout) throw FatalError("cannot write to stdout");
        }
        Info << "\nEnd\n";
        return 0;
    }, -1);
}
