// Type-I Chebyshev low-pass (Gong et al. 2016, appendix; Smith 1997 ch. 20):
// design vs the analog prototype eq. (A1), order selection for the paper's
// spec, pass- and stopband sines, zero-phase vs causal, edge handling,
// irregular sampling, the probe-stream layer and its error messages.
#include "ChebyshevFilterSeries.H"
#include "ChebyshevLowPass_Smith1997.H"
#include "Error.H"
#include "SeriesBlocks.H"
#include "UniformResampling.H"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>

using namespace sph;

namespace
{

constexpr double pi = std::numbers::pi;

//- Least-squares fit x ~ a sin(w t) + b cos(w t) + c over samples [i0, i1):
//  returns amplitude and phase (x ~ A sin(w t + phi) + c)
std::pair<double, double> fitSine(const std::vector<double>& x, double fs, double f, std::size_t i0, std::size_t i1)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (std::size_t i = i0; i < i1; ++i)
    {
        const double t = i / fs;
        const Eigen::Vector3d g(std::sin(2 * pi * f * t), std::cos(2 * pi * f * t), 1.0);
        A += g * g.transpose();
        r += g * x[i];
    }
    const Eigen::Vector3d c = A.ldlt().solve(r);
    return {std::hypot(c[0], c[1]), std::atan2(c[1], c[0])};
}

std::vector<double> sine(double f, double fs, std::size_t n, double phase = 0, double mean = 0)
{
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = mean + std::sin(2 * pi * f * i / fs + phase);
    return x;
}

//- The paper's filter: order 5, 10 Hz, 1 dB, here at fs = 1 kHz
ChebyshevLowPass_Smith1997 paperFilter() { return ChebyshevLowPass_Smith1997(5, 10.0, 1.0, 1000.0); }

std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const std::exception& e) { return e.what(); }
    return "no error";
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

ChebyshevFilterSettings paperSettings()
{
    ChebyshevFilterSettings s;
    s.passband = 10;
    s.stopband = 20;
    s.rippleDb = 1;
    return s;
}

} // namespace


// The bilinear transform with pre-warping maps the analog frequency
// W = (2/T) tan(w T/2) to w exactly, so |H(e^{jwT})| = G_n(W/W0) of eq. (A1)
// up to round-off. Tolerance 1e-9 (absolute, |H| <= 1): the cascade's
// round-off is ~1e-15 per section; 1e-9 catches any wrong pole, gain or
// warping (an unwarped design is off by >1e-3 near the cut-off).
TEST(ChebyshevFilter, MagnitudeEqualsAnalogPrototypeAtPrewarpedFrequencies)
{
    const double fs = 1000;
    double worst = 0;
    for (int n = 1; n <= 8; ++n)
        for (double ripple : {0.1, 1.0, 3.0})
            for (double fc : {10.0, 100.0, 400.0})
            {
                const ChebyshevLowPass_Smith1997 f(n, fc, ripple, fs);
                EXPECT_EQ(f.sections().size(), static_cast<std::size_t>((n + 1) / 2));
                EXPECT_LT(f.slowestPoleRadius(), 1.0);
                const double eps = std::sqrt(std::pow(10.0, ripple / 10) - 1);
                for (int i = 0; i <= 2000; ++i)
                {
                    const double fr = 0.4999 * fs * i / 2000.0;
                    const double x = std::tan(pi * fr / fs) / std::tan(pi * fc / fs);
                    const double T = ChebyshevLowPass_Smith1997::chebyshevT(n, x);
                    const double G = 1.0 / std::sqrt(1.0 + eps * eps * T * T);   // eq. (A1)
                    const double err = std::abs(f.magnitude(fr) - G);
                    worst = std::max(worst, err);
                    ASSERT_LT(err, 1e-9) << "n " << n << " ripple " << ripple << " fc " << fc << " f " << fr;
                }
                // ripple band edge: G = 10^(-Rp/20); DC: 1 (odd n) or 1/sqrt(1+eps^2) (even n)
                EXPECT_NEAR(f.magnitude(fc), std::pow(10.0, -ripple / 20), 1e-12);
                EXPECT_NEAR(f.magnitude(0), n % 2 ? 1.0 : 1.0 / std::sqrt(1 + eps * eps), 1e-12);
                // -3 dB point
                EXPECT_NEAR(f.magnitude(f.halfPowerFrequency()), 1 / std::sqrt(2.0), 1e-9);
            }
    std::cout << "[ measured ] max | |H| - G_n(A1) | over 72 designs x 2001 frequencies: " << worst << "\n";
}

