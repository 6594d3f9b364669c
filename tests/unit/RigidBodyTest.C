// Rigid bodies driven by the fluid (RigidBodies.H): free fall follows g
// exactly (the leapfrog is exact for a constant acceleration), a fluid blob
// hitting a free body leaves the total momentum unchanged to rounding (the
// body's load is the reaction of the pair forces), a prescribed body moves
// exactly, a restart continues bitwise, and bad dictionaries name the key.
#include "TankFixture.H"
#include "Error.H"
#include "RigidBodies.H"
#include "SphSolver.H"
#include "StateFile.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace sph;

namespace
{

constexpr double kDx = 0.02;

// A solid square block of body particles (side 0.2 m, centre (0.5, 0.3),
// group 0 "block"; its outer ring is layer 0 with outward normals) and,
// optionally, a 10 x 10 water blob above it moving down at 1 m/s.
ParticleSet makeScene(bool withFluid, double gap = 0.5 * kDx)
{
    ParticleSet p;
    const int n = 10;
    const double x0 = 0.5 - 0.5 * n * kDx, y0 = 0.3 - 0.5 * n * kDx;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            const double x = x0 + (i + 0.5) * kDx, y = y0 + (j + 0.5) * kDx;
            const std::size_t k = p.push(x, y, 1000 * kDx * kDx, 1000, ParticleKind::body, 0);
            p.group[k] = 0;
            const int l = std::min(std::min(i, n - 1 - i), std::min(j, n - 1 - j));
            p.layer[k] = l;
            const double nx = x - 0.5, ny = y - 0.3, nn = std::hypot(nx, ny);
            p.nx[k] = nx / nn; p.ny[k] = ny / nn;
            p.wx[k] = x; p.wy[k] = y;
        }
    if (withFluid)
    {
        const double yb = y0 + n * kDx + gap;
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j)
            {
                const std::size_t k = p.push(0.43 + (i + 0.5) * kDx, yb + (j + 0.5) * kDx, 1000 * kDx * kDx, 1000,
                                             ParticleKind::fluid, 0);
                p.v[k] = -1.0;
            }
    }
    for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = static_cast<std::int64_t>(i);
    return p;
}

SphSolver makeSolver(bool withFluid, const std::string& bt, Vector2 g, const std::string& bodies)
{
    // minWallDistance 0: the guard moves particles: not a pair force, not conserved
    const SphSchemes s = sphtest::schemes(kDx, "hByDx 1.3; artificialViscosity { alpha 0.1; switch off; }\n"
        "XSPH { epsilon 0.5; } boundary { type " + bt + "; minWallDistance 0; }\n"
        "domain { min (-1 -2); max (2 2); }");
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); backgroundPressure 0; water { rho0 1000; gamma 7; c0 20; }", "phaseProperties"));
    StateInfo info;
    info.dx = kDx; info.h = s.h; info.phaseNames = {"water"}; info.groupNames = {"block"};
    SphSolver solver(makeScene(withFluid), info, s, pp, g);
    solver.setBodies(RigidBodies::fromDictionary(Dictionary::parse(bodies, "motionProperties"), {"block"}));
    return solver;
}

struct Momentum { double fx = 0, fy = 0, bx = 0, by = 0; };

Momentum momentum(const SphSolver& s, double mass)
{
    Momentum m;
    const auto& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == 0) { m.fx += P.m[i] * P.u[i]; m.fy += P.m[i] * P.v[i]; }
    const BodyState& b = s.data().bodies.at(0);
    m.bx = mass * b.V[0];
    m.by = mass * b.V[1];
    return m;
}

} // namespace

