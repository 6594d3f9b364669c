// The solver on a small tank built without gmsh: a still-water column stays
// hydrostatic with both boundary treatments, and a restart from a state file
// continues bitwise as an uninterrupted run.
#include "StateFile.H"
#include "TankFixture.H"
#include "TmpDir.H"

#include <gtest/gtest.h>
#include <filesystem>

using namespace sph;

namespace
{

// Mean pressure of the layer-0 bottom wall particles away from the corners
double bottomWallPressure(const SphSolver& s, double W)
{
    const auto& P = s.particles();
    double sum = 0; int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] != 0 && P.layer[i] == 0 && P.ny[i] > 0.99 && P.x[i] > 0.25 * W && P.x[i] < 0.75 * W)
        { sum += P.p[i] - P.rho[i] * 9.81 * (P.wy[i] - P.y[i]) ; ++n; }
    return sum / n;
}

double maxFluidSpeed(const SphSolver& s)
{
    const auto& P = s.particles();
    double m = 0;
    for (std::size_t i = 0; i < P.size(); ++i) if (P.kind[i] == 0) m = std::max(m, std::hypot(P.u[i], P.v[i]));
    return m;
}

//- The still column of makeTankSolver (H 0.3, W 0.4) after sphtest::runTo(s, 1.0):
//  the bottom wall within 2 % of rho g H (the acceptance tolerance of the
//  hydrostatic test; after 1 s the initial acoustic transient, c0 = 25 m/s,
//  ~40 wall reflections, has decayed) and spurious speeds below 2 % of
//  sqrt(g H)
void expectStillHydrostatic(const SphSolver& s)
{
    const double H = 0.3, ref = 1000 * 9.81 * H;
    EXPECT_NEAR(bottomWallPressure(s, 0.4) / ref, 1.0, 0.02);
    EXPECT_LT(maxFluidSpeed(s), 0.02 * std::sqrt(9.81 * H));
}

//- Step s to tEnd at the CFL step: the fluid's mass and momentum then, and the sum of the
//  leapfrog kicks dt_avg (gravity's impulse is M g times it)
struct MomentumSum { double M, px, py, kicks; };
MomentumSum runAndSumMomentum(SphSolver& s, double tEnd)
{
    double kicks = 0, dtPrev = 0;
    while (s.time() < tEnd)
    {
        const double dt = s.maxDeltaT(0.3);
        s.step(dt);
        kicks += 0.5 * (dtPrev + dt);
        dtPrev = dt;
    }
    const auto& P = s.particles();
    MomentumSum m{0, 0, 0, kicks};
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) { m.M += P.m[i]; m.px += P.m[i] * P.u[i]; m.py += P.m[i] * P.v[i]; }
    return m;
}

} // namespace

// a soundSpeed fromDepth not resolved for the liquid's depth (its c0 NaN) is refused, not run
TEST(Solver, RefusesAnUnresolvedSoundSpeed)
{
    const double dx = 0.05;
    const SphSchemes s = sphtest::schemes(dx, "hByDx 1.3;");
    auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); water { rho0 1000; soundSpeed { type fromDepth; } }", "phaseProperties"));
    StateInfo info;
    info.dx = dx; info.h = s.h; info.phaseNames = {"water"}; info.groupNames = {"tank"};
    const auto tank = sphtest::makeTank(0.4, 0.3, dx, 3, 1000.0, 1e5, 9.81, 0.4);
    try
    {
        SphSolver solver(tank, info, s, pp, Vector2{0.0, -9.81});
        ADD_FAILURE() << "an unresolved fromDepth sound speed was accepted";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("soundSpeed fromDepth was not resolved"), std::string::npos) << e.what();
    }
    pp.resolveSoundSpeeds(0.3, {0.0, -9.81}, "test");
    EXPECT_NO_THROW(SphSolver(tank, info, s, pp, Vector2{0.0, -9.81}));
}

TEST(Solver, StillWaterStaysHydrostaticPressureInterpolation)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "pressureInterpolation");
    sphtest::runTo(s, 1.0);
    expectStillHydrostatic(s);
}

TEST(Solver, StillWaterStaysHydrostaticWithDensityDiffusion)
{
    // delta-SPH with the hydrostatic correction must not drive the column
    // away from rho g (H - y): same tolerances as without it
    SphSolver s = sphtest::makeTankSolver(0.02, "pressureInterpolation", 0.3, 0.4,
                                          "densityDiffusion { type MolteniColagrossi2009; }");
    sphtest::runTo(s, 1.0);
    expectStillHydrostatic(s);
}

