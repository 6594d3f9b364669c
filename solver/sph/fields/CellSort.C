#include "CellSort.H"

#include <type_traits>

namespace sph
{

void updateParticleIndex(SolverData& d)
{
    const auto& P = d.p;
    for (std::size_t i = 0; i < P.size(); ++i)
        d.indexOfId[static_cast<std::size_t>(P.id[i])] = static_cast<std::int64_t>(i);
}

void sortParticlesByCell(SolverData& d)
{
    auto& P = d.p;
    d.cells.build(P.x, P.y);
    if (d.canonicalOrder) d.cells.orderCellsBy(P.id);
    if (d.cells.isIdentity()) return;
    const auto& order = d.cells.order();
    const std::size_t n = order.size();
    auto gather = [&](auto& a, auto& tmp) {
        tmp.resize(n);
        #pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) tmp[i] = a[order[i]];
        a.swap(tmp);
    };
    P.forEachReal([&](const char*, std::vector<double>& a) { gather(a, d.sortBuf); });
    P.forEachInt([&](const char*, auto& a) {
        using V = std::remove_reference_t<decltype(a)>;
        if constexpr (std::is_same_v<V, std::vector<std::int32_t>>) gather(a, d.sortI32);
        else if constexpr (std::is_same_v<V, std::vector<std::uint8_t>>) gather(a, d.sortU8);
        else gather(a, d.sortI64);
    });
    d.cells.markSorted();
    if (d.indexOfId.size() >= P.size()) updateParticleIndex(d);
}

} // namespace sph