// Without fluid a free body (x y rotation) falls with g: X = X0 + V0 t + g t^2/2
// to rounding at any (here varying) time step, its angle stays 0, and its
// particles move with it.
TEST(RigidBody, FreeFallFollowsGravityExactly)
{
    SphSolver s = makeSolver(false, "pressureInterpolation", {0, -9.81},
        "bodies { block { patches (block); centreOfMass (0.5 0.3); dofs (x y rotation); mass 40; "
        "momentOfInertia 0.3; velocity (0.5 1); } }");
    const double y0 = s.particles().y[0], x0 = s.particles().x[0];
    double t = 0;
    for (int i = 0; i < 200; ++i)
    {
        const double dt = 1e-3 * (1.0 + 0.5 * std::sin(0.1 * i));
        s.step(dt);
        t += dt;
    }
    const BodyState& b = s.data().bodies.at(0);
    EXPECT_NEAR(b.X[0], 0.5 + 0.5 * t, 1e-12);
    EXPECT_NEAR(b.X[1], 0.3 + 1.0 * t - 0.5 * 9.81 * t * t, 1e-12);
    EXPECT_EQ(b.theta, 0.0);
    EXPECT_NEAR(b.V[1], 1.0 - 9.81 * (t - 0.5 * s.info().dt), 1e-12);   // V^{n-1/2}
    const auto& P = s.particles();
    const std::size_t i0 = static_cast<std::size_t>(s.data().indexOfId[0]);
    EXPECT_NEAR(P.x[i0], x0 + 0.5 * t, 1e-12);
    EXPECT_NEAR(P.y[i0], y0 + 1.0 * t - 0.5 * 9.81 * t * t, 1e-12);
    // the particles carry the body's velocity predicted to the level of the next step
    EXPECT_NEAR(P.v[i0], 1.0 - 9.81 * t, 1e-12);
    EXPECT_NEAR(P.ay[i0], -9.81, 1e-12);
}

// A water blob falls onto a free body (x y rotation, no gravity, no walls):
// the pair forces are antisymmetric and the body's load is their reaction,
// so fluid plus body momentum stays constant to rounding (1e-12 of the
// blob's initial momentum; measured ~1e-16), with both boundary treatments.
// The blob must have pushed the body (so the test can fail: without the
// body's load the body would not move and the fluid's momentum would change).
TEST(RigidBody, FluidAndFreeBodyConserveMomentum)
{
    for (auto bt : {"pressureInterpolation", "dynamic"})
    {
        const double mass = 40.0;
        SphSolver s = makeSolver(true, bt, {0, 0},
            "bodies { block { patches (block); centreOfMass (0.5 0.3); dofs (x y rotation); mass 40; "
            "momentOfInertia 0.3; } }");
        const Momentum m0 = momentum(s, mass);
        const double scale = std::abs(m0.fy);
        for (int i = 0; i < 400; ++i) s.step(s.maxDeltaT(0.3));
        const Momentum m1 = momentum(s, mass);
        EXPECT_NEAR(m1.fx + m1.bx, m0.fx + m0.bx, 1e-12 * scale);
        EXPECT_NEAR(m1.fy + m1.by, m0.fy + m0.by, 1e-12 * scale);
        EXPECT_LT(m1.by, -0.05 * scale);   // the blob pushed the body down
        EXPECT_TRUE(s.data().bodies.at(0).haveLoad);
        std::cout << "t = " << s.time() << " s: body momentum " << m1.by << ", fluid " << m1.fy
                  << ", sum - initial " << (m1.fy + m1.by) - (m0.fy + m0.by) << " N s/m\n";
    }
}

// With gravity, fluid plus body momentum changes by the total weight's impulse
// (the leapfrog's kicks sum to t + dt/2 at the half level).
TEST(RigidBody, MomentumChangesByTheWeightOnly)
{
    const double mass = 40.0;
    SphSolver s = makeSolver(true, "pressureInterpolation", {0, -9.81},
        "bodies { block { patches (block); centreOfMass (0.5 0.3); dofs (y); mass 40; } }");
    const Momentum m0 = momentum(s, mass);
    double fluidMass = 0;
    for (std::size_t i = 0; i < s.particles().size(); ++i)
        if (s.particles().kind[i] == 0) fluidMass += s.particles().m[i];
    double kicks = 0, dtPrev = 0;
    for (int i = 0; i < 300; ++i)
    {
        const double dt = s.maxDeltaT(0.3);
        s.step(dt);
        kicks += 0.5 * (dtPrev + dt);
        dtPrev = dt;
    }
    const Momentum m1 = momentum(s, mass);
    const double expected = m0.fy + m0.by - (fluidMass + mass) * 9.81 * kicks;
    EXPECT_NEAR(m1.fy + m1.by, expected, 1e-12 * std::abs(m0.fy));
    EXPECT_EQ(s.data().bodies[0].V[0], 0.0);   // x held
    EXPECT_EQ(s.data().bodies[0].theta, 0.0);  // rotation held
}

