// The Riemann water-air interface (RiemannInterface_Rezavand2020.H) against
// its equations: the interface state weights of continuity for both sides of
// the interface, exact momentum conservation across it, the time step on each
// phase's own sound speed, and a two-layer column at rest.
#include "TankFixture.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

using namespace sph;

namespace
{

constexpr double dx = 0.05, Hw = 0.3, H = 0.6, W = 0.6;

//- Water (y < Hw) under air in the fixture's open tank (walls to H + 0.1),
//  no gravity, every particle at its phase's rho0 (pressure chi everywhere)
SphSolver column(const std::string& interface, double Bair, Vector2 g = {0, 0}, const std::string& more = "",
                 const std::string& boundary = "type pressureInterpolation;")
{
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air); backgroundPressure 1000; water { rho0 1000; gamma 7; B 2.8e6; }"
        "air { rho0 1; gamma 1.4; B " + std::to_string(Bair) + "; }", "phaseProperties"));
    const SphSchemes s = sphtest::schemes(dx, "hByDx 1.3; artificialViscosity { alpha 0.1; switch off; }"
                                              "boundary { " + boundary + " }"
                                              "densityReinitialisation { type none; }"
                                              "phaseInterface { type " + interface + "; }" + more);
    StateInfo info;
    info.dx = dx; info.h = 1.3 * dx; info.phaseNames = {"water", "air"}; info.groupNames = {"tank"};
    ParticleSet p = sphtest::makeTank(W, H, dx, 3, 1000, 2.8e6, 0.0, H + 0.1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.rho[i] = 1000; p.m[i] = 1000 * dx * dx;
        if (p.kind[i] == 0 && p.y[i] > Hw) { p.phase[i] = 1; p.rho[i] = 1; p.m[i] = dx * dx; }
    }
    return SphSolver(p, info, s, pp, g);
}

//- drho of each particle after the rates of the current level, with the
//  air moving at (0, U) and the water and walls at rest
std::vector<double> densityRates(SphSolver& s, double U)
{
    auto& P = s.data().p;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0 && P.phase[i] == 1) P.v[i] = U;
    s.preSolve();
    s.boundaryPressure();
    s.forces();
    return P.drho;
}

double impedance(double rho0, double gamma, double B) { return rho0 * std::sqrt(gamma * B / rho0); }

//- The two layers' hydrostatic densities: the air's weight over chi, the water's under it
void setHydrostatic(SphSolver& s)
{
    auto& Q = s.data().p;
    const double pTop = 1000 + 1.0 * 9.81 * (H - Hw);
    for (std::size_t i = 0; i < Q.size(); ++i)
    {
        if (Q.kind[i] != 0) continue;
        const auto& ph = s.data().phases[static_cast<std::size_t>(Q.phase[i])];
        const double p = Q.phase[i] == 1 ? 1000 + 1.0 * 9.81 * (H - Q.y[i]) : pTop + 1000 * 9.81 * (Hw - Q.y[i]);
        Q.rho[i] = ph.density(p);
    }
}

} // namespace

// Air at (0, U) over still water: the only non-zero u_ab of a particle away
// from the side walls are its pairs across the interface, so its drho with
// the Riemann interface is 2 (u_a - u*) / u_ab = 2 w_ab times the paper's:
// w = Z_air / (Z_w + Z_air) for water (it hardly sees the air: a free
// surface), Z_w / (Z_w + Z_air) for air (water is a wall to it). Exact up to
// rounding (1e-12).
TEST(RiemannInterface, ContinuityUsesTheInterfaceVelocity)
{
    const double Bair = 101325, U = 0.1;
    SphSolver paper = column("ColagrossiLandrini2003", Bair);
    SphSolver riemann = column("Rezavand2020", Bair);
    const auto d0 = densityRates(paper, U), d1 = densityRates(riemann, U);
    const double Zw = impedance(1000, 7, 2.8e6), Za = impedance(1, 1.4, Bair);
    const auto& P = riemann.particles();
    int nw = 0, na = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.kind[i] != 0 || P.x[i] < 3 * dx || P.x[i] > W - 3 * dx || std::abs(P.y[i] - Hw) > 2 * dx) continue;
        const bool water = P.phase[i] == 0;
        const double w = water ? Za / (Zw + Za) : Zw / (Zw + Za);
        ASSERT_GT(std::abs(d0[i]), 1e-8) << "particle " << i << " has no neighbour across the interface";
        EXPECT_NEAR(d1[i] / d0[i], 2 * w, 1e-12) << (water ? "water" : "air") << " at y = " << P.y[i];
        ++(water ? nw : na);
    }
    EXPECT_GE(nw, 8);
    EXPECT_GE(na, 8);
}

