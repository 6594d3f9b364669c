#include "ChebyshevLowPass_Smith1997.H"

#include "Error.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sph
{
namespace
{

//- Pre-warped analog frequency of f, in units of 2/T: tan(pi f / fs)
double prewarp(double fHz, double fs) { return std::tan(std::numbers::pi * fHz / fs); }

} // namespace


ChebyshevLowPass_Smith1997::ChebyshevLowPass_Smith1997(int order, double cutoffHz, double rippleDb,
                                                       double sampleRateHz)
:   order_(order), cutoff_(cutoffHz), rippleDb_(rippleDb), fs_(sampleRateHz), eps_(0)
{
    if (order < 1 || order > 40)
        throw FatalError("Chebyshev filter: order " + std::to_string(order) + " out of range [1, 40]");
    if (!(rippleDb > 0) || !std::isfinite(rippleDb))
        throw FatalError("Chebyshev filter: ripple " + shortNumber(rippleDb) + " dB must be > 0");
    if (!(sampleRateHz > 0) || !std::isfinite(sampleRateHz))
        throw FatalError("Chebyshev filter: sampling rate " + shortNumber(sampleRateHz) + " Hz must be > 0");
    if (!(cutoffHz > 0))
        throw FatalError("Chebyshev filter: cutoff " + shortNumber(cutoffHz) + " Hz must be > 0");
    if (cutoffHz >= 0.5 * sampleRateHz)
        throw FatalError("Chebyshev filter: cutoff " + shortNumber(cutoffHz) + " Hz is at or above the Nyquist frequency "
                         + shortNumber(0.5 * sampleRateHz) + " Hz (sampling rate " + shortNumber(sampleRateHz) + " Hz)");

    eps_ = std::sqrt(std::pow(10.0, rippleDb / 10.0) - 1.0);
    const double v = std::asinh(1.0 / eps_) / order;
    const double K = prewarp(cutoffHz, sampleRateHz);   // analog cut-off W0 T / 2
    const double sh = std::sinh(v), ch = std::cosh(v);

    // conjugate pairs k = 1..n/2 (cos theta_k > 0), each a unit-DC-gain biquad
    for (int k = 1; 2 * k <= order; ++k)
    {
        const double theta = std::numbers::pi * (2 * k - 1) / (2.0 * order);
        const double sigma = sh * std::sin(theta);          // -Re(p_k) > 0
        const double omega = ch * std::cos(theta);          //  Im(p_k)
        const double m2K2 = (sigma * sigma + omega * omega) * K * K;
        const double a0 = 1.0 + 2.0 * sigma * K + m2K2;
        FilterSection s;
        s.b0 = m2K2 / a0;
        s.b1 = 2.0 * m2K2 / a0;
        s.b2 = m2K2 / a0;
        s.a1 = 2.0 * (m2K2 - 1.0) / a0;
        s.a2 = (1.0 - 2.0 * sigma * K + m2K2) / a0;
        sections_.push_back(s);
    }
    // the real pole -sinh(v) of an odd order: a first-order section
    if (order % 2 == 1)
    {
        const double sK = sh * K;
        FilterSection s;
        s.firstOrder = true;
        s.b0 = sK / (1.0 + sK);
        s.b1 = sK / (1.0 + sK);
        s.a1 = (sK - 1.0) / (1.0 + sK);
        sections_.push_back(s);
    }
    // overall gain: G(0) = 1 / sqrt(1 + eps^2 T_n(0)^2)
    if (order % 2 == 0)
    {
        const double g = 1.0 / std::sqrt(1.0 + eps_ * eps_);
        sections_.front().b0 *= g;
        sections_.front().b1 *= g;
        sections_.front().b2 *= g;
    }
}


int ChebyshevLowPass_Smith1997::minimumOrder(double passbandHz, double stopbandHz, double rippleDb,
                                             double attenuationDb, double sampleRateHz)
{
    const double nyquist = 0.5 * sampleRateHz;
    if (!(passbandHz > 0) || !(stopbandHz > passbandHz))
        throw FatalError("Chebyshev filter: need 0 < passband edge < stopband edge, found passband "
                         + shortNumber(passbandHz) + " Hz, stopband " + shortNumber(stopbandHz) + " Hz");
    if (!(rippleDb > 0) || !(attenuationDb > rippleDb))
        throw FatalError("Chebyshev filter: need 0 < ripple < attenuation, found ripple " + shortNumber(rippleDb)
                         + " dB, attenuation " + shortNumber(attenuationDb) + " dB");
    if (passbandHz >= nyquist)
        throw FatalError("Chebyshev filter: passband edge " + shortNumber(passbandHz)
                         + " Hz is at or above the Nyquist frequency " + shortNumber(nyquist) + " Hz (sampling rate "
                         + shortNumber(sampleRateHz) + " Hz)");
    if (stopbandHz >= nyquist)
        throw FatalError("Chebyshev filter: stopband edge " + shortNumber(stopbandHz)
                         + " Hz is at or above the Nyquist frequency " + shortNumber(nyquist) + " Hz (sampling rate "
                         + shortNumber(sampleRateHz) + " Hz)");
    const double ratio = prewarp(stopbandHz, sampleRateHz) / prewarp(passbandHz, sampleRateHz);
    const double d = std::sqrt((std::pow(10.0, attenuationDb / 10.0) - 1.0) / (std::pow(10.0, rippleDb / 10.0) - 1.0));
    const double n = std::acosh(d) / std::acosh(ratio);
    // a spec met exactly by an integer order must not round up
    return std::max(1, static_cast<int>(std::ceil(n * (1.0 - 1e-12))));
}


double ChebyshevLowPass_Smith1997::chebyshevT(int n, double x)
{
    if (std::abs(x) <= 1.0) return std::cos(n * std::acos(x));
    const double c = std::cosh(n * std::acosh(std::abs(x)));
    return (x < 0 && n % 2 == 1) ? -c : c;
}


std::complex<double> ChebyshevLowPass_Smith1997::response(double fHz) const
{
    const std::complex<double> zi = std::polar(1.0, -2.0 * std::numbers::pi * fHz / fs_);   // z^-1
    std::complex<double> h = 1.0;
    for (const auto& s : sections_)
        h *= (s.b0 + zi * (s.b1 + zi * s.b2)) / (1.0 + zi * (s.a1 + zi * s.a2));
    return h;
}


double ChebyshevLowPass_Smith1997::prototypeMagnitude(double fHz) const
{
    const double x = prewarp(fHz, fs_) / prewarp(cutoff_, fs_);
    const double t = chebyshevT(order_, x);
    return 1.0 / std::sqrt(1.0 + eps_ * eps_ * t * t);
}


double ChebyshevLowPass_Smith1997::halfPowerFrequency() const
{
    const double x = eps_ <= 1.0 ? std::cosh(std::acosh(1.0 / eps_) / order_) : std::cos(std::acos(1.0 / eps_) / order_);
    return fs_ / std::numbers::pi * std::atan(x * prewarp(cutoff_, fs_));
}


double ChebyshevLowPass_Smith1997::slowestPoleRadius() const
{
    double r = 0;
    for (const auto& s : sections_)
    {
        if (s.firstOrder)
        {
            r = std::max(r, std::abs(s.a1));
            continue;
        }
        const double disc = s.a1 * s.a1 - 4.0 * s.a2;
        if (disc < 0) r = std::max(r, std::sqrt(s.a2));
        else r = std::max({r, std::abs(0.5 * (-s.a1 + std::sqrt(disc))), std::abs(0.5 * (-s.a1 - std::sqrt(disc)))});
    }
    return r;
}


std::size_t ChebyshevLowPass_Smith1997::effectiveLength() const
{
    const double r = slowestPoleRadius();
    if (r <= 0) return 1;
    return static_cast<std::size_t>(std::ceil(std::log(100.0) / -std::log(r)));
}


void ChebyshevLowPass_Smith1997::checkLength(std::size_t n) const
{
    if (n < minSamples())
        throw FatalError(describe() + " at " + shortNumber(fs_) + " Hz needs at least " + std::to_string(minSamples())
                         + " samples (" + shortNumber(minSamples() / fs_)
                         + " s: its effective length, the impulse-response decay to 1 %), found "
                         + std::to_string(n));
}


void ChebyshevLowPass_Smith1997::cascade(std::vector<double>& x) const
{
    if (x.empty()) return;
    for (const auto& s : sections_)
    {
        // steady state for a constant input x[0] (direct form II transposed)
        const double u = x[0];
        const double y0 = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2) * u;
        double z2 = s.b2 * u - s.a2 * y0;
        double z1 = s.b1 * u - s.a1 * y0 + z2;
        if (s.firstOrder)
        {
            for (double& v : x)
            {
                const double in = v;
                const double y = s.b0 * in + z1;
                z1 = s.b1 * in - s.a1 * y;
                v = y;
            }
        }
        else
        {
            for (double& v : x)
            {
                const double in = v;
                const double y = s.b0 * in + z1;
                z1 = s.b1 * in - s.a1 * y + z2;
                z2 = s.b2 * in - s.a2 * y;
                v = y;
            }
        }
    }
}