TEST(Solver, DensityDiffusionWithoutHydrostaticCorrectionDrifts)
{
    // the control: the plain Molteni-Colagrossi term diffuses the hydrostatic
    // density gradient itself; the bottom pressure then falls measurably
    // (> 0.5 %) below rho g H within 1 s. This is why the correction is on
    // by default, and it shows the test above can fail.
    SphSolver s = sphtest::makeTankSolver(0.02, "pressureInterpolation", 0.3, 0.4,
        "densityDiffusion { type MolteniColagrossi2009; hydrostaticCorrection off; delta 0.5; }");
    sphtest::runTo(s, 1.0);
    const double ref = 1000 * 9.81 * 0.3;
    EXPECT_GT(std::abs(bottomWallPressure(s, 0.4) / ref - 1.0), 0.005);
}

// Adami et al. (2012), eq. 27: the same still column; the bottom wall's layer-0 particles,
// carried back to the wall surface as for the other treatment, read rho g H within the same 2 %
// (the extrapolation is hydrostatic by construction), spurious speeds below 2 % of sqrt(gH),
// and no fluid particle below or beside the walls.
TEST(Solver, StillWaterStaysHydrostaticAdami)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "Adami2012");
    sphtest::runTo(s, 1.0);
    expectStillHydrostatic(s);
    const double ref = 1000 * 9.81 * 0.3;
    const auto& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) { ASSERT_GT(P.y[i], 0.0); ASSERT_GT(P.x[i], 0.0); ASSERT_LT(P.x[i], 0.4); }
    std::cout << "Adami2012: bottom wall p / rho g H = " << bottomWallPressure(s, 0.4) / ref << ", max speed "
              << maxFluidSpeed(s) << " m/s\n";
}

// boundary { mirrorVelocity on; }: the fluid's continuity sees wall neighbours at the mirrored
// velocity 2 u_w - u_a. With all the water moving down at 0.1 m/s (no relative motion inside the
// fluid) the density rate is the walls' share alone, so it is exactly twice the paper's where a
// wall is in reach and 0 for both elsewhere; the dynamic boundary refuses the option.
TEST(Solver, MirroredWallVelocityDoublesTheWallShareOfContinuity)
{
    std::vector<double> rate[2];
    for (int mirror = 0; mirror < 2; ++mirror)
    {
        SphSolver s = sphtest::makeTankSolver(0.02, std::string("pressureInterpolation; mirrorVelocity ")
                                                        + (mirror ? "on" : "off"));
        auto& P = const_cast<ParticleSet&>(s.particles());
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == 0) P.v[i] = -0.1;
        s.preSolve();
        s.boundaryPressure();
        s.forces();
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == 0) rate[mirror].push_back(P.drho[i]);
    }
    ASSERT_EQ(rate[0].size(), rate[1].size());
    std::size_t nWall = 0;
    for (std::size_t k = 0; k < rate[0].size(); ++k)
    {
        if (rate[0][k] != 0.0) ++nWall;
        EXPECT_NEAR(rate[1][k], 2.0 * rate[0][k], 1e-12 * std::abs(rate[0][k]) + 1e-300) << k;
    }
    EXPECT_GT(nWall, 20u);   // the rows next to the floor and the side walls
    EXPECT_THROW(sphtest::makeTankSolver(0.02, "dynamic; mirrorVelocity on"), FatalError);
}

