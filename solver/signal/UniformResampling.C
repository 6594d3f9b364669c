#include "UniformResampling.H"

#include "Error.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

double medianInterval(std::span<const double> t)
{
    if (t.size() < 2) throw FatalError("medianInterval: need at least two sample times");
    std::vector<double> d(t.size() - 1);
    for (std::size_t i = 0; i + 1 < t.size(); ++i) d[i] = t[i + 1] - t[i];
    const std::size_t m = d.size() / 2;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(m), d.end());
    const double upper = d[m];
    if (d.size() % 2 == 1) return upper;
    const double lower = *std::max_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(m));
    return 0.5 * (lower + upper);
}


bool onUniformGrid(std::span<const double> t, double dt, double relTol)
{
    if (t.empty()) return true;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (std::abs(t[i] - (t[0] + static_cast<double>(i) * dt)) > relTol * dt) return false;
    return true;
}


UniformGrid uniformGrid(double t0, double t1, double dt)
{
    if (!(dt > 0) || !std::isfinite(dt)) throw FatalError("uniformGrid: grid step must be > 0");
    UniformGrid g;
    g.t0 = t0;
    g.dt = dt;
    g.n = t1 >= t0 ? static_cast<std::size_t>(std::floor((t1 - t0) / dt + 1e-9)) + 1 : 0;
    return g;
}


std::vector<double> interpolateLinear(std::span<const double> t, std::span<const double> x,
                                      std::span<const double> at, double tol)
{
    if (t.size() != x.size()) throw FatalError("interpolateLinear: times and values differ in length");
    std::vector<double> out(at.size(), std::numeric_limits<double>::quiet_NaN());
    if (t.empty()) return out;
    std::size_t i = 0;
    for (std::size_t k = 0; k < at.size(); ++k)
    {
        const double g = at[k];
        if (g < t.front() - tol || g > t.back() + tol) continue;
        if (t.size() == 1)
        {
            out[k] = x[0];
            continue;
        }
        while (i + 2 < t.size() && t[i + 1] <= g) ++i;
        const double w = std::clamp((g - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
        out[k] = w == 0.0 ? x[i] : (w == 1.0 ? x[i + 1] : x[i] + w * (x[i + 1] - x[i]));
    }
    return out;
}


std::vector<double> resampleLinear(std::span<const double> t, std::span<const double> x, const UniformGrid& grid)
{
    std::vector<double> at(grid.n);
    for (std::size_t k = 0; k < grid.n; ++k) at[k] = grid.time(k);
    return interpolateLinear(t, x, at, 1e-9 * grid.dt);   // the grid's own round-off at its ends
}

} // namespace sph
