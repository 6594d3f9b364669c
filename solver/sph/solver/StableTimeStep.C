#include "StableTimeStep.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

void StableTimeStep::init(const SolverData& d, bool dynamicWalls)
{
    // phases present (fluid, and the walls' for dynamic walls: their pressure
    // follows their own EOS from the continuity of all their neighbours)
    const auto& P = d.p;
    std::vector<std::size_t> nFluidOf(d.phases.size(), 0), nWallOf(d.phases.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
        ++(P.isFluid(i) ? nFluidOf : nWallOf)[static_cast<std::size_t>(P.phase[i])];
    const auto nFluidPhases = std::count_if(nFluidOf.begin(), nFluidOf.end(), [](std::size_t c) { return c > 0; });
    interfaceModulus_ = 0.0;
    if (nFluidPhases > 1)
        for (std::size_t k = 0; k < nFluidOf.size(); ++k)
            if (nFluidOf[k] > 0 || (dynamicWalls && nWallOf[k] > 0))
                interfaceModulus_ = std::max(interfaceModulus_, d.phases[k].gamma * d.phases[k].B);
}

double StableTimeStep::maxDeltaT(const SolverData& d, double maxCo) const
{
    const auto& P = d.p;
    const auto& phases = d.phases.phases();
    const double h = d.schemes.h;
    const double gmag = std::hypot(d.g[0], d.g[1]);
    double minCfl = std::numeric_limits<double>::max();
    double maxAcc = gmag;
    double maxNu = 0.0;
    for (const auto& ph : phases) maxNu = std::max(maxNu, ph.nu);
    const std::size_t n = P.size();
    const double K = interfaceModulus_;
    #pragma omp parallel for reduction(min : minCfl) reduction(max : maxAcc) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!P.isFluid(i)) continue;
        double c = phases[P.phase[i]].soundSpeed(P.rho[i]);
        // two phases: a light particle next to a stiff phase oscillates with
        // c^2 ~ K_stiff / rho_light (see the header)
        if (K > 0.0) c = std::max(c, std::sqrt(K / P.rho[i]));
        const double uu = std::hypot(P.u[i], P.v[i]);
        minCfl = std::min(minCfl, h / (c + uu));
        maxAcc = std::max(maxAcc, std::hypot(P.ax[i], P.ay[i]));
    }
    double dt = maxCo * minCfl;                                   // eq. (14)
    if (maxAcc > 0) dt = std::min(dt, 0.25 * std::sqrt(h / maxAcc));  // body force (Monaghan 1992)
    if (maxNu > 0) dt = std::min(dt, 0.125 * h * h / maxNu);       // viscous diffusion
    return dt;
}

} // namespace sph