TEST(ChebyshevFilter, ChebyshevPolynomial)
{
    // T_5(x) = 16x^5 - 20x^3 + 5x, T_4(x) = 8x^4 - 8x^2 + 1, inside and outside [-1, 1]
    for (double x : {-3.0, -1.2, -0.7, 0.0, 0.3, 1.0, 2.0, 5.0})
    {
        EXPECT_NEAR(ChebyshevLowPass_Smith1997::chebyshevT(5, x), 16 * std::pow(x, 5) - 20 * std::pow(x, 3) + 5 * x,
                    1e-11 * std::max(1.0, std::pow(std::abs(x), 5)));
        EXPECT_NEAR(ChebyshevLowPass_Smith1997::chebyshevT(4, x), 8 * std::pow(x, 4) - 8 * x * x + 1,
                    1e-11 * std::max(1.0, std::pow(x, 4)));
    }
}

// Independent reference: scipy 1.10.1, signal.cheby1(5, 1, 10, fs=1000,
// output='zpk') (bilinear with pre-warping, zeros at z = -1). Tolerance 1e-12
// on the poles (both are double-precision evaluations of the same closed form).
TEST(ChebyshevFilter, PaperFilterPolesAndGainMatchScipy)
{
    const std::vector<std::complex<double>> ref{{0.98196865416164147, 0},
                                                {0.98466391782122331, 0.037886938491172702},
                                                {0.99247483242156775, 0.061822785644825476}};
    const double refGain = 3.651229951038911e-09;
    const auto f = paperFilter();
    std::vector<std::complex<double>> poles;
    double gain = 1;
    for (const auto& s : f.sections())
    {
        gain *= s.b0;
        if (s.firstOrder) poles.emplace_back(-s.a1, 0.0);
        else poles.push_back(0.5 * (-s.a1 + std::sqrt(std::complex<double>(s.a1 * s.a1 - 4 * s.a2))));
    }
    ASSERT_EQ(poles.size(), 3u);
    for (const auto& r : ref)
    {
        double best = 1;
        for (const auto& p : poles) best = std::min({best, std::abs(p - r), std::abs(p - std::conj(r))});
        EXPECT_LT(best, 1e-12) << "scipy pole " << r.real() << " " << r.imag();
    }
    EXPECT_NEAR(gain / refGain, 1.0, 1e-10);
    EXPECT_NEAR(f.slowestPoleRadius(), std::abs(ref[2]), 1e-12);
}

// n = ceil(acosh(sqrt((10^(As/10)-1)/(10^(Rp/10)-1))) / acosh(Ws/Wp)): the
// paper's 10 Hz / 20 Hz / 1 dB gives 5 at the default As = 40 dB at any
// sampling rate above 88 Hz (Ws/Wp -> 2: n = 5 for As in (33.9, 45.3] dB).
TEST(ChebyshevFilter, MinimumOrderOfThePaperSpecIsFive)
{
    EXPECT_EQ(defaultAttenuationDb, 40.0);
    for (double fs : {100.0, 200.0, 1000.0, 20000.0, 1e6})
        EXPECT_EQ(ChebyshevLowPass_Smith1997::minimumOrder(10, 20, 1, defaultAttenuationDb, fs), 5) << "fs " << fs;
    EXPECT_EQ(ChebyshevLowPass_Smith1997::minimumOrder(10, 20, 1, 40, 80), 4);     // Ws/Wp = 2.62 at 80 Hz
    EXPECT_EQ(ChebyshevLowPass_Smith1997::minimumOrder(10, 20, 1, 33.5, 1e4), 4);  // below the As range
    EXPECT_EQ(ChebyshevLowPass_Smith1997::minimumOrder(10, 20, 1, 46.0, 1e4), 6);  // above it

    // the order-5 design meets the spec, order 4 does not (minimality)
    const auto f5 = paperFilter();
    EXPECT_NEAR(f5.magnitude(10), std::pow(10.0, -1.0 / 20), 1e-12);
    EXPECT_LE(f5.magnitude(20), std::pow(10.0, -40.0 / 20));
    EXPECT_GT(ChebyshevLowPass_Smith1997(4, 10, 1, 1000).magnitude(20), std::pow(10.0, -40.0 / 20));
    std::cout << "[ measured ] order-5 paper filter at fs = 1 kHz: " << -20 * std::log10(f5.magnitude(20))
              << " dB at 20 Hz, effective length " << f5.effectiveLength() << " samples\n";

    EXPECT_NE(errorOf([] { ChebyshevLowPass_Smith1997::minimumOrder(10, 20, 1, 40, 40); }).find("Nyquist frequency 20 Hz"),
              std::string::npos);
}