// p* is symmetric in the pair, so the fluid's momentum changes only by
// gravity and the walls' impulse (SphSolver's wallImpulse), to rounding, over
// 200 steps of a column whose air is set moving and whose water carries a
// pressure jump across the interface (the seeded state is not hydrostatic).
// The 1e-9 of the momentum scale is the wall-impulse test's (SolverTest.C).
TEST(RiemannInterface, MomentumIsConservedAcrossTheInterface)
{
    for (const char* type : {"Rezavand2020", "ColagrossiLandrini2003"})
    {
    SCOPED_TRACE(type);
    // no wall guard: its put-backs of particles are not in the walls' impulse
    SphSolver s = column(type, 14000, {0, -9.81}, "", "type pressureInterpolation; minWallDistance 0;");
    auto& P = s.data().p;
    double px0 = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0 && P.phase[i] == 1)
        {
            P.u[i] = 0.2 * std::sin(10 * P.y[i]);
            px0 += P.m[i] * P.u[i];
        }
    double kicks = 0, dtPrev = 0;
    for (int n = 0; n < 200; ++n)
    {
        const double dt = s.maxDeltaT(0.3);
        s.step(dt);
        kicks += 0.5 * (dtPrev + dt);
        dtPrev = dt;
    }
    double M = 0, px = 0, py = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) { M += P.m[i]; px += P.m[i] * P.u[i]; py += P.m[i] * P.v[i]; }
    const double scale = M * 9.81 * kicks;
    EXPECT_NEAR(px - px0, s.info().wallImpulse[0], 1e-9 * scale);
    EXPECT_NEAR(py, s.info().wallImpulse[1] - M * 9.81 * kicks, 1e-9 * scale);
    }
}

// The time step: with the paper's terms each particle's CFL speed is at
// least sqrt(gamma_w B_w / rho), the interface speed (4,400 m/s for air);
// with the Riemann interface it is the particle's own sound speed, so with
// the same sound speed in both phases (B_air = rho_air c_w^2 / gamma_air)
// the two-phase step is the single-phase one.
TEST(RiemannInterface, TimeStepIsOnEachPhasesOwnSoundSpeed)
{
    const double h = 1.3 * dx, maxCo = 0.3, cw = std::sqrt(7 * 2.8e6 / 1000.0);
    const double Bair = cw * cw / 1.4;
    EXPECT_NEAR(column("Rezavand2020", Bair).maxDeltaT(maxCo), maxCo * h / cw, 1e-9 * maxCo * h / cw);
    const double ci = std::sqrt(7 * 2.8e6 / 1.0);
    EXPECT_NEAR(column("ColagrossiLandrini2003", Bair).maxDeltaT(maxCo), maxCo * h / ci, 1e-9 * maxCo * h / ci);
    const double cAir = std::sqrt(1.4 * 101325 / 1.0);   // physical air: its own 376 m/s sets the step
    EXPECT_NEAR(column("Rezavand2020", 101325).maxDeltaT(maxCo), maxCo * h / cAir, 1e-9 * maxCo * h / cAir);
}

// A two-layer column under gravity at the single-phase step (both phases
// c = 140 m/s): after 0.5 s the interface rows have not moved by more than
// dx/4 (half the regression test's dx/2, over a quarter of its time; measured
// 2.0 mm for the water's top row, 5.6 mm for the air's bottom row, dx/4 =
// 12.5 mm) and the spurious speeds stay below 2 % of sqrt(g H_w) (measured:
// air 0.028 m/s, water 0.009 m/s), in 3,599 steps (the paper's terms:
// 0.5 s / (0.3 h / 4,427 m/s) = 113,000, computed). The 1 m column to 2 s is
// tests/regression/twoLayerColumnRiemann.sh (there XSPH is off: with it the
// soft air develops a circulation after 1 s).
TEST(RiemannInterface, TwoLayerColumnStaysAtRestAtTheSinglePhaseStep)
{
    const double cw = std::sqrt(7 * 2.8e6 / 1000.0);
    SphSolver s = column("Rezavand2020", cw * cw / 1.4, {0, -9.81}, "XSPH { epsilon 0.5; }");
    const auto& P = s.particles();
    setHydrostatic(s);   // start from the hydrostatic densities of the two layers
    double topWater0 = 0, bottomAir0 = 1;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) (P.phase[i] == 0 ? topWater0 = std::max(topWater0, P.y[i]) : bottomAir0 = std::min(bottomAir0, P.y[i]));
    while (s.time() < 0.5) s.step(std::min(s.maxDeltaT(0.3), 0.5 - s.time() + 1e-12));
    double topWater = 0, bottomAir = 1, vw = 0, va = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.kind[i] != 0) continue;
        const double sp = std::hypot(P.u[i], P.v[i]);
        if (P.phase[i] == 0) { topWater = std::max(topWater, P.y[i]); vw = std::max(vw, sp); }
        else { bottomAir = std::min(bottomAir, P.y[i]); va = std::max(va, sp); }
    }
    std::cout << "0.5 s: water top row " << topWater << " m, air bottom row " << bottomAir
              << " m, max speed water " << vw << " air " << va << " m/s, steps " << s.timeIndex() << "\n";
    const double vmax = 0.02 * std::sqrt(9.81 * Hw);
    EXPECT_LT(va, vmax);
    EXPECT_LT(vw, vmax);
    EXPECT_NEAR(topWater, topWater0, 0.25 * dx);
    EXPECT_NEAR(bottomAir, bottomAir0, 0.25 * dx);
    EXPECT_LT(s.timeIndex(), 5000);   // the single-phase step
}