std::vector<double> ChebyshevLowPass_Smith1997::filterCausal(std::span<const double> x) const
{
    checkLength(x.size());
    std::vector<double> y(x.begin(), x.end());
    cascade(y);
    return y;
}


std::vector<double> ChebyshevLowPass_Smith1997::filterZeroPhase(std::span<const double> x) const
{
    checkLength(x.size());
    const std::size_t n = x.size();
    const std::size_t pad = std::min(paddingLength(), n - 1);
    // odd reflection about both end points
    std::vector<double> y;
    y.reserve(n + 2 * pad);
    for (std::size_t k = pad; k >= 1; --k) y.push_back(2.0 * x[0] - x[k]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t k = 1; k <= pad; ++k) y.push_back(2.0 * x[n - 1] - x[n - 1 - k]);

    cascade(y);
    std::reverse(y.begin(), y.end());
    cascade(y);
    std::reverse(y.begin(), y.end());
    return std::vector<double>(y.begin() + static_cast<std::ptrdiff_t>(pad),
                               y.begin() + static_cast<std::ptrdiff_t>(pad + n));
}


std::string ChebyshevLowPass_Smith1997::describe() const
{
    return "Type-I Chebyshev low-pass, order " + std::to_string(order_) + ", cutoff " + shortNumber(cutoff_) + " Hz, ripple "
         + shortNumber(rippleDb_) + " dB";
}

} // namespace sph
