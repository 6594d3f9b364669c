// Prescribed wall motion: exact kinematics (derivatives of the ramped
// oscillation), rigid advance of positions and normals step by step, and a
// rolled tank whose walls no fluid particle crosses.
#include "PrescribedMotion.H"
#include "TankFixture.H"
#include "TmpDir.H"

#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace sph;

namespace
{

PrescribedMotion motion(const std::string& text)
{
    return PrescribedMotion::fromDictionary(Dictionary::parse(text, "constant/motionProperties"), {"tank"});
}

} // namespace

TEST(PrescribedMotion, DerivativesMatchFiniteDifferences)
{
    // central differences of X and theta: O(e^2) ~ 1e-8 relative, hence 1e-6
    for (const char* text : {"motion { type oscillatingLinear; amplitude 0.032; period 1.3; direction (3 4); function cos; rampTime 0.7; }",
                             "motion { type oscillatingRotating; origin (0.5 0); amplitude 0.1; omega 3.09; rampTime 1; }"})
    {
        const PrescribedMotion m = motion(text);
        ASSERT_TRUE(m.active());
        const double e = 1e-5;
        for (double t : {0.1, 0.5, 0.69, 0.9, 2.3})
        {
            const RigidState a = m.state(t - e), b = m.state(t), c = m.state(t + e);
            for (int k = 0; k < 2; ++k)
            {
                EXPECT_NEAR(b.V[k], (c.X[k] - a.X[k]) / (2 * e), 1e-6) << text << " t " << t;
                EXPECT_NEAR(b.A[k], (c.V[k] - a.V[k]) / (2 * e), 1e-6) << text << " t " << t;
            }
            EXPECT_NEAR(b.omega, (c.theta - a.theta) / (2 * e), 1e-6);
            EXPECT_NEAR(b.alpha, (c.omega - a.omega) / (2 * e), 1e-6);
        }
        // the ramp starts the motion at rest
        const RigidState z = m.state(0.0);
        EXPECT_EQ(z.V[0], 0.0); EXPECT_EQ(z.omega, 0.0);
    }
    // direction is normalised; cos starts displaced by A along it
    const RigidState s = motion("motion { type oscillatingLinear; amplitude 0.5; omega 1; direction (3 4); function cos; }").state(0);
    EXPECT_NEAR(s.X[0], 0.3, 1e-15); EXPECT_NEAR(s.X[1], 0.4, 1e-15);
}

TEST(PrescribedMotion, AdvanceIsTheExactRigidMotion)
{
    SphSolver s = sphtest::makeTankSolver(0.02, "pressureInterpolation");
    SolverData& d = s.data();
    const PrescribedMotion m = motion("motion { type oscillatingRotating; origin (0.2 0); amplitude 0.2; period 2; }");
    const ParticleSet p0 = d.p;
    m.setKinematics(d, 0.0);
    double t = 0;
    for (int i = 0; i < 1000; ++i) { m.advance(d, t, 7.3e-4); t += 7.3e-4; }
    const double th = m.state(t).theta, c = std::cos(th), sn = std::sin(th);
    for (std::size_t i = 0; i < d.p.size(); ++i)
    {
        if (d.p.kind[i] == 0) { ASSERT_EQ(d.p.x[i], p0.x[i]); continue; }   // fluid untouched
        const double rx = p0.x[i] - 0.2, ry = p0.y[i];
        // 1000 incremental rotations: round-off ~1e-13 m
        EXPECT_NEAR(d.p.x[i], 0.2 + c * rx - sn * ry, 1e-12);
        EXPECT_NEAR(d.p.y[i], sn * rx + c * ry, 1e-12);
        EXPECT_NEAR(std::hypot(d.p.nx[i], d.p.ny[i]), 1.0, 1e-12);
        EXPECT_NEAR(d.p.u[i], -m.state(t).omega * d.p.y[i], 1e-12);
        // the tank frame's map is the same motion
        const Vector2 r = m.toLab({p0.x[i], p0.y[i]}, t);
        EXPECT_NEAR(d.p.x[i], r[0], 1e-12);
        EXPECT_NEAR(d.p.y[i], r[1], 1e-12);
    }
}

