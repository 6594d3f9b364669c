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

// A phase's own ghost value (perPhase, ModifiedDynamicBoundary_English2022.H) is limited to the
// range of its particles' pressures carried hydrostatically to the wall particle. Exercised with
// one phase given as "phase 0 of two" (phase 1 has no particle and takes the value over all, the
// unlimited one). Hydrostatic water: the limit leaves every first-layer bottom particle within
// 1 Pa of the unlimited value (measured 0.88 Pa, computed: the fixture's pressures follow
// rho0 g (H - y) while its bottom row's density is 4.5e-3 above rho0 (c0 25 m/s), so that
// row's pressure carried dx down to the wall lies (rho - rho0) g dx = 0.88 Pa above the
// exact line, and the clamp lifts the wall to it). One noisy particle (the
// second row above a bottom wall particle's ghost, +20 kPa) tilts the fitted gradient, and
// carried back over 2 dx the unlimited value leaves the range by more than 1 kPa: the limited
// one is clamped to the range's end (without the clamp the test fails).
TEST(Mdbc, PhaseGhostLimitedToItsParticlesCarriedRange)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "mDBC");
    SolverData& d = s.data();
    prepare(d);
    auto& P = d.p;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i)) P.p[i] = d.phases.phases()[0].pressure(d.rhon[i]);   // as preSolve sets them
    const CubicSpline K(d.schemes.h);
    const auto m = mdbc();
    const double sup = CubicSpline::supportFactor * K.h;
    // [lo, hi] of p_f + rho_f g . (r_b - r_f) over the fluid within the support of b's ghost
    auto range = [&](std::size_t b) {
        const double xg = 2 * P.wx[b] - P.x[b], yg = 2 * P.wy[b] - P.y[b];
        double lo = 1e300, hi = -1e300;
        for (std::size_t f = 0; f < P.size(); ++f)
            if (P.isFluid(f) && std::hypot(P.x[f] - xg, P.y[f] - yg) < sup)
            {
                const double c = P.p[f] + d.rhon[f] * (d.g[0] * (P.x[b] - P.x[f]) + d.g[1] * (P.y[b] - P.y[f]));
                lo = std::min(lo, c); hi = std::max(hi, c);
            }
        return std::make_pair(lo, hi);
    };
    auto bottomWall = [&](double x) {
        std::size_t best = P.size();
        for (std::size_t i = 0; i < P.size(); ++i)
            if (!P.isFluid(i) && P.layer[i] == 0 && P.ny[i] > 0.99
                && (best == P.size() || std::abs(P.x[i] - x) < std::abs(P.x[best] - x)))
                best = i;
        return best;
    };
    double limited[2];
    int checked = 0;
    for (std::size_t b = 0; b < P.size(); ++b)
    {
        if (P.isFluid(b) || P.layer[b] != 0 || P.ny[b] < 0.99 || P.x[b] < 0.06 || P.x[b] > 0.34) continue;
        const auto g = m.ghost(d, K, b, 2, limited);
        ASSERT_EQ(g.mode, ModifiedDynamicBoundary_English2022::Ghost::corrected);
        EXPECT_NEAR(limited[0], g.p, 1.0) << "x " << P.x[b];
        EXPECT_EQ(limited[1], g.p);   // no particle of phase 1: the value over all
        ++checked;
    }
    EXPECT_GE(checked, 12);
    // the noisy particle: the fluid particle nearest (x_b, y_g + dx) above the wall particle at x 0.2
    const std::size_t b0 = bottomWall(0.2);
    const double xg = 2 * P.wx[b0] - P.x[b0], yg = 2 * P.wy[b0] - P.y[b0];
    std::size_t f0 = P.size();
    for (std::size_t f = 0; f < P.size(); ++f)
        if (P.isFluid(f) && (f0 == P.size() || std::hypot(P.x[f] - xg, P.y[f] - yg - 0.02)
                                                   < std::hypot(P.x[f0] - xg, P.y[f0] - yg - 0.02)))
            f0 = f;
    P.p[f0] += 20000.0;
    int clamped = 0;
    for (std::size_t b = 0; b < P.size(); ++b)
    {
        if (P.isFluid(b) || P.layer[b] != 0 || P.ny[b] < 0.99 || std::abs(P.x[b] - P.x[b0]) > 0.05) continue;
        const auto g = m.ghost(d, K, b, 2, limited);
        const auto [lo, hi] = range(b);
        EXPECT_GE(limited[0], lo - 1e-9 * std::abs(lo)) << "x " << P.x[b];
        EXPECT_LE(limited[0], hi + 1e-9 * std::abs(hi)) << "x " << P.x[b];
        if (g.p < lo - 1000.0 || g.p > hi + 1000.0)
        {
            ++clamped;
            EXPECT_NEAR(limited[0], g.p < lo ? lo : hi, 1e-9 * std::abs(lo)) << "x " << P.x[b];
            std::cout << "wall particle at x " << P.x[b] << ": unlimited " << g.p << " Pa, carried range [" << lo
                      << ", " << hi << "], limited " << limited[0] << "\n";
        }
    }
    EXPECT_GE(clamped, 1);
}