// A 3 Hz sine at fs = 1 kHz through the paper's filter, 10 s. Amplitude and
// phase from a least-squares sine fit over 2 s .. 8 s (beyond 3 effective
// lengths, 2.46 s, of both ends, where the edge transients are < 1e-6).
// Causal: amplitude in [10^(-1/20), 1] (the ripple band) and equal to |H(3 Hz)|,
// phase = arg H(3 Hz), both to 1e-6 (the fit of a pure steady state is exact
// to round-off; 1e-6 bounds the remaining transient).
TEST(ChebyshevFilter, PassbandSineCausal)
{
    const double fs = 1000;
    const auto f = paperFilter();
    const auto y = f.filterCausal(sine(3, fs, 10000));
    const auto [amp, phase] = fitSine(y, fs, 3, 2000, 8000);
    EXPECT_GE(amp, std::pow(10.0, -1.0 / 20) - 1e-9);
    EXPECT_LE(amp, 1.0 + 1e-9);
    EXPECT_NEAR(amp, f.magnitude(3), 1e-6);
    EXPECT_NEAR(phase, std::arg(f.response(3)), 1e-6);
    EXPECT_LT(phase, -0.1);   // a causal filter lags
    std::cout << "[ measured ] causal 3 Hz: amplitude " << amp << " (|H| " << f.magnitude(3) << "), phase " << phase
              << " rad\n";
}

// Zero-phase: amplitude |H|^2, within the squared ripple band [10^(-2/20), 1],
// and no phase shift: every zero crossing of the output (linear interpolation
// between samples) at the input's, k/(2 f), within one sample (required);
// measured far below (the zero phase is exact; the crossing interpolation of a
// sine is exact to O(h^3)), asserted to 1e-3 samples away from the edges.
TEST(ChebyshevFilter, PassbandSineZeroPhase)
{
    const double fs = 1000, fr = 3;
    const auto f = paperFilter();
    const std::size_t n = 10000;
    const auto y = f.filterZeroPhase(sine(fr, fs, n));
    const auto [amp, phase] = fitSine(y, fs, fr, 2000, 8000);
    EXPECT_GE(amp, std::pow(10.0, -2.0 / 20) - 1e-9);
    EXPECT_LE(amp, 1.0 + 1e-9);
    EXPECT_NEAR(amp, std::pow(f.magnitude(fr), 2), 1e-6);
    EXPECT_NEAR(phase, 0.0, 1e-6);

    double worstAll = 0, worstInterior = 0;
    int crossings = 0;
    for (std::size_t i = 1; i + 1 < n; ++i)   // from 1: y[0] is the zero at t = 0 itself
        if ((y[i] <= 0) != (y[i + 1] <= 0))
        {
            const double ti = i + y[i] / (y[i] - y[i + 1]);             // in samples
            const double ref = std::round(ti / (fs / (2 * fr))) * fs / (2 * fr);
            worstAll = std::max(worstAll, std::abs(ti - ref));
            if (i > f.effectiveLength() && i + f.effectiveLength() < n) worstInterior = std::max(worstInterior, std::abs(ti - ref));
            ++crossings;
        }
    EXPECT_EQ(crossings, 59);   // 60 half-periods in 10 s; t = 0 itself is not a sign change
    EXPECT_LT(worstAll, 1.0);
    EXPECT_LT(worstInterior, 1e-3);
    std::cout << "[ measured ] zero-phase 3 Hz: amplitude " << amp << " (|H|^2 " << std::pow(f.magnitude(fr), 2)
              << "), zero-crossing shift max " << worstAll << " samples (interior " << worstInterior << ")\n";
}

