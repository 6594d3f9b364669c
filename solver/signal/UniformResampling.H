/*---------------------------------------------------------------------------*\
  twoPhaseSph: UniformResampling

  Irregularly sampled series onto a uniform time grid, for filters that need
  a constant step (Gong et al. 2016 could filter only regular series, and
  their variable-time-step output stayed noisy: the two-phase dam break,
  Fig. 11).

  The grid starts at the first sample time t0 and has step dt; its last
  point is the last t0 + k dt not after the last sample time (within 1e-9
  dt). Values come from linear interpolation between the two neighbouring
  samples. Its error for a smooth signal x(t) is at most

      max |x - x_interp| <= h^2 / 8 max |x''|,   h = largest sample interval,

  and a grid point that coincides with a sample gets the sample exactly.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace sph
{

struct UniformGrid
{
    double t0 = 0;
    double dt = 0;
    std::size_t n = 0;

    double time(std::size_t k) const { return t0 + static_cast<double>(k) * dt; }
};

//- Median of the intervals t[i+1] - t[i] (at least two times; for an even
//  number of intervals the mean of the two middle ones)
double medianInterval(std::span<const double> t);

//- Do the times lie on t.front() + i dt within relTol dt?
bool onUniformGrid(std::span<const double> t, double dt, double relTol);

//- The grid of step dt from t0 up to t1 (see the header comment)
UniformGrid uniformGrid(double t0, double t1, double dt);

//- Linear interpolation of the samples (t strictly increasing, x finite) at
//  the grid times; NaN at grid times outside [t.front(), t.back()]
std::vector<double> resampleLinear(std::span<const double> t, std::span<const double> x, const UniformGrid& grid);

//- The same at the given increasing times (NaN outside the samples' span,
//  with a round-off allowance of tol)
std::vector<double> interpolateLinear(std::span<const double> t, std::span<const double> x,
                                      std::span<const double> at, double tol);

} // namespace sph
