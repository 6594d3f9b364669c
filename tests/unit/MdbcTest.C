// The modified dynamic boundary (mDBC, English et al. 2022): the ghost-node
// interpolation is first-order consistent (a linear pressure field comes back
// exact at every wall particle whose ghost is well supported), its safeguards
// (dry, thinly wetted) act as documented, and a still column stays hydrostatic.
#include "CellSort.H"
#include "ModifiedDynamicBoundary_English2022.H"
#include "TankFixture.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{

//- The particles in cell order with the level-n densities the ghosts weigh by (as preSolve leaves them)
void prepare(SolverData& d)
{
    sortParticlesByCell(d);
    d.rhon = d.p.rho;
}

ModifiedDynamicBoundary_English2022 mdbc(const std::string& entries = "")
{
    return ModifiedDynamicBoundary_English2022(Dictionary::parse("type mDBC; " + entries, "sphSchemes"));
}

} // namespace

// A linear field p = p0 + a x + b y over the fluid (the particles' own lattice, any densities):
// the corrected interpolation at the ghost and its gradient give p at the wall particle itself
// to round-off, for every wall particle whose ghost is well conditioned (all those of the first
// two layers below the water away from the free surface). The hydrostatic mode gives
// p_g + rho (g . (r_b - r_g)) instead, which differs for this field (the test can fail).
TEST(Mdbc, LinearPressureFieldExtrapolatedExactly)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "mDBC");
    SolverData& d = s.data();
    prepare(d);
    auto& P = d.p;
    const double p0 = 2000, a = 300, b = -9000;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i)) P.p[i] = p0 + a * P.x[i] + b * P.y[i];
    const auto gradient = mdbc(), hydrostatic = mdbc("extrapolation hydrostatic;");
    int checked = 0, hydroOff = 0;
    const CubicSpline K(d.schemes.h);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i) || P.layer[i] > 1 || P.y[i] > 0.2) continue;
        const auto g = gradient.ghost(d, K, i);
        if (g.mode != ModifiedDynamicBoundary_English2022::Ghost::corrected) continue;
        const double exact = p0 + a * P.x[i] + b * P.y[i];
        EXPECT_NEAR(g.p, exact, 1e-9 * std::abs(p0)) << "wall particle at " << P.x[i] << ", " << P.y[i];
        const auto h = hydrostatic.ghost(d, K, i);
        if (std::abs(h.p - exact) > 1.0) ++hydroOff;
        ++checked;
    }
    // bottom and side walls of two layers below y = 0.2: every one of them is well conditioned
    EXPECT_GT(checked, 2 * 20 + 2 * 2 * 10);
    EXPECT_GT(hydroOff, checked / 2);
}

// Safeguards: a ghost with no fluid in its support gives the wall particle chi (switched off);
// one with a single fluid particle 1.5 h from it (sum V W = 0.02 < 0.1; one particle at the
// ghost itself gives 0.27 with this kernel) the Shepard value, never below chi.
TEST(Mdbc, DryAndThinlyWettedGhosts)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "mDBC");
    SolverData& d = s.data();
    auto& P = d.p;
    // the side wall's particles well above the water (H 0.3, walls to 0.4, the top row at y 0.39): dry
    prepare(d);
    const CubicSpline K(d.schemes.h);
    const auto m = mdbc();
    std::size_t top = P.size();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i) && P.layer[i] == 0 && P.nx[i] > 0.99 && P.y[i] > 0.385) top = i;
    ASSERT_LT(top, P.size());
    auto g = m.ghost(d, K, top);
    EXPECT_EQ(g.mode, ModifiedDynamicBoundary_English2022::Ghost::dry);
    EXPECT_DOUBLE_EQ(g.p, 0.0);
    // one fluid particle 1.5 h from the ghost of that wall particle, in tension: the wall stays at chi
    std::size_t f = 0;
    while (!P.isFluid(f)) ++f;
    P.x[f] = 2.0 * P.wx[top] - P.x[top] + 1.5 * d.schemes.h;
    P.y[f] = 2.0 * P.wy[top] - P.y[top];
    P.p[f] = -5000.0;
    prepare(d);
    for (top = 0; top < P.size(); ++top)
        if (!P.isFluid(top) && P.layer[top] == 0 && P.nx[top] > 0.99 && P.y[top] > 0.385) break;
    g = m.ghost(d, K, top);
    EXPECT_EQ(g.mode, ModifiedDynamicBoundary_English2022::Ghost::thin);
    EXPECT_GT(g.volumeSum, 0.0);
    EXPECT_LT(g.volumeSum, 0.1);
    EXPECT_DOUBLE_EQ(g.p, 0.0);
}

// The still column of the other treatments' tests: bottom wall within 2 % of rho g H, spurious
// speeds below 2 % of sqrt(g H), no fluid behind a wall.
TEST(Mdbc, StillWaterStaysHydrostatic)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "mDBC");
    sphtest::runTo(s, 1.0);
    const auto& P = s.particles();
    const double H = 0.3, ref = 1000 * 9.81 * H;
    double sum = 0, vmax = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.kind[i] == 0)
        {
            vmax = std::max(vmax, std::hypot(P.u[i], P.v[i]));
            ASSERT_GT(P.y[i], 0.0); ASSERT_GT(P.x[i], 0.0); ASSERT_LT(P.x[i], 0.4);
        }
        else if (P.layer[i] == 0 && P.ny[i] > 0.99 && P.x[i] > 0.1 && P.x[i] < 0.3)
        {
            sum += P.p[i] - P.rho[i] * 9.81 * (P.wy[i] - P.y[i]);
            ++n;
        }
    }
    EXPECT_NEAR(sum / n / ref, 1.0, 0.02);
    EXPECT_LT(vmax, 0.02 * std::sqrt(9.81 * H));
    std::cout << "mDBC: bottom wall p / rho g H = " << sum / n / ref << ", max speed " << vmax << " m/s\n";
}