// Stopband: 40 Hz, where eq. (A1) gives |H| = 1.3e-4 (-78 dB). Amplitude
// from the fit over 5 s .. 15 s of a 20 s record vs the design formula,
// tolerance 2 % (causal) and 5 % (zero-phase: |H|^2 = 1.7e-8, where what is
// left of the edge transients, ~1e-10 of the input, already counts).
TEST(ChebyshevFilter, StopbandSineAttenuatedAsDesigned)
{
    const double fs = 1000, fr = 40;
    const auto f = paperFilter();
    const double G = f.prototypeMagnitude(fr);
    EXPECT_LT(G, 2e-4);
    const auto x = sine(fr, fs, 20000, 0.3);
    const auto yc = f.filterCausal(x);
    const auto yz = f.filterZeroPhase(x);
    const double ac = fitSine(yc, fs, fr, 5000, 15000).first;
    const double az = fitSine(yz, fs, fr, 5000, 15000).first;
    EXPECT_NEAR(ac / G, 1.0, 0.02);
    EXPECT_NEAR(az / (G * G), 1.0, 0.05);
    std::cout << "[ measured ] 40 Hz: |H| design " << G << ", causal " << ac << " (ratio " << ac / G
              << "), zero-phase " << az << " (ratio " << az / (G * G) << ")\n";
}

// Edge handling of the zero-phase mode: a constant comes out exactly (steady
// start), a ramp and a slow parabola nearly so over the whole record,
// including the ends (odd reflection continues a line exactly; the parabola's
// curvature flips in the reflection, so its ends deviate by O(curvature)).
TEST(ChebyshevFilter, ZeroPhaseEdgesOfConstantAndRamp)
{
    const auto f = paperFilter();
    const std::size_t n = 3000;
    std::vector<double> c(n, 1234.5), ramp(n);
    for (std::size_t i = 0; i < n; ++i) ramp[i] = 5.0 + 0.01 * i;
    for (double v : f.filterZeroPhase(c)) ASSERT_NEAR(v, 1234.5, 1e-9);
    for (double v : f.filterCausal(c)) ASSERT_NEAR(v, 1234.5, 1e-9);
    const auto y = f.filterZeroPhase(ramp);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(y[i] - ramp[i]));
    // padding 3 effective lengths: the start-up transient has decayed to 1e-6
    // of its size (the ramp's step over the group delay, ~ 0.01 x 100 = 1)
    EXPECT_LT(worst, 1e-4);
    // without padding a filtfilt of the ramp would be off by ~1 at the ends:
    // check the padding is what makes it good (a shorter record pads less)
    std::vector<double> shortRamp(f.minSamples());
    for (std::size_t i = 0; i < shortRamp.size(); ++i) shortRamp[i] = 0.01 * i;
    const auto ys = f.filterZeroPhase(shortRamp);
    double worstShort = 0;
    for (std::size_t i = 0; i < ys.size(); ++i) worstShort = std::max(worstShort, std::abs(ys[i] - shortRamp[i]));
    std::cout << "[ measured ] zero-phase ramp, max error over the record: " << worst << " (padding "
              << f.paddingLength() << "), with a record of minSamples() = " << f.minSamples() << ": " << worstShort
              << "\n";
    // a transient of size ~ slope x group delay (~0.5) decays to 1 % over
    // the effective length: 5e-3; measured ~3e-4 (the steady-state start helps)
    EXPECT_LT(worstShort, 5e-3);
}

TEST(ChebyshevFilter, TooFewSamplesAndNyquistAreErrors)
{
    const auto f = paperFilter();
    const std::vector<double> x(f.minSamples() - 1, 1.0);
    const std::string m = errorOf([&] { f.filterZeroPhase(x); });
    EXPECT_TRUE(contains(m, "needs at least " + std::to_string(f.minSamples()) + " samples")) << m;
    EXPECT_TRUE(contains(errorOf([&] { f.filterCausal(x); }), "needs at least")) << m;
    EXPECT_EQ(f.filterCausal(std::vector<double>(f.minSamples(), 1.0)).size(), f.minSamples());

    const std::string ny = errorOf([] { ChebyshevLowPass_Smith1997(5, 500, 1, 1000); });
    EXPECT_TRUE(contains(ny, "Nyquist frequency 500 Hz")) << ny;
    EXPECT_TRUE(contains(errorOf([] { ChebyshevLowPass_Smith1997(0, 10, 1, 1000); }), "order 0"));
    EXPECT_TRUE(contains(errorOf([] { ChebyshevLowPass_Smith1997(5, 10, 0, 1000); }), "ripple"));
}

