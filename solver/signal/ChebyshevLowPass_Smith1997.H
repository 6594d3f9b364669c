/*---------------------------------------------------------------------------*\
  twoPhaseSph: ChebyshevLowPass_Smith1997

  Type-I Chebyshev low-pass filter of a uniformly sampled signal, as used by
  Gong et al. (2016, appendix) to remove the high-frequency pressure noise of
  SPH probes (their filter: order 5, passband edge 10 Hz, stopband edge
  20 Hz, 1 dB ripple). Magnitude response of the analog prototype, eq. (A1):

      G_n(w) = 1 / sqrt(1 + eps^2 T_n^2(w / w0)),   eps = sqrt(10^(Rp/10) - 1)

  T_n the Chebyshev polynomial of order n, Rp the passband ripple [dB] and
  w0 the cut-off: the edge of the ripple band, where G = 10^(-Rp/20). (Smith's
  program normalises the poles to the -3 dB frequency instead; here w0 is the
  paper's ripple-band edge, halfPowerFrequency() gives the -3 dB point.)

  Design:
    - analog prototype poles (w0 = 1), k = 1..n:
          p_k = -sinh(v) sin(theta_k) + j cosh(v) cos(theta_k),
          theta_k = pi (2k - 1) / (2n),  v = asinh(1/eps) / n;
    - pre-warping: the analog cut-off is W0 = (2/T) tan(w0 T / 2), so that
      the digital response at w equals the analog one at
      W = (2/T) tan(w T / 2): |H(e^{jwT})| = G_n(W / W0) exactly;
    - bilinear transform s = (2/T) (1 - z^-1) / (1 + z^-1), pole by pole:
      one second-order section (biquad) per conjugate pair, one first-order
      section for the real pole of an odd order, each with unit DC gain; the
      first section carries the overall gain (1 for odd n, 1/sqrt(1 + eps^2)
      for even n, where T_n(0)^2 = 1);
    - applied in double precision, sections in cascade, direct form II
      transposed.

  minimumOrder(): the smallest n meeting ripple Rp in the passband
  [0, fp] and attenuation As at the stopband edge fs (pre-warped
  frequencies Wx = tan(pi fx / fSampling)):

      n = ceil( acosh(sqrt((10^(As/10) - 1) / (10^(Rp/10) - 1))) / acosh(Ws / Wp) )

  With the paper's fp = 10 Hz, fs = 20 Hz, Rp = 1 dB (Ws/Wp -> 2 at high
  sampling rates) this gives n = 5 for any As in (33.9, 45.3] dB. The
  toolkit's default As = 40 dB (defaultAttenuationDb) gives n = 5 at every
  sampling rate above 88 Hz (below, Ws/Wp > 2.33 and n = 4 suffices); the
  resulting order-5 filter attenuates 45 dB at 20 Hz.

  Application:
    filterCausal(): one forward pass. The state starts at the steady state
      for the first sample (as if the signal had been constant before it),
      so a signal with a mean (a pressure of 1e4 Pa) has no start-up jump.
    filterZeroPhase(): forward-backward (filtfilt): no phase shift, the
      magnitude response is |H|^2 (ripple and attenuation in dB apply
      twice). Edge handling: odd reflection padding (2 x_0 - x_k, k = 1..L)
      of L = 3 effectiveLength() samples at both ends (at most N - 1), and
      each pass starts from the steady state of its first (padded) sample.
    effectiveLength(): samples for the envelope of the impulse response of
      the slowest pole (radius r) to decay to 1 %: ceil(ln(100) / -ln r).
      The padding of three of them reduces the edge transient to 1e-6 of its
      start. It is also minSamples(), the shortest series the filter accepts
      (a shorter one is all start-up transient).

  References:
    K. Gong, S. Shao, H. Liu, B. Wang, S.-K. Tan (2016), Two-phase SPH
      simulation of fluid-structure interactions, J. Fluids Struct. 65,
      155-179, appendix (Type-I Chebyshev filter), eq. (A1).
    S. W. Smith (1997), The Scientist and Engineer's Guide to Digital Signal
      Processing, California Technical Publishing, ch. 20 "Chebyshev
      filters" (pp. 333-342).
\*---------------------------------------------------------------------------*/
#pragma once

#include "NumberFormat.H"   // shortNumber, for the filter's messages

#include <cstdio>
#include <string>

#include <complex>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace sph
{

//- Default stopband attenuation [dB] of minimumOrder() designs (chosen so
//  that the paper's 10 Hz / 20 Hz / 1 dB specification gives order 5)
inline constexpr double defaultAttenuationDb = 40.0;

//- One section y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x;
//  a first-order section has b2 = a2 = 0
struct FilterSection
{
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
    bool firstOrder = false;
};

class ChebyshevLowPass_Smith1997
{
public:
    //- Design from order, cut-off w0 [Hz] (edge of the ripple band), ripple
    //  [dB] and sampling rate [Hz]. FatalError on order < 1 or > 40,
    //  ripple <= 0, cutoff <= 0 or cutoff >= the Nyquist frequency.
    ChebyshevLowPass_Smith1997(int order, double cutoffHz, double rippleDb, double sampleRateHz);

    //- Smallest order meeting the specification (see the header comment).
    //  FatalError unless 0 < passband < stopband < Nyquist, 0 < ripple <
    //  attenuation.
    static int minimumOrder(double passbandHz, double stopbandHz, double rippleDb, double attenuationDb,
                            double sampleRateHz);

    //- Chebyshev polynomial T_n(x) (any real x)
    static double chebyshevT(int n, double x);

    int order() const { return order_; }
    double cutoff() const { return cutoff_; }
    double ripple() const { return rippleDb_; }
    double sampleRate() const { return fs_; }
    double epsilon() const { return eps_; }
    const std::vector<FilterSection>& sections() const { return sections_; }

    //- Digital frequency response H(e^{j 2 pi f / fs})
    std::complex<double> response(double fHz) const;
    double magnitude(double fHz) const { return std::abs(response(fHz)); }

    //- Eq. (A1) at the pre-warped analog frequency of f: what magnitude()
    //  equals by construction
    double prototypeMagnitude(double fHz) const;

    //- Frequency [Hz] where |H| = 1/sqrt(2) (Smith's definition of cut-off)
    double halfPowerFrequency() const;

    //- Largest pole radius of the digital filter (< 1: stable)
    double slowestPoleRadius() const;
    //- Impulse-response decay length to 1 % [samples] (see above)
    std::size_t effectiveLength() const;
    //- Fewest samples accepted by filterCausal()/filterZeroPhase()
    std::size_t minSamples() const { return effectiveLength(); }
    //- Reflection padding of filterZeroPhase() before capping at N - 1
    std::size_t paddingLength() const { return 3 * effectiveLength(); }

    //- Causal filtering (FatalError if x.size() < minSamples())
    std::vector<double> filterCausal(std::span<const double> x) const;
    //- Zero-phase forward-backward filtering (FatalError likewise)
    std::vector<double> filterZeroPhase(std::span<const double> x) const;

    //- "Type-I Chebyshev low-pass, order 5, cutoff 10 Hz, ripple 1 dB"
    std::string describe() const;

private:
    int order_;
    double cutoff_, rippleDb_, fs_, eps_;
    std::vector<FilterSection> sections_;

    void checkLength(std::size_t n) const;
    //- Run the cascade in place; state starts at the steady state of x[0]
    void cascade(std::vector<double>& x) const;
};

} // namespace sph
