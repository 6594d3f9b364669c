#include "WallPenetrationGuard.H"

#include <algorithm>
#include <cmath>

namespace sph
{

void WallPenetrationGuard::init(const SolverData& d)
{
    const auto& P = d.p;
    segmentIds_.clear();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] != 0 && P.layer[i] == 0) segmentIds_.push_back(P.id[i]);
    std::sort(segmentIds_.begin(), segmentIds_.end());
    minDistance_ = d.schemes.minWallDistance * d.schemes.dx;
    halfLength_ = 0.5 * d.schemes.dx;
}

void WallPenetrationGuard::apply(SolverData& d)
{
    if (!active()) return;
    auto& P = d.p;
    // particles moved up to |u| dt since the cell list was built; search wide enough
    const double reach = std::hypot(halfLength_, minDistance_) + d.schemes.support();
    for (const std::int64_t sid : segmentIds_)
    {
        const std::size_t s = static_cast<std::size_t>(d.indexOfId[static_cast<std::size_t>(sid)]);
        const double fx = P.wx[s], fy = P.wy[s], nx = P.nx[s], ny = P.ny[s];
        const double tx = -ny, ty = nx;
        const double uwn = P.u[s] * nx + P.v[s] * ny;   // wall velocity along n
        d.cells.forEachRangeInBox(fx, fy, reach, [&](std::size_t b0, std::size_t b1) {
            for (std::size_t a = b0; a < b1; ++a)
            {
                if (P.kind[a] != 0) continue;
                const double rx = P.x[a] - fx, ry = P.y[a] - fy;
                const double dn = rx * nx + ry * ny;
                if (dn >= minDistance_ || dn < -d.schemes.support()) continue;
                const double dtan = rx * tx + ry * ty;
                if (std::abs(dtan) > halfLength_) continue;
                P.x[a] += (minDistance_ - dn) * nx;
                P.y[a] += (minDistance_ - dn) * ny;
                const double un = P.u[a] * nx + P.v[a] * ny;
                if (un < uwn)
                {
                    P.u[a] += (uwn - un) * nx;
                    P.v[a] += (uwn - un) * ny;
                }
                ++corrections_;
            }
        });
    }
}

} // namespace sph