// Irregular sampling: times i dt + d_i, d_i uniform in +-0.15 dt (intervals
// within +-30 % of dt = 1 ms), ends on the grid; a smooth signal (3 Hz + 7 Hz
// + mean), resampled onto the 1 ms grid (-dt 1e-3) and filtered, vs the same
// signal sampled on the grid. Bound: linear interpolation errs by at most
// e = h^2/8 max|x''| (h the longest interval), and a filter pass amplifies a
// bounded error at most by ||h||_1 (the impulse response's l1 norm): causal
// ||h||_1 e, zero-phase ||h||_1^2 e (the ends are exact, so the reflected
// padding has errors <= e too).
TEST(ChebyshevFilter, IrregularSamplingMatchesRegularWithinInterpolationBound)
{
    const double dt = 1e-3;
    const std::size_t n = 10001;
    auto signal = [](double t) { return 2.0 + std::sin(2 * pi * 3 * t) + 0.5 * std::sin(2 * pi * 7 * t + 1); };
    const double curvature = std::pow(2 * pi * 3, 2) + 0.5 * std::pow(2 * pi * 7, 2);

    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    SeriesBlock irr, reg;
    irr.columnNames = reg.columnNames = {"Time", "p0"};
    irr.values.resize(1);
    reg.values.resize(1);
    double hMax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double t = (i + ((i == 0 || i + 1 == n) ? 0.0 : jitter(rng))) * dt;
        if (i > 0) hMax = std::max(hMax, t - irr.time.back());
        irr.time.push_back(t);
        irr.values[0].push_back(signal(t));
        reg.time.push_back(i * dt);
        reg.values[0].push_back(signal(i * dt));
    }
    EXPECT_GT(hMax, 1.25 * dt);
    EXPECT_LE(hMax, 1.3 * dt);
    EXPECT_NEAR(medianInterval(irr.time), dt, 0.01 * dt);

    const auto f = paperFilter();
    std::vector<double> imp(20000, 0.0);
    imp[1] = 1;
    double l1 = 0;
    for (double v : f.filterCausal(imp)) l1 += std::abs(v);
    const double e = hMax * hMax / 8 * curvature;

    std::ostringstream log;
    for (bool causal : {false, true})
    {
        ChebyshevFilterSettings s;
        s.order = 5;
        s.cutoff = 10;
        s.causal = causal;
        ChebyshevFilterSettings sIrr = s;
        sIrr.dt = dt;
        FilteredBlockInfo info;
        const auto a = filterSeriesBlock(irr, sIrr, "irregular", "", log, &info);
        EXPECT_TRUE(info.resampled);
        const auto b = filterSeriesBlock(reg, s, "regular", "", log, &info);
        EXPECT_FALSE(info.resampled);
        ASSERT_EQ(a.nRows(), n);
        ASSERT_EQ(b.nRows(), n);
        double worst = 0, worstIn = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            EXPECT_NEAR(a.time[i], b.time[i], 1e-12);
            worst = std::max(worst, std::abs(a.values[0][i] - b.values[0][i]));
        }
        // the unfiltered interpolation error itself
        const auto r = resampleLinear(irr.time, irr.values[0], uniformGrid(0, (n - 1) * dt, dt));
        for (std::size_t i = 0; i < n; ++i) worstIn = std::max(worstIn, std::abs(r[i] - reg.values[0][i]));
        EXPECT_LE(worstIn, e);
        const double bound = (causal ? l1 : l1 * l1) * e;
        EXPECT_LE(worst, bound);
        std::cout << "[ measured ] irregular vs regular (" << (causal ? "causal" : "zero-phase")
                  << "): max difference " << worst << ", bound " << bound << " (interpolation error " << worstIn
                  << " <= h^2/8 max|x''| = " << e << ", ||h||_1 = " << l1 << ")\n";
    }
    // nearest-sample "resampling" would err by ~ h/2 max|x'| = 0.03 >> the bound
    EXPECT_LT(l1 * l1 * e, 0.5 * 0.3 * dt * (2 * pi * 3 + 0.5 * 2 * pi * 7));
}

TEST(ChebyshevFilter, UniformGridAndInterpolation)
{
    const std::vector<double> t{0.0, 0.1, 0.25, 0.3, 0.5};
    const std::vector<double> x{0.0, 1.0, 2.5, 3.0, 5.0};   // x = 10 t: linear, reproduced exactly
    const auto g = uniformGrid(0, 0.5, 0.1);
    EXPECT_EQ(g.n, 6u);
    const auto r = resampleLinear(t, x, g);
    for (std::size_t k = 0; k < g.n; ++k) EXPECT_NEAR(r[k], 10 * g.time(k), 1e-12);
    EXPECT_NEAR(medianInterval(t), 0.125, 1e-12);   // intervals 0.1 0.15 0.05 0.2: mean of the middle two
    EXPECT_NEAR(medianInterval(std::vector<double>{0, 1, 3, 4}), 1.0, 1e-12);
    EXPECT_TRUE(onUniformGrid(std::vector<double>{1.0, 1.5, 2.0002}, 0.5, 1e-3));
    EXPECT_FALSE(onUniformGrid(std::vector<double>{1.0, 1.5, 2.01}, 0.5, 1e-3));
}