// A prescribed body (constantVelocity) moves exactly V t and is not kicked by
// the fluid; the fluid's load on it is still measured.
TEST(RigidBody, PrescribedBodyMovesExactly)
{
    SphSolver s = makeSolver(true, "pressureInterpolation", {0, -9.81},
        "bodies { block { patches (block); centreOfMass (0.5 0.3); "
        "motion { type constantVelocity; velocity (0 0.5); } } }");
    for (int i = 0; i < 100; ++i) s.step(s.maxDeltaT(0.3));
    const double t = s.time();
    const BodyState& b = s.data().bodies.at(0);
    EXPECT_NEAR(b.X[1], 0.3 + 0.5 * t, 1e-12);
    EXPECT_EQ(b.V[1], 0.5);
    EXPECT_TRUE(b.haveLoad);
    EXPECT_LT(b.forcePressure[1] + b.forceViscous[1], 0.0);   // the blob pushes the rising block down
    const auto& P = s.particles();
    const std::size_t i0 = static_cast<std::size_t>(s.data().indexOfId[0]);
    EXPECT_NEAR(P.y[i0], 0.3 - 0.1 + 0.5 * kDx + 0.5 * t, 1e-12);
    EXPECT_EQ(P.v[i0], 0.5);
}

// A restart from a state file continues a free body bitwise.
TEST(RigidBody, RestartIsBitwiseIdentical)
{
    const std::string dict = "bodies { block { patches (block); centreOfMass (0.5 0.3); dofs (x y rotation); "
                             "mass 40; momentOfInertia 0.3; } }";
    const sphtest::TmpDir tmp("sphBodyRestartTest");
    const auto& dir = tmp.path;
    SphSolver a = makeSolver(true, "pressureInterpolation", {0, -9.81}, dict);
    for (int i = 0; i < 150; ++i) a.step(a.maxDeltaT(0.3));
    writeState(dir / "particles.h5", a.particles(), a.info());
    ParticleSet p; StateInfo info;
    readState(dir / "particles.h5", p, info);
    ASSERT_EQ(info.bodies.size(), 1u);
    SphSolver c(std::move(p), info, a.data().schemes, a.data().phases, a.data().g);
    c.setBodies(RigidBodies::fromDictionary(Dictionary::parse(dict, "motionProperties"), {"block"}));
    for (int i = 0; i < 100; ++i) { a.step(a.maxDeltaT(0.3)); c.step(c.maxDeltaT(0.3)); }
    const BodyState &A = a.data().bodies[0], &C = c.data().bodies[0];
    EXPECT_EQ(A.X[0], C.X[0]); EXPECT_EQ(A.X[1], C.X[1]); EXPECT_EQ(A.theta, C.theta);
    EXPECT_EQ(A.V[1], C.V[1]); EXPECT_EQ(A.omega, C.omega);
    for (std::size_t i = 0; i < a.particles().size(); ++i)
    {
        ASSERT_EQ(a.particles().x[i], c.particles().x[i]);
        ASSERT_EQ(a.particles().v[i], c.particles().v[i]);
    }
}