// The sane density range is each phase's: (rho/rho0)^gamma within [1/128, 128], [0.5, 2] x rho0
// for the water, [0.031, 32] for an air of gamma 1.4. An air particle at 2.4 x rho0 (a soft
// air holding a 35 kPa impact) is not a divergence; a water particle at 2.1 x rho0 is.
TEST(RiemannInterface, SaneDensityRangeIsEachPhases)
{
    auto firstOf = [](const ParticleSet& P, int phase) {
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == 0 && P.phase[i] == phase && P.y[i] > 0.4 && P.y[i] < 0.5) return i;
        return P.size();
    };
    {
        SphSolver s = column("Rezavand2020", 14000);
        auto& P = s.data().p;
        P.rho[firstOf(P, 1)] = 2.4;
        EXPECT_NO_THROW(s.step(1e-7));
    }
    SphSolver s = column("Rezavand2020", 14000);
    auto& P = s.data().p;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0 && P.phase[i] == 0) { P.rho[i] = 2100.0; break; }
    try
    {
        s.step(1e-7);
        FAIL() << "no divergence detected";
    }
    catch (const DivergenceError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("(water)"), std::string::npos) << m;
        EXPECT_NE(m.find("[0.5, 2] x rho0"), std::string::npos) << m;
    }
}

namespace
{

//- The hydrostatic two-layer column with one wall pressure over all phases
//  (boundary `one`) and with each phase's own (boundary `own`), rates computed
struct PerPhaseColumns
{
    SphSolver one, own;
    PerPhaseColumns(const std::string& oneBoundary, const std::string& ownBoundary)
    :   one(column("Rezavand2020", 14000, {0, -9.81}, "", oneBoundary)),
        own(column("Rezavand2020", 14000, {0, -9.81}, "", ownBoundary))
    {
        for (SphSolver* s : {&one, &own})
        {
            setHydrostatic(*s);
            s->preSolve();
            s->boundaryPressure();
            s->forces();
        }
    }
};

//- The common checks of the side wall's first-layer particles within h of the
//  interface (see the tests): each phase's own pressure in `own`, one value
//  for both in `one`, the wall particles' own P.p bitwise alike. Returns, per
//  such particle, its height and `one`'s air pressure less the air's.
std::vector<std::pair<double, double>> checkInterfaceWall(const SolverData& M, const SolverData& O)
{
    EXPECT_EQ(M.p.size(), O.p.size());
    const double h = 1.3 * dx, pTop = 1000 + 1.0 * 9.81 * (H - Hw);
    std::vector<std::pair<double, double>> out;
    for (std::size_t b = 0; b < O.p.size() && b < M.p.size(); ++b)
    {
        EXPECT_EQ(O.p.p[b], M.p.p[b]);
        if (O.p.kind[b] == 0 || O.p.layer[b] != 0 || O.p.x[b] > 0 || std::abs(O.p.y[b] - Hw) > h) continue;
        const double air = O.wallP[wallPhaseIndex(b, 1, 2)], water = O.wallP[wallPhaseIndex(b, 0, 2)];
        const double airRef = 1000 + 1.0 * 9.81 * (H - O.p.y[b]), hw = Hw - O.p.y[b];
        const double waterRef = pTop + 1000 * 9.81 * hw;
        EXPECT_NEAR(air, airRef, 2.0) << "y " << O.p.y[b];
        EXPECT_NEAR(water, waterRef, std::max(0.005 * 1000 * 9.81 * std::abs(hw), 1.0)) << "y " << O.p.y[b];
        EXPECT_EQ(M.wallP[wallPhaseIndex(b, 1, 2)], M.wallP[wallPhaseIndex(b, 0, 2)]);
        const double oneOff = M.wallP[wallPhaseIndex(b, 1, 2)] - airRef;
        std::cout << "y " << O.p.y[b] << ": air " << air - airRef << " Pa, water " << water - waterRef
                  << " Pa off their own; one pressure " << oneOff << " Pa off the air's\n";
        out.emplace_back(O.p.y[b], oneOff);
    }
    EXPECT_EQ(out.size(), 2u);
    return out;
}

//- The air particle in the corner of the left wall and the water's top row
std::size_t cornerAir(const SolverData& d)
{
    for (std::size_t i = 0; i < d.p.size(); ++i)
        if (d.p.kind[i] == 0 && d.p.phase[i] == 1 && d.p.x[i] < dx && std::abs(d.p.y[i] - Hw - 0.5 * dx) < 1e-9) return i;
    ADD_FAILURE() << "no corner air particle";
    return 0;
}

} // namespace