// ---- the probe-stream layer --------------------------------------------------

namespace
{

//- A regular noisy-free series as text: header lines + rows "t a b"
std::string series(const std::string& header, std::size_t n, double dt, double t0 = 0)
{
    std::ostringstream os;
    os << header;
    char buf[128];
    for (std::size_t i = 0; i < n; ++i)
    {
        const double t = t0 + i * dt;
        std::snprintf(buf, sizeof buf, "%.10g %.10g %.10g\n", t, 100 + std::sin(2 * pi * 2 * t), std::cos(2 * pi * t));
        os << buf;
    }
    return os.str();
}

std::string runStream(const std::string& text, const ChebyshevFilterSettings& s, std::string* log = nullptr)
{
    std::istringstream is(text);
    std::ostringstream l;
    auto out = filterSeriesStream(is, "probe.dat", s, l);
    if (log) *log = l.str();
    return out;
}

} // namespace

TEST(ChebyshevFilter, StreamKeepsHeadersAndFiltersEachBlock)
{
    const std::string text = series("# wallPressure p\n# Probe 0 (3.22 0.16)\n# Time              p0    p1\n", 3000, 1e-3)
                           + "\n" + series("# gauges h\n# Time h0 h1\n", 2000, 2e-3, 0.5) + "\n";
    std::string log;
    const std::string out = runStream(text, paperSettings(), &log);
    std::istringstream is(out);
    const auto blocks = readSeriesBlocks(is, "out");
    ASSERT_EQ(blocks.size(), 2u);
    EXPECT_EQ(blocks[0].headerLines.size(), 4u);
    EXPECT_EQ(blocks[0].headerLines[0], "# wallPressure p");
    EXPECT_EQ(blocks[0].headerLines[1], "# Probe 0 (3.22 0.16)");
    EXPECT_TRUE(contains(blocks[0].headerLines[2], "chebyshevFilter: Type-I Chebyshev low-pass, order 5"));
    EXPECT_TRUE(contains(blocks[0].headerLines[2], "grid step 0.001 s"));
    EXPECT_TRUE(contains(blocks[0].headerLines[2], "zero-phase"));
    EXPECT_EQ(blocks[0].headerLines[3], "# Time              p0    p1");
    EXPECT_TRUE(blocks[0].namedColumns);
    EXPECT_EQ(blocks[0].nRows(), 3000u);
    EXPECT_TRUE(blocks[0].blankAfter);
    EXPECT_EQ(blocks[1].headerLines[0], "# gauges h");
    EXPECT_TRUE(contains(blocks[1].headerLines[1], "grid step 0.002 s"));
    EXPECT_EQ(blocks[1].nRows(), 2000u);
    EXPECT_DOUBLE_EQ(blocks[1].time.front(), 0.5);
    // 2 Hz passes, squared ripple band; values filtered (not copied)
    const double a = fitSine(blocks[0].values[0], 1000, 2, 1000, 2000).first;
    EXPECT_GT(a, std::pow(10.0, -2.0 / 20));
    EXPECT_LT(a, 1.0);
    EXPECT_GT(std::abs(a - 1.0), 1e-3);
    EXPECT_TRUE(contains(log, "block 2 (gauges h)")) << log;
    EXPECT_TRUE(contains(log, "designed order 5")) << log;
}

TEST(ChebyshevFilter, PlainColumnsGetAColumnLine)
{
    const std::string out = runStream(series("", 2000, 1e-3), paperSettings());
    std::istringstream is(out);
    std::string l1, l2, l3;
    std::getline(is, l1);
    std::getline(is, l2);
    std::getline(is, l3);
    EXPECT_TRUE(contains(l1, "# chebyshevFilter:")) << l1;
    EXPECT_EQ(l2.substr(0, 6), "# Time");
    EXPECT_TRUE(contains(l2, "y1") && contains(l2, "y2")) << l2;
    EXPECT_EQ(l3.substr(0, 2), "0 ");
}