TEST(RigidBody, BadDictionariesNameTheKey)
{
    const auto fails = [](const std::string& text, const std::string& expect) {
        try
        {
            RigidBodies::fromDictionary(Dictionary::parse(text, "motionProperties"), {"tank", "wedge"});
        }
        catch (const FatalError& e)
        {
            EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << "no error for: " << text;
    };
    fails("bodies { w { patches (hull); centreOfMass (0 0); dofs (y); mass 1; } }", "no wall or body patch 'hull'");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); dofs (z); mass 1; } }", "unknown degree of freedom 'z'");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); dofs (y); } }", "mass");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); dofs (rotation); } }", "momentOfInertia");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); } }", "dofs");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); dofs (y); mass 1; velocity (1 0); } }", "velocity");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); dofs (y); mass 1; weight 3; } }", "weight");
    fails("bodies { w { patches (wedge); centreOfMass (0 0); motion { type constantVelocity; velocity (0 1); "
          "patches (tank); } } }", "patches");
    fails("bodies { a { patches (wedge); centreOfMass (0 0); dofs (); } b { patches (wedge); centreOfMass (0 0); "
          "dofs (); } }", "already belongs");
    // more bodies than the pair loop holds: refused where they are read
    {
        std::vector<std::string> groups;
        std::string bodies;
        for (std::size_t j = 0; j < maxRigidBodies; ++j)
        {
            const std::string k = std::to_string(j);
            groups.push_back("p" + k);
            bodies += " b";
            bodies += k;
            bodies += " { patches (p";
            bodies += k;
            bodies += "); centreOfMass (0 0); dofs (); }";
        }
        const auto read = [&groups](const std::string& list) {
            std::string text = "bodies {";
            text += list;
            text += " }";
            return RigidBodies::fromDictionary(Dictionary::parse(text, "motionProperties"), groups);
        };
        EXPECT_EQ(read(bodies).size(), maxRigidBodies);
        groups.push_back("extra");
        bodies += " b8 { patches (extra); centreOfMass (0 0); dofs (); }";
        try
        {
            read(bodies);
            ADD_FAILURE() << "no error for " << maxRigidBodies + 1 << " bodies";
        }
        catch (const FatalError& e)
        {
            EXPECT_NE(std::string(e.what()).find("more than 8 rigid bodies"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("b8"), std::string::npos) << e.what();
        }
    }
    // a tank motion that lists a body's patch explicitly
    try
    {
        PrescribedMotion m = PrescribedMotion::fromDictionary(Dictionary::parse(
            "motion { type oscillatingLinear; patches (tank wedge); amplitude 0.01; omega 1; }", "mp"),
            {"tank", "wedge"});
        m.exclude({0, 1}, {"tank", "wedge"});
        ADD_FAILURE() << "no error for a tank motion moving a body's patch";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("wedge"), std::string::npos) << e.what();
    }
}

// The wall-penetration guard at an acute convex corner (WallPenetrationGuard.H):
// a 30 deg tip whose first-layer particles stop short of it (2.5 dx along the
// top face, 1.5 dx along the lower face, as at the gong2016Lab wedge's chines).
// A fluid particle inside the tip, beyond the end segments' dx, is put out;
// one just below the lower face (in the fluid, but within the window behind the
// top face's line) stays where it is.
TEST(WallPenetrationGuard, ReachesIntoAnAcuteTipOnlyForParticlesInsideIt)
{
    ParticleSet p;
    const double t30 = std::tan(M_PI / 6.0), c30 = std::cos(M_PI / 6.0), s30 = 0.5;
    const auto wall = [&](double fx, double fy, double nx, double ny) {
        const std::size_t k = p.push(fx - 0.5 * kDx * nx, fy - 0.5 * kDx * ny, 1000 * kDx * kDx, 1000,
                                     ParticleKind::body, 0);
        p.group[k] = 0; p.layer[k] = 0;
        p.nx[k] = nx; p.ny[k] = ny; p.wx[k] = fx; p.wy[k] = fy;
    };
    for (int k = 2; k < 10; ++k) wall((k + 0.5) * kDx, 0.3, 0.0, 1.0);                  // top face y = 0.3
    for (int k = 1; k < 10; ++k)                                                         // lower face
        wall((k + 0.5) * kDx * c30, 0.3 - (k + 0.5) * kDx * s30, -s30, -c30);
    const std::size_t inside = p.push(0.3 * kDx, 0.3 - 0.05 * kDx, 1000 * kDx * kDx, 1000, ParticleKind::fluid, 0);
    const std::size_t below = p.push(0.6 * kDx, 0.3 - 0.72 * kDx, 1000 * kDx * kDx, 1000, ParticleKind::fluid, 0);
    ASSERT_LT(0.72 * kDx, (0.25 + 0.5) * kDx);          // within the window behind the top face
    ASSERT_GT((0.72 * kDx - 0.6 * kDx * t30) * c30, 0.25 * kDx);   // below the lower face, beyond minWallDistance
    for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = static_cast<std::int64_t>(i);
    const std::int64_t idInside = p.id[inside], idBelow = p.id[below];

    const SphSchemes s = sphtest::schemes(kDx, "hByDx 1.3; boundary { minWallDistance 0.25; type pressureInterpolation; }\n"
                                               "domain { min (-1 -1); max (2 2); }");
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); backgroundPressure 0; water { rho0 1000; gamma 7; c0 20; }", "phaseProperties"));
    StateInfo info;
    info.dx = kDx; info.h = s.h; info.phaseNames = {"water"}; info.groupNames = {"tip"};
    SphSolver solver(std::move(p), info, s, pp, {0, 0});
    solver.preSolve();                  // the cell list the guard searches
    SolverData& d = solver.data();
    WallPenetrationGuard guard;
    guard.init(d);
    guard.apply(d);
    const auto& P = d.p;
    const std::size_t a = static_cast<std::size_t>(d.indexOfId[static_cast<std::size_t>(idInside)]);
    const std::size_t b = static_cast<std::size_t>(d.indexOfId[static_cast<std::size_t>(idBelow)]);
    // out of the tip: above the top face's line or below the lower face's
    const bool aboveTop = P.y[a] > 0.3, belowLower = P.y[a] < 0.3 - P.x[a] * t30;
    EXPECT_TRUE(aboveTop || belowLower) << P.x[a] << " " << P.y[a];
    EXPECT_EQ(guard.corrections(), 1u);
    EXPECT_DOUBLE_EQ(P.x[b], 0.6 * kDx);
    EXPECT_DOUBLE_EQ(P.y[b], 0.3 - 0.72 * kDx);
}