// boundary { mirrorPressure on; } (WallMirrorState.H): every fluid particle sees its wall
// neighbours in its own state carried to them, so its rates no longer depend on the wall
// particles' pressures: the same step's accelerations and density rates with mDBC,
// Adami2012 and pressureInterpolation agree exactly, where without it they differ by up to
// 2.8 (m/s^2 in a_y, kg/m^3/s in the density rate; measured; the check asks for more than 1,
// far above rounding); with mirrorVelocity the still column stays
// hydrostatic and at rest (the tolerances of expectStillHydrostatic: the wall particles'
// written pressure is still mDBC's); dynamic refuses it.
TEST(Solver, MirrorPressureSeesTheWallInTheParticlesOwnState)
{
    for (const bool mirror : {false, true})
    {
        std::vector<double> ay[3], drho[3];
        const char* types[3] = {"mDBC", "Adami2012", "pressureInterpolation"};
        for (int k = 0; k < 3; ++k)
        {
            SphSolver s = sphtest::makeTankSolver(0.02, std::string(types[k]) + "; mirrorVelocity on; mirrorPressure "
                                                            + (mirror ? "on" : "off"));
            auto& P = const_cast<ParticleSet&>(s.particles());
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == 0) { P.u[i] = 0.05 * std::sin(37.0 * P.x[i]); P.v[i] = -0.1; }
            s.preSolve();
            s.boundaryPressure();
            s.forces();
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == 0) { ay[k].push_back(P.ay[i]); drho[k].push_back(P.drho[i]); }
        }
        double diff = 0;
        for (int k = 1; k < 3; ++k)
            for (std::size_t i = 0; i < ay[0].size(); ++i)
                diff = std::max({diff, std::abs(ay[k][i] - ay[0][i]), std::abs(drho[k][i] - drho[0][i])});
        if (mirror) { EXPECT_EQ(diff, 0.0); }
        else { EXPECT_GT(diff, 1.0); }
    }
    SphSolver s = sphtest::makeTankSolver(0.02, "mDBC; mirrorVelocity on; mirrorPressure on");
    sphtest::runTo(s, 1.0);
    expectStillHydrostatic(s);
    std::cout << "mDBC + mirrorVelocity + mirrorPressure: bottom wall p / rho g H = "
              << bottomWallPressure(s, 0.4) / (1000 * 9.81 * 0.3) << ", max speed " << maxFluidSpeed(s) << " m/s\n";
    EXPECT_THROW(sphtest::makeTankSolver(0.02, "dynamic; mirrorPressure on"), FatalError);
}

// boundary { noSlip on; }: the artificial viscosity sees wall neighbours at the mirrored
// velocity, so its part of what the walls give the fluid doubles exactly. The water moves at
// (0.1, -0.1) m/s (into the floor: Pi acts); the pressures are those of the water at rest (they
// depend on density only), so the walls' share at rest is the pressure part and
// a_on - a_rest = 2 (a_off - a_rest) particle by particle.
TEST(Solver, NoSlipDoublesTheWallShareOfTheViscosity)
{
    std::vector<double> share[3];   // at rest; moving, noSlip off; moving, on
    for (int run = 0; run < 3; ++run)
    {
        SphSolver s = sphtest::makeTankSolver(0.02, std::string("pressureInterpolation; noSlip ")
                                                        + (run == 2 ? "on" : "off"));
        auto& P = const_cast<ParticleSet&>(s.particles());
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == 0 && run > 0) { P.u[i] = 0.1; P.v[i] = -0.1; }
        s.preSolve();
        s.boundaryPressure();
        s.forces();
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == 0) { share[run].push_back(s.data().wax[i]); share[run].push_back(s.data().way[i]); }
    }
    std::size_t viscous = 0;
    for (std::size_t k = 0; k < share[0].size(); ++k)
    {
        const double off = share[1][k] - share[0][k], on = share[2][k] - share[0][k];
        if (off != 0.0) ++viscous;
        EXPECT_NEAR(on, 2.0 * off, 1e-9 * (std::abs(share[0][k]) + std::abs(off)) + 1e-300) << k;
    }
    EXPECT_GT(viscous, 20u);
    EXPECT_THROW(sphtest::makeTankSolver(0.02, "dynamic; noSlip on"), FatalError);
}

TEST(Solver, StillWaterStaysPutDynamicBoundary)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "dynamic");
    sphtest::runTo(s, 1.0);
    // the dynamic boundary holds the water, no particle below the wall surface,
    // spurious speeds below 5 % of sqrt(gH) (it is the noisier treatment)
    const auto& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) { ASSERT_GT(P.y[i], 0.0); ASSERT_GT(P.x[i], 0.0); ASSERT_LT(P.x[i], 0.4); }
    EXPECT_LT(maxFluidSpeed(s), 0.05 * std::sqrt(9.81 * 0.3));
}