TEST(ChebyshevFilter, IrregularStreamIsResampledOntoTheMedianStep)
{
    // alternating intervals 0.8 ms, 1.2 ms, 1 ms: median 1 ms
    std::ostringstream os;
    os << "# Time p\n";
    double t = 0;
    const double step[3] = {0.8e-3, 1.2e-3, 1.0e-3};
    for (int i = 0; i < 3001; ++i)
    {
        os << t << " " << std::sin(2 * pi * t) << "\n";
        t += step[i % 3];
    }
    std::string log;
    const std::string out = runStream(os.str(), paperSettings(), &log);
    EXPECT_TRUE(contains(log, "grid step 0.001 s (resampled by linear interpolation: irregular input, median interval)"))
        << log;
    std::istringstream is(out);
    const auto b = readSeriesBlocks(is, "out");
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0].nRows(), 3001u);   // 3 s / 1 ms + 1
    for (std::size_t i = 0; i < b[0].nRows(); ++i) ASSERT_NEAR(b[0].time[i], i * 1e-3, 1e-12);
}

TEST(ChebyshevFilter, SkipNaNKeepsDrySpansAndBridgesGaps)
{
    std::ostringstream os;
    os << "# Time p0 p1\n";
    for (int i = 0; i < 3000; ++i)
    {
        const double t = i * 1e-3;
        const std::string p0 = i < 500 ? "nan" : std::to_string(1000 + std::sin(2 * pi * t));
        const std::string p1 = (i > 1000 && i < 1010) ? "-nan" : std::to_string(std::cos(2 * pi * t));
        os << t << " " << p0 << " " << p1 << "\n";
    }
    const std::string nanErr = errorOf([&] { runStream(os.str(), paperSettings()); });
    EXPECT_TRUE(contains(nanErr, "probe.dat:2: column 'p0' is NaN")) << nanErr;
    EXPECT_TRUE(contains(nanErr, "-skipNaN")) << nanErr;

    auto s = paperSettings();
    s.skipNaN = true;
    std::istringstream is(runStream(os.str(), s));
    const auto b = readSeriesBlocks(is, "out");
    ASSERT_EQ(b.size(), 1u);
    for (int i = 0; i < 3000; ++i)
    {
        ASSERT_EQ(std::isnan(b[0].values[0][i]), i < 500) << i;
        ASSERT_FALSE(std::isnan(b[0].values[1][i])) << i;
    }
    // the gap of p1 is bridged by interpolation and filtered: close to cos (1 Hz passes, |H|^2 ~ 0.89..1)
    EXPECT_NEAR(b[0].values[1][1005], std::cos(2 * pi * 1.005), 0.15);
}

// The impact metric (issue 13): a dry probe (NaN) wets at t_w with a one-sample spike of 3 A
// (the wetting instant), then feels a smooth impact A exp(-((t - 0.6)/0.08)^2). With -fillNaN 0
// (dry = 0 Pa gauge, the whole record filtered by the paper's 10/20 Hz filter) the filtered peak
// does not depend on where the dry stretch ends: within 1 % of A's filtered peak for t_w = 0.3,
// 0.35, 0.4 s (the spike, 1 ms wide, passes the 10 Hz filter at about 3 A x 0.02). With
// -skipNaN the record starts at the spike and the zero-phase filter's start-up returns about
// that sample: the "peak" is the spike (> 2 A), the artefact the tutorials' first-peak figures
// measured before 2026-12-24.
TEST(ChebyshevFilter, FilledDryStretchGivesAnImpactPeakIndependentOfTheWetting)
{
    const double A = 5000.0;
    auto record = [&](double tw, bool spike) {
        std::ostringstream os;
        os << "# Time p\n";
        for (int i = 0; i < 2000; ++i)
        {
            const double t = i * 1e-3;
            const bool dry = t < tw - 1e-9;
            const bool first = !dry && t < tw + 0.5e-3;
            const double v = A * std::exp(-std::pow((t - 0.6) / 0.08, 2)) + (first && spike ? 3 * A : 0.0);
            os << t << " " << (dry ? std::string("nan") : std::to_string(v)) << "\n";
        }
        return os.str();
    };
    auto peak = [&](const std::string& text, const ChebyshevFilterSettings& st) {
        std::istringstream is(runStream(text, st));
        const auto b = readSeriesBlocks(is, "out");
        double m = -1e300;
        for (double v : b.at(0).values[0]) if (std::isfinite(v)) m = std::max(m, v);
        return m;
    };
    auto fill = paperSettings();
    fill.fillNaN = 0.0;
    const double ref = peak(record(0.0, false), fill);   // the smooth impact alone, never dry
    EXPECT_GT(ref, 0.8 * A);
    for (double tw : {0.3, 0.35, 0.4})
    {
        EXPECT_NEAR(peak(record(tw, true), fill) / ref, 1.0, 0.01) << "t_w = " << tw;
        auto skip = paperSettings();
        skip.skipNaN = true;
        EXPECT_GT(peak(record(tw, true), skip), 2 * A) << "t_w = " << tw << ": the skipNaN artefact";
    }
    const std::string both = errorOf([&] {
        auto s = paperSettings();
        s.skipNaN = true;
        s.fillNaN = 0.0;
        s.check();
    });
    EXPECT_TRUE(contains(both, "not both")) << both;
}