// Loads on a fixed patch (forces function object with `patches`): the same
// blob falls onto the block as a fixed wall. The patch's load is the
// reaction of every pair force its particles give the fluid, so with the
// block the only wall it equals minus the walls' total force on the fluid
// (SolverData::wallForce, summed independently from the accelerations) to
// rounding, and the blob must have pushed it down. A patch that is not in
// the state, or a body's patch, is an error naming the patch.
TEST(RigidBody, PatchLoadIsTheReactionOfTheWallForces)
{
    const SphSchemes sc = sphtest::schemes(kDx, "hByDx 1.3; artificialViscosity { alpha 0.1; switch off; }\n"
        "XSPH { epsilon 0.5; } boundary { type pressureInterpolation; minWallDistance 0; }\n"
        "domain { min (-1 -2); max (2 2); }");
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); backgroundPressure 0; water { rho0 1000; gamma 7; c0 20; }", "phaseProperties"));
    StateInfo info;
    info.dx = kDx; info.h = sc.h; info.phaseNames = {"water"}; info.groupNames = {"block"};
    ParticleSet p = makeScene(true);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == static_cast<std::int32_t>(ParticleKind::body)) p.kind[i] = static_cast<std::int32_t>(ParticleKind::wall);
    SphSolver s(std::move(p), info, sc, pp, {0, 0});
    try
    {
        s.requestPatchLoads({"nope"}, "system/functions");
        ADD_FAILURE() << "an unknown patch was accepted";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("system/functions: no wall patch 'nope'"), std::string::npos) << e.what();
    }
    s.requestPatchLoads({"block"}, "system/functions");
    double impulse = 0;
    for (int i = 0; i < 200; ++i)
    {
        const double dt = s.maxDeltaT(0.3);
        s.step(dt);
        const auto& d = s.data();
        ASSERT_TRUE(d.havePatchLoads);
        ASSERT_EQ(d.patchLoads.size(), 1u);
        const auto& l = d.patchLoads[0];
        const double fx = l.forcePressure[0] + l.forceViscous[0], fy = l.forcePressure[1] + l.forceViscous[1];
        const double scale = 1e-12 * (std::abs(d.wallForce[1]) + 1.0);
        EXPECT_NEAR(fx, -d.wallForce[0], scale);
        EXPECT_NEAR(fy, -d.wallForce[1], scale);
        impulse += fy * dt;
    }
    EXPECT_LT(impulse, -0.1 * 100 * 1000 * kDx * kDx * 1.0);   // at least 10 % of the blob's momentum
}
