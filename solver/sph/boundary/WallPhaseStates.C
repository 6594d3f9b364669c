#include "WallPhaseStates.H"

namespace sph
{

void updateWallPhaseStates(SolverData& d)
{
    const auto& P = d.p;
    const auto& phases = d.phases.phases();
    const std::size_t np = phases.size(), n = P.size();
    d.wallPhases = np;
    if (np < 2) return;
    d.wallRho.resize(n * np);
    d.wallC.resize(n * np);
    d.wallM.resize(n * np);
    d.wallP.resize(n * np);
    const bool own = d.wallPhasePressure.size() == n * np;
    #pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < n; ++b)
    {
        if (P.isFluid(b)) continue;
        const double volume = P.m[b] / phases[P.phase[b]].rho0;
        for (std::size_t k = 0; k < np; ++k)
        {
            const Phase& ph = phases[k];
            const std::size_t q = wallPhaseIndex(b, k, np);
            const double pk = own ? d.wallPhasePressure[q] : P.p[b];
            const double r = ph.density(pk);
            d.wallP[q] = pk;
            d.wallRho[q] = r;
            d.wallC[q] = ph.soundSpeed(r);
            d.wallM[q] = volume * ph.rho0;
        }
    }
}

} // namespace sph