// toLab and toTank of a combined motion (table: translation and rotation)
// are inverse to each other and map the origin to the moved origin.
TEST(PrescribedMotion, TankFrameMap)
{
    // the table is read when the motion is made: its directory is gone before the motion is used
    const PrescribedMotion m = [] {
        const sphtest::TmpDir tmp("sphTankFrameTest");
        const auto& dir = tmp.path;
        std::filesystem::create_directories(dir / "constant");
        std::ofstream(dir / "constant" / "table.dat") << "0 0.1 0 0.2\n1 0.3 0.05 -0.1\n2 0.2 0.1 0.3\n";
        return PrescribedMotion::fromDictionary(
            Dictionary::parse("motion { type table; file \"constant/table.dat\"; origin (0.5 0.1); }", "motionProperties"),
            {"tank"}, dir);
    }();
    const Vector2 atStart = m.toLab({0.3, 0.7}, 0.0);
    EXPECT_NEAR(atStart[0], 0.3, 1e-14);   // the geometry is the position at t = 0
    EXPECT_NEAR(atStart[1], 0.7, 1e-14);
    for (double t : {0.4, 1.0, 1.7})
    {
        const RigidState s = m.state(t), s0 = m.state(0.0);
        const Vector2 o = m.toLab({0.5, 0.1}, t);
        EXPECT_NEAR(o[0], 0.5 + s.X[0] - s0.X[0], 1e-14);
        EXPECT_NEAR(o[1], 0.1 + s.X[1] - s0.X[1], 1e-14);
        const Vector2 r = m.toLab({0.9, 0.4}, t), back = m.toTank(r, t);
        EXPECT_NEAR(back[0], 0.9, 1e-14);
        EXPECT_NEAR(back[1], 0.4, 1e-14);
        // distances are kept; the angle turns by theta(t) - theta(0)
        EXPECT_NEAR(std::hypot(r[0] - o[0], r[1] - o[1]), std::hypot(0.4, 0.3), 1e-14);
        EXPECT_NEAR(std::atan2(r[1] - o[1], r[0] - o[0]) - std::atan2(0.3, 0.4), s.theta - s0.theta, 1e-13);
    }
}