// pressureInterpolation perPhase on (PressureInterpolationBoundary_Gong2016.H,
// point 6): on the hydrostatic two-layer column the side wall's first-layer
// particles next to the interface (within h: both phases reach their
// sensors) carry for the air the air's pressure (chi +
// rho_air g (H - y): within 2 Pa, the air's own weight over h is 0.6 Pa) and
// for the water the water's hydrostatic pressure carried to their height
// (within 0.5 % of rho_w g h_B: the water's compression, 1e-3, is not in the
// formula), while the paper's eq. (15) over all phases gives both the same
// mixed value, more than 50 Pa above the air's. The wall particles' own
// pressure (P.p: written, probed) is eq. (15) over all phases either way,
// bitwise. The corner air particle's horizontal acceleration, the push off
// the wall the mixed pressure gives (>100 m/s^2), falls below 1 % of it.
TEST(RiemannInterface, PerPhaseWallPressureIsEachPhasesOwn)
{
    const PerPhaseColumns c("type pressureInterpolation;", "type pressureInterpolation; perPhase on;");
    const auto& M = c.one.data();
    const auto& O = c.own.data();
    for (const auto& [y, oneOff] : checkInterfaceWall(M, O))
        if (y > Hw) { EXPECT_GT(oneOff, 50.0) << "y " << y; }
    const std::size_t corner = cornerAir(O);
    std::cout << "corner air: ax " << M.p.ax[corner] << " (eq. 15 over all phases), " << O.p.ax[corner] << " (perPhase) m/s^2\n";
    EXPECT_GT(std::abs(M.p.ax[corner]), 100.0);
    EXPECT_LT(std::abs(O.p.ax[corner]), 0.01 * std::abs(M.p.ax[corner]));
}

// mDBC perPhase on (ModifiedDynamicBoundary_English2022.H, the default with
// several phases): on the same hydrostatic two-layer column each phase's
// ghost interpolates only its own particles, so the side wall's first-layer
// particles next to the interface carry for the air the air's pressure and
// for the water the water's (the tolerances of the pressureInterpolation test
// above), while one ghost over all phases (perPhase off) gives both the same
// value, fitted across the kink of the hydrostatic profile (more than 50 Pa
// off the air's at one of them). The wall particles' own pressure (P.p:
// written, probed) is the ghost over all phases either way, bitwise. The
// corner air particle's push off the wall falls to below 1 % of the one
// ghost's.
TEST(RiemannInterface, MdbcPerPhaseGhostsAreEachPhasesOwn)
{
    const PerPhaseColumns c("type mDBC; perPhase off;", "type mDBC;");
    const auto& M = c.one.data();
    const auto& O = c.own.data();
    double worst = 0;
    for (const auto& [y, oneOff] : checkInterfaceWall(M, O)) worst = std::max(worst, std::abs(oneOff));
    EXPECT_GT(worst, 50.0);
    const std::size_t corner = cornerAir(O);
    std::cout << "corner air: ax " << M.p.ax[corner] << " (one ghost), " << O.p.ax[corner] << " (perPhase) m/s^2\n";
    EXPECT_LT(std::abs(O.p.ax[corner]), 0.01 * std::abs(M.p.ax[corner]));
}
