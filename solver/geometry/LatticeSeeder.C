#include "LatticeSeeder.H"

#include "Error.H"

#include <cmath>

namespace sph
{

std::vector<Vector2> seedLattice(const PolygonRegion& region, double dx, const std::optional<Vector2>& origin)
{
    if (!(dx > 0.0)) throw FatalError("seedLattice: particle spacing must be positive");
    std::vector<Vector2> pts;
    const BoundingBox& b = region.bounds();
    if (b.empty()) return pts;
    const Vector2 o = origin ? *origin : b.min;

    // lattice index ranges covering the bounding box
    const auto first = [dx](double lo, double o0) { return static_cast<long>(std::floor((lo - o0) / dx - 0.5)) - 1; };
    const auto last = [dx](double hi, double o0) { return static_cast<long>(std::ceil((hi - o0) / dx - 0.5)) + 1; };
    const long i0 = first(b.min[0], o[0]), i1 = last(b.max[0], o[0]);
    const long j0 = first(b.min[1], o[1]), j1 = last(b.max[1], o[1]);
    const double nCells = double(i1 - i0 + 1) * double(j1 - j0 + 1);
    if (nCells > 2e9)
        throw FatalError("seedLattice: more than 2e9 lattice nodes in the bounding box (dx = "
                         + std::to_string(dx) + " too small for the geometry?)");

    for (long j = j0; j <= j1; ++j)
    {
        const double y = o[1] + (double(j) + 0.5) * dx;
        const std::vector<double> xs = region.crossings(y);
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
        {
            // nodes strictly inside [xs[k], xs[k+1]]
            long ia = static_cast<long>(std::ceil((xs[k] - o[0]) / dx - 0.5));
            long ib = static_cast<long>(std::floor((xs[k + 1] - o[0]) / dx - 0.5));
            if (o[0] + (double(ia) + 0.5) * dx <= xs[k]) ++ia;
            if (o[0] + (double(ib) + 0.5) * dx >= xs[k + 1]) --ib;
            for (long i = std::max(ia, i0); i <= std::min(ib, i1); ++i)
                pts.push_back({o[0] + (double(i) + 0.5) * dx, y});
        }
    }
    return pts;
}

} // namespace sph