TEST(Solver, RestartIsBitwiseIdentical)
{
    const sphtest::TmpDir tmp("sphRestartTest");
    const auto& dir = tmp.path;
    SphSolver a = sphtest::makeTankSolver(0.03, "pressureInterpolation");
    SphSolver b = sphtest::makeTankSolver(0.03, "pressureInterpolation");
    // 45 steps: crosses two MLS re-initialisations (every 20)
    for (int i = 0; i < 25; ++i) { a.step(a.maxDeltaT(0.3)); b.step(b.maxDeltaT(0.3)); }
    writeState(dir / "particles.h5", b.particles(), b.info());
    ParticleSet p; StateInfo info;
    readState(dir / "particles.h5", p, info);
    SphSchemes s = a.data().schemes;
    SphSolver c(std::move(p), info, s, a.data().phases, a.data().g);
    for (int i = 0; i < 20; ++i) { a.step(a.maxDeltaT(0.3)); c.step(c.maxDeltaT(0.3)); }
    ASSERT_EQ(a.particles().size(), c.particles().size());
    EXPECT_EQ(a.time(), c.time());
    const auto& A = a.particles(); const auto& C = c.particles();
    for (std::size_t i = 0; i < A.size(); ++i)
    {
        ASSERT_EQ(A.id[i], C.id[i]);
        ASSERT_EQ(A.x[i], C.x[i]); ASSERT_EQ(A.y[i], C.y[i]);
        ASSERT_EQ(A.u[i], C.u[i]); ASSERT_EQ(A.v[i], C.v[i]);
        ASSERT_EQ(A.rho[i], C.rho[i]); ASSERT_EQ(A.p[i], C.p[i]);
    }
    // the walls' running totals continue too
    EXPECT_EQ(a.info().wallWork, c.info().wallWork);
    EXPECT_EQ(a.info().wallImpulse[0], c.info().wallImpulse[0]);
    EXPECT_EQ(a.info().wallImpulse[1], c.info().wallImpulse[1]);
}

// A surging tank (A = 5 mm, T = 0.6 s, both treatments): the fluid-fluid
// pair forces cancel (antisymmetric), so the fluid's momentum equals the
// walls' impulse plus gravity's, sum of the kicks M g dt_avg, to rounding
// (1e-9 of the weight's impulse; measured ~1e-13 unless the penetration
// guard fires, which the small amplitude avoids). The moving walls' work
// (force times the walls' velocity) over the first period must be of the
// size of the fluid's mechanical-energy gain and above it by the viscous
// dissipation (alpha = 0.05) and the elastic energy of the weakly
// compressible water: measured work 0.58 J/m vs gain 0.36 J/m
// (pressureInterpolation), 0.61 vs 0.26 (dynamic); asserted between 0.5x
// and 5x of the gain (a wrong sign or a velocity of the wrong particle
// fails it: the fluid's velocity instead gives 0.26 and -0.13 J/m).
TEST(Solver, WallImpulseIsTheFluidsMomentumChange)
{
    for (auto bt : {"pressureInterpolation", "dynamic"})
    {
        SphSolver s = sphtest::makeTankSolver(0.02, bt);
        s.setMotion(PrescribedMotion::fromDictionary(
            Dictionary::parse("motion { type oscillatingLinear; amplitude 0.005; period 0.6; function sin; }",
                              "motionProperties"), {"tank"}));
        const auto energy = [&s] {
            const auto& P = s.particles();
            double e = 0;
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == 0) e += P.m[i] * (0.5 * (P.u[i] * P.u[i] + P.v[i] * P.v[i]) + 9.81 * P.y[i]);
            return e;
        };
        const double e0 = energy();
        const auto [M, px, py, kicks] = runAndSumMomentum(s, 0.6);
        const double scale = M * 9.81 * kicks;
        EXPECT_NEAR(px, s.info().wallImpulse[0], 1e-9 * scale);
        EXPECT_NEAR(py, s.info().wallImpulse[1] - M * 9.81 * kicks, 1e-9 * scale);
        EXPECT_GT(std::abs(px), 1e-3 * scale);   // the walls did push the water sideways
        const double gain = energy() - e0;
        EXPECT_GT(gain, 0.0);
        EXPECT_GT(s.info().wallWork, 0.5 * gain);
        EXPECT_LT(s.info().wallWork, 5.0 * gain);
        std::cout << "wall work " << s.info().wallWork << " J/m, mechanical-energy gain " << gain << " J/m\n";
    }
}

