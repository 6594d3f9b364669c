#include "DynamicBoundary_GomezGesteira2004.H"

namespace sph
{

void DynamicBoundary_GomezGesteira2004::updateWalls(SolverData& d)
{
    auto& P = d.p;
    const std::size_t n = P.size();
    const auto& phases = d.phases.phases();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (P.isFluid(i)) continue;
        const Phase& ph = phases[P.phase[i]];
        P.p[i] = ph.pressure(d.rhon[i]);
        d.c[i] = ph.soundSpeed(d.rhon[i]);
    }
}

} // namespace sph