TEST(PrescribedMotion, BadInput)
{
    auto err = [](const std::string& text) {
        try { motion(text); } catch (const FatalError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_NE(err("motion { type table; }").find("file"), std::string::npos);
    EXPECT_NE(err("motion { type table; file \"noSuchFile.dat\"; }").find("noSuchFile.dat"), std::string::npos);
    EXPECT_NE(err("motion { type oscillatingLinear; amplitude 1; }").find("omega"), std::string::npos);
    EXPECT_NE(err("motion { type oscillatingLinear; amplitude 1; omega 1; patches (lid); }").find("tank"), std::string::npos);
    EXPECT_NE(err("motion { type oscillatingRotating; amplitude 1; omega 1; }").find("origin"), std::string::npos);
    EXPECT_NE(err("motion { type spin; }").find("oscillatingRotating"), std::string::npos);
}

TEST(PrescribedMotion, TableFollowsTheSampledMotion)
{
    // x = A sin(w t), theta = th0 sin(w t) sampled every 0.01 s over 3 s and
    // read back through natural cubic splines: in the interior the spline
    // errors are O(h^4) in position, O(h^3) in velocity and O(h^2) in
    // acceleration (h = 0.01: ~1e-9, ~1e-7 and ~1e-4 of the amplitudes)
    const sphtest::TmpDir tmp("sphMotionTable");
    const auto& dir = tmp.path;
    std::filesystem::create_directories(dir / "constant");
    const double A = 0.032, w = 2 * M_PI / 1.3, th0 = 0.05;
    {
        std::ofstream f(dir / "constant" / "tank.dat");
        f << "# t x y theta\n";
        for (int i = 0; i <= 300; ++i)
        {
            const double t = 0.01 * i;
            f.precision(17);
            f << t << " " << A * std::sin(w * t) << " 0 " << th0 * std::sin(w * t) << "\n";
        }
    }
    const PrescribedMotion m = PrescribedMotion::fromDictionary(
        Dictionary::parse("motion { type table; file \"constant/tank.dat\"; origin (0.5 0); }", "motionProperties"),
        {"tank"}, dir);
    for (double t : {0.3, 0.777, 1.234, 2.0})
    {
        const RigidState s = m.state(t);
        EXPECT_NEAR(s.X[0], A * std::sin(w * t), 1e-8 * A) << t;
        EXPECT_NEAR(s.V[0], A * w * std::cos(w * t), 1e-5 * A * w) << t;
        EXPECT_NEAR(s.A[0], -A * w * w * std::sin(w * t), 2e-3 * A * w * w) << t;
        EXPECT_NEAR(s.theta, th0 * std::sin(w * t), 1e-8 * th0) << t;
        EXPECT_EQ(s.X[1], 0.0);
    }
    // after the table: the last values hold, at rest
    const RigidState e = m.state(5.0);
    EXPECT_NEAR(e.X[0], A * std::sin(w * 3.0), 1e-12);
    EXPECT_EQ(e.V[0], 0.0);
    // a non-monotonic table names its line
    {
        std::ofstream f(dir / "constant" / "bad.dat");
        f << "0 0 0 0\n0.1 0 0 0\n0.05 0 0 0\n";
    }
    try
    {
        PrescribedMotion::fromDictionary(
            Dictionary::parse("motion { type table; file \"constant/bad.dat\"; }", "motionProperties"), {"tank"}, dir);
        FAIL() << "no error";
    }
    catch (const FatalError& err)
    {
        EXPECT_NE(std::string(err.what()).find("bad.dat:3"), std::string::npos) << err.what();
    }
    // a row that does not start with a number, and a row with a fifth column, name their
    // line (before 2026-12-17 the first was skipped and the second's column ignored silently);
    // blank lines and # comments stay allowed
    const auto tableError = [&](const std::string& text) -> std::string {
        std::ofstream(dir / "constant" / "bad.dat") << text;
        try
        {
            PrescribedMotion::fromDictionary(
                Dictionary::parse("motion { type table; file \"constant/bad.dat\"; }", "motionProperties"), {"tank"},
                dir);
        }
        catch (const FatalError& err) { return err.what(); }
        return "";
    };
    std::string msg = tableError("# t x y theta\n0 0 0 0\n\n   \nt=0.1 0 0 0\n0.2 0 0 0\n");
    EXPECT_NE(msg.find("bad.dat:5: expected four numbers"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'t=0.1 0 0 0'"), std::string::npos) << msg;
    msg = tableError("0 0 0 0\n0.1 0 0 0 7\n");
    EXPECT_NE(msg.find("bad.dat:2: more than four columns ('7'"), std::string::npos) << msg;
    EXPECT_EQ(tableError("# header\n0 0 0 0   # start\n\n0.1 0 0 0\n"), "");
    msg = tableError(std::string(200, 'x') + "\n");
    EXPECT_NE(msg.find("..."), std::string::npos) << msg;
    EXPECT_LT(msg.size(), 250u) << msg;   // the user's text is echoed truncated
}

TEST(PrescribedMotion, RolledTankKeepsTheWaterInside)
{
    // roll 0.1 rad at 2 rad/s about the bottom centre for 1.5 s: no fluid
    // particle may cross the moving walls (tank frame: 0 < x' < W, y' > 0)
    SphSolver s = sphtest::makeTankSolver(0.02, "pressureInterpolation");
    s.setMotion(motion("motion { type oscillatingRotating; origin (0.2 0); amplitude 0.1; omega 2; rampTime 0.5; }"));
    while (s.time() < 1.5) s.step(s.maxDeltaT(0.3));
    const double th = s.motion().state(s.time()).theta, c = std::cos(th), sn = std::sin(th);
    const auto& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.kind[i] != 0) continue;
        const double rx = P.x[i] - 0.2, ry = P.y[i];
        const double xt = c * rx + sn * ry + 0.2, yt = -sn * rx + c * ry;   // tank frame
        ASSERT_GT(xt, 0.0) << i; ASSERT_LT(xt, 0.4) << i; ASSERT_GT(yt, 0.0) << i;
    }
}