// The wall-penetration guard's bookkeeping: a tank shaken hard enough that the guard puts
// particles back (A = 3 cm, T = 0.3 s, both treatments): the fluid's momentum is the walls'
// impulse plus the guard's plus gravity's to rounding (1e-9 of the weight's impulse, as above),
// and without the guard's column the balance misses by far more than that, so the column is
// what closes it (measured below); its corrections are counted.
TEST(Solver, GuardImpulseClosesTheMomentumBalance)
{
    for (auto bt : {"pressureInterpolation", "Adami2012"})
    {
        SphSolver s = sphtest::makeTankSolver(0.02, bt);
        s.setMotion(PrescribedMotion::fromDictionary(
            Dictionary::parse("motion { type oscillatingLinear; amplitude 0.03; period 0.3; function sin; }",
                              "motionProperties"), {"tank"}));
        const auto [M, px, py, kicks] = runAndSumMomentum(s, 0.3);
        const double scale = M * 9.81 * kicks;
        const auto& info = s.info();
        EXPECT_GT(info.guardCorrections, 0) << bt;
        EXPECT_EQ(static_cast<std::size_t>(info.guardCorrections), s.wallGuard().corrections());
        EXPECT_NEAR(px, info.wallImpulse[0] + info.guardImpulse[0], 1e-9 * scale) << bt;
        EXPECT_NEAR(py, info.wallImpulse[1] + info.guardImpulse[1] - M * 9.81 * kicks, 1e-9 * scale) << bt;
        const double miss = std::hypot(info.guardImpulse[0], info.guardImpulse[1]);
        EXPECT_GT(miss, 1e-6 * scale) << bt;
        std::cout << bt << ": " << info.guardCorrections << " guard corrections, guard impulse ("
                  << info.guardImpulse[0] << ", " << info.guardImpulse[1] << ") N s/m, weight's " << scale << "\n";
    }
}

TEST(Solver, DivergenceNamesStepTimeAndParticle)
{
    SphSolver s = sphtest::makeTankSolver(0.03, "pressureInterpolation");
    // a time step 1000x the CFL limit blows the column up
    try
    {
        for (int i = 0; i < 200; ++i) s.step(1000 * s.maxDeltaT(0.3));
        FAIL() << "no divergence detected";
    }
    catch (const DivergenceError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("step"), std::string::npos) << m;
        EXPECT_NE(m.find("particle id"), std::string::npos) << m;
        EXPECT_NE(m.find("last written time"), std::string::npos) << m;
    }
}

// Two phases: the CFL speed of a light particle is sqrt(K / rho), K the
// largest gamma B of the phases present (the interface oscillation of
// StableTimeStep_Gong2016.H), not its own sound speed; with one phase present (air listed,
// none seeded) the time step is the single-phase one.
TEST(Solver, TwoPhaseTimeStepFollowsTheInterfaceStiffness)
{
    const double dx = 0.05, h = 1.3 * dx;
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air); backgroundPressure 1000; water { rho0 1000; gamma 7; B 2.8e6; }"
        "air { rho0 1; gamma 1.4; B 101325; }", "phaseProperties"));
    const SphSchemes s = sphtest::schemes(dx, "hByDx 1.3; boundary { type pressureInterpolation; }");
    StateInfo info;
    info.dx = dx; info.h = h; info.phaseNames = {"water", "air"}; info.groupNames = {"tank"};
    ParticleSet water = sphtest::makeTank(0.4, 0.4, dx, 3, 1000, 2.8e6, 0.0, 0.5);
    for (std::size_t i = 0; i < water.size(); ++i) { water.rho[i] = 1000; water.m[i] = 1000 * dx * dx; }
    ParticleSet mixed = water;
    for (std::size_t i = 0; i < mixed.size(); ++i)
        if (mixed.kind[i] == 0 && mixed.y[i] > 0.3) { mixed.phase[i] = 1; mixed.rho[i] = 1; mixed.m[i] = dx * dx; }
    const double maxCo = 0.3;
    const double cw = std::sqrt(7 * 2.8e6 / 1000.0);
    SphSolver one(water, info, s, pp, Vector2{0, 0});
    EXPECT_NEAR(one.maxDeltaT(maxCo), maxCo * h / cw, 1e-12 * maxCo * h / cw);
    SphSolver two(mixed, info, s, pp, Vector2{0, 0});
    const double ci = std::sqrt(7 * 2.8e6 / 1.0);   // not the air's own 376 m/s
    EXPECT_NEAR(two.maxDeltaT(maxCo), maxCo * h / ci, 1e-12 * maxCo * h / ci);
}

