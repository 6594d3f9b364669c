// MLS density re-initialisation (Colagrossi & Landrini 2003) reproduces a
// linear density field exactly, also next to a free surface where the
// kernel is truncated, and never mixes phases.
#include "CellSort.H"
#include "Kernels.H"
#include "MlsReinit_ColagrossiLandrini2003.H"

#include <gtest/gtest.h>

using namespace sph;

namespace
{

SolverData latticeWithLinearDensity(double dx, int nx, int ny, bool twoPhase)
{
    SolverData d;
    d.schemes.dx = dx;
    d.schemes.hByDx = 1.3;
    d.schemes.h = 1.3 * dx;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            const bool air = twoPhase && j >= ny / 2;
            const double rho = air ? 1.0 + 0.1 * x : 1000.0 + 50.0 * x - 80.0 * y;
            // masses from a *different* density so the volumes m/rho carry
            // the linear field: m_b = rho_b dx^2 (the seeding convention)
            d.p.push(x, y, rho * dx * dx, rho, ParticleKind::fluid, air ? 1 : 0);
        }
    d.cells.setDomain(-0.1, -0.1, nx * dx + 0.1, ny * dx + 0.1, 2 * d.schemes.h);
    sortParticlesByCell(d);
    return d;
}

} // namespace

TEST(MlsReinit, ReproducesLinearDensityEverywhere)
{
    SolverData d = latticeWithLinearDensity(0.01, 30, 20, false);
    const auto before = d.p.rho;
    std::vector<double> buf;
    mlsReinitialise(d, CubicSpline(d.schemes.h), buf);
    // exact up to round-off (1e-9 relative), including corner and edge
    // particles, since first-order MLS reproduces linear fields exactly
    for (std::size_t i = 0; i < d.p.size(); ++i)
        EXPECT_NEAR(d.p.rho[i], before[i], 1e-9 * before[i]) << "particle at " << d.p.x[i] << " " << d.p.y[i];
}

TEST(MlsReinit, PerPhaseKeepsTheDensityJump)
{
    SolverData d = latticeWithLinearDensity(0.01, 20, 20, true);
    const auto before = d.p.rho;
    std::vector<double> buf;
    mlsReinitialise(d, WendlandC2(d.schemes.h), buf);
    for (std::size_t i = 0; i < d.p.size(); ++i)
        EXPECT_NEAR(d.p.rho[i], before[i], 1e-9 * before[i]);
}