TEST(ChebyshevFilter, BadInputMessagesNameTheLine)
{
    const auto s = paperSettings();
    // non-monotonic time on line 4 (header line 1)
    std::string m = errorOf([&] { runStream("# Time p\n0 1\n0.001 2\n0.0005 3\n0.002 4\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:4: time 0.0005 is not after the previous time 0.001 (line 3)")) << m;
    m = errorOf([&] { runStream("# Time p\n0 1\n0 2\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:3: time 0 is not after")) << m;
    // NaN time
    m = errorOf([&] { runStream("0 1\nnan 2\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:2: time is nan")) << m;
    // not a number, wrong column count
    m = errorOf([&] { runStream("# Time p\n0 1\n0.001 x\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:3: entry 2 'x' is not a number")) << m;
    m = errorOf([&] { runStream("# Time p q\n0 1 2\n0.001 1\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:3: 2 entries, expected 3 as on line 2")) << m;
    // too few samples: 100 samples at 1 kHz, the filter needs 820
    m = errorOf([&] { runStream(series("# Time p0 p1\n", 100, 1e-3), s); });
    EXPECT_TRUE(contains(m, "column 'p0': 100 samples")) << m;
    EXPECT_TRUE(contains(m, "needs at least 820")) << m;
    // cutoff at or above Nyquist: 100 Hz sampling, stopband 20 Hz fine, but -cutoff 50 Hz is not
    ChebyshevFilterSettings o;
    o.order = 3;
    o.cutoff = 50;
    m = errorOf([&] { runStream(series("# Time p0 p1\n", 5000, 1e-2), o); });
    EXPECT_TRUE(contains(m, "cutoff 50 Hz is at or above the Nyquist frequency 50 Hz")) << m;
    EXPECT_TRUE(contains(m, "grid step 0.01 s")) << m;
    m = errorOf([&] { runStream(series("# Time p0 p1\n", 5000, 0.04), s); });
    EXPECT_TRUE(contains(m, "stopband edge 20 Hz is at or above the Nyquist frequency 12.5 Hz")) << m;
    // empty input
    m = errorOf([&] { runStream("# only a comment\n", s); });
    EXPECT_TRUE(contains(m, "no data rows")) << m;
    // a single sample
    m = errorOf([&] { runStream("0 1\n", s); });
    EXPECT_TRUE(contains(m, "1 sample(s)")) << m;
    // inf value
    m = errorOf([&] { runStream("# Time p\n0 1\n0.001 inf\n", s); });
    EXPECT_TRUE(contains(m, "probe.dat:3: column 'p' is inf")) << m;
}

TEST(ChebyshevFilter, SettingsCheckIsAUsageError)
{
    auto usage = [](ChebyshevFilterSettings s) {
        try { s.check(); }
        catch (const UsageError& e) { return std::string(e.what()); }
        return std::string("no usage error");
    };
    ChebyshevFilterSettings none;
    EXPECT_TRUE(contains(usage(none), "no filter given"));
    auto both = paperSettings();
    both.order = 5;
    both.cutoff = 10;
    EXPECT_TRUE(contains(usage(both), "not both"));
    ChebyshevFilterSettings orderOnly;
    orderOnly.order = 5;
    EXPECT_TRUE(contains(usage(orderOnly), "-order needs -cutoff"));
    auto inverted = paperSettings();
    inverted.stopband = 5;
    EXPECT_TRUE(contains(usage(inverted), "-stopband 5"));
    auto lowAtt = paperSettings();
    lowAtt.attenuationDb = 0.5;
    EXPECT_TRUE(contains(usage(lowAtt), "-attenuation"));
    EXPECT_EQ(usage(paperSettings()), "no usage error");
}