// The time-step law reads its own coefficients (timeStep { type Gong2016; }):
// at rest, with a small enough forceCoefficient Cf, the body-force limit
// Cf sqrt(h / |g|) is the step (|a| = 0 < |g| before the first step); by
// default (Cf 0.25) the CFL limit of eq. (14) is.
TEST(Solver, TimeStepLawReadsItsCoefficients)
{
    const double dx = 0.05, h = 1.3 * dx, maxCo = 0.3;
    StateInfo info;
    info.dx = dx; info.h = h; info.phaseNames = {"water"}; info.groupNames = {"tank"};
    const ParticleSet water = sphtest::makeTank(0.4, 0.4, dx, 3, 1000, 2.8e6, 0.0, 0.5);
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); water { rho0 1000; gamma 7; B 2.8e6; }", "phaseProperties"));
    const double cfl = maxCo * h / std::sqrt(7 * 2.8e6 / 1000.0);
    SphSolver byDefault(water, info, sphtest::schemes(dx, "hByDx 1.3;"), pp, Vector2{0, -9.81});
    EXPECT_EQ(byDefault.models().timeStep->name(), "Gong2016");
    EXPECT_NEAR(byDefault.maxDeltaT(maxCo), cfl, 1e-12 * cfl);
    SphSolver forceBound(water, info, sphtest::schemes(dx, "hByDx 1.3; timeStep { forceCoefficient 0.001; }"), pp,
                         Vector2{0, -9.81});
    const double force = 0.001 * std::sqrt(h / 9.81);
    ASSERT_LT(force, cfl);
    EXPECT_NEAR(forceBound.maxDeltaT(maxCo), force, 1e-12 * force);
}

// Laminar viscosity (Morris et al. 1997): on a regular lattice at rest in
// pressure (uniform density, no walls, no gravity, alpha 0, no XSPH) with the
// parabolic shear flow u = a y^2, the acceleration of an interior particle
// is nu d2u/dy2 = 2 a nu. Measured on this lattice (cubic spline, h = 1.3 dx):
// within 0.02 %; asserted 2 % (a wrong factor or sign is off by 50 % or more). A linear shear u = b y gives no acceleration
// (to rounding relative to b nu / dx).
TEST(Solver, LaminarViscosityIsNuLaplacianU)
{
    const double dx = 0.01, h = 1.3 * dx, nu = 1e-3, a = 3.0, b = 0.7;
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); water { rho0 1000; gamma 7; c0 20; nu 1e-3; }", "phaseProperties"));
    const SphSchemes s = sphtest::schemes(dx, "hByDx 1.3; artificialViscosity { alpha 0; switch off; }\n"
                                              "boundary { type dynamic; }");
    StateInfo info;
    info.dx = dx; info.h = h; info.phaseNames = {"water"};
    for (int shape = 0; shape < 2; ++shape)
    {
        ParticleSet p;
        for (int j = 0; j < 30; ++j)
            for (int i = 0; i < 30; ++i)
            {
                const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
                const std::size_t k = p.push(x, y, 1000 * dx * dx, 1000, ParticleKind::fluid, 0);
                p.u[k] = shape == 0 ? a * (y - 0.15) * (y - 0.15) : b * y;
                p.id[k] = static_cast<std::int64_t>(k);
            }
        SphSolver sol(std::move(p), info, s, pp, Vector2{0, 0});
        sol.preSolve();
        sol.boundaryPressure();
        sol.forces();
        const auto& P = sol.particles();
        double worst = 0;
        int n = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (P.x[i] < 0.05 || P.x[i] > 0.25 || P.y[i] < 0.05 || P.y[i] > 0.25) continue;   // 2h from the edges
            const double expect = shape == 0 ? 2 * a * nu : 0.0;
            worst = std::max(worst, std::abs(P.ax[i] - expect));
            EXPECT_NEAR(P.ay[i], 0.0, 1e-9);
            ++n;
        }
        ASSERT_GT(n, 100);
        if (shape == 0) { EXPECT_LT(worst, 0.02 * 2 * a * nu) << "worst " << worst; }
        else { EXPECT_LT(worst, 1e-9 * b * nu / dx); }
        std::cout << (shape == 0 ? "parabolic" : "linear") << ": worst |a_x - expected| " << worst << "\n";
    }
}
