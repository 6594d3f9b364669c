/*---------------------------------------------------------------------------*\
  Unit tests of the sampling function objects (probes, waveGauges) on
  synthetic particle lattices with known fields: hydrostatic pressure,
  uniform velocity, a two-phase interface, flat and sloped free surfaces,
  wall-mounted pressure probes (fixed and on a moving wall).
\*---------------------------------------------------------------------------*/
#include "FunctionObject.H"
#include "Probes.H"
#include "WaveGauges.H"
#include "PrescribedMotion.H"
#include "Interface.H"
#include <array>

#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{

namespace fs = std::filesystem;
using namespace sph;

constexpr double dx = 0.01;
constexpr double rho0 = 1000.0;
constexpr double g = 9.81;

using sphtest::TmpDir;

PhaseProperties phases(const std::string& text)
{
    return PhaseProperties::fromDictionary(Dictionary::parse(text, "phaseProperties"));
}

//- SolverData with the case's scales (dx 0.01, h = 1.3 dx, cubic spline)
SolverData emptyData(const std::string& phaseText = "phases (water); water { rho0 1000; c0 20; }")
{
    SolverData d;
    d.schemes.dx = dx;
    d.schemes.hByDx = 1.3;
    d.schemes.h = 1.3 * dx;
    d.schemes.kernel = KernelType::of<CubicSpline>();
    d.phases = phases(phaseText);
    d.g = {0.0, -g};
    d.info.dx = dx;
    d.info.h = d.schemes.h;
    return d;
}

//- Fluid lattice filling [0, L] x [0, H] (particle centres at (i+1/2) dx),
//  hydrostatic p = rho0 g (H - y), V = dx^2 exactly (rho = rho0)
void addWater(SolverData& d, double L, double H, int phase = 0, double rho = rho0)
{
    const int nx = static_cast<int>(std::lround(L / dx)), ny = static_cast<int>(std::lround(H / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            const std::size_t k = d.p.push(x, y, rho * dx * dx, rho, ParticleKind::fluid, phase);
            d.p.p[k] = rho0 * g * (H - y);
        }
}

//- Three wall layers below y = 0 (layer 0 at -dx/2), normal +y, foot point
//  on y = 0, pressure continuing the hydrostatic field
void addBottomWall(SolverData& d, double L, double H)
{
    const int nx = static_cast<int>(std::lround(L / dx));
    for (int layer = 0; layer < 3; ++layer)
        for (int i = -3; i < nx + 3; ++i)
        {
            const double x = (i + 0.5) * dx, y = -(layer + 0.5) * dx;
            const std::size_t k = d.p.push(x, y, rho0 * dx * dx, rho0, ParticleKind::wall, 0);
            d.p.layer[k] = layer;
            d.p.group[k] = 0;
            d.p.nx[k] = 0.0;
            d.p.ny[k] = 1.0;
            d.p.wx[k] = x;
            d.p.wy[k] = 0.0;
            d.p.p[k] = rho0 * g * (H - y);
        }
    d.info.groupNames = {"bottom"};
}

FunctionObjectList build(const std::string& text, const SolverData& d, const fs::path& caseDir,
                         bool toStdout = false)
{
    FunctionObjectOptions o;
    o.toStdout = toStdout;
    return FunctionObjectList::fromDictionary(Dictionary::parse(text, "functions"), caseDir, d, 0.0, o);
}

const Probes& probesOf(FunctionObjectList& l, std::size_t i = 0) { return dynamic_cast<const Probes&>(l[i]); }
const WaveGauges& gaugesOf(FunctionObjectList& l, std::size_t i = 0) { return dynamic_cast<const WaveGauges&>(l[i]); }

std::string slurp(const fs::path& f)
{
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace


// Hydrostatic lattice 0.5 m x 0.3 m. Interior probes (more than 2h = 2.6 dx
// from the free surface and the sides): the support is full, so Shepard
// interpolation of the linear field is exact up to the first moment of the
// lattice inside the support. At points of lattice symmetry (a particle, the
// centre of four particles) that moment vanishes: exact to rounding
// (1e-9 relative allows for summing ~20 terms of size 3e3). At arbitrary
// points the moment is a lattice-aliasing residue: over 2000 random interior
// points the largest error was 0.0035 rho g dx (cubic spline, h = 1.3 dx;
// 0.0055 with Wendland C2). We assert 0.01 rho g dx (3x the measured worst
// case: not fragile, but a wrong volume, kernel or support fails it by
// orders of magnitude) and the stated requirement of 0.5 % relative.
TEST(Probes, HydrostaticInteriorOfLattice)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    auto l = build("probes { type probes; fields (p); probeLocations ((0.205 0.105) (0.21 0.11) "
                   "(0.2345 0.1234) (0.3711 0.0519) (0.1 0.25));}",
                   d, tmp.path);
    l.execute(d, true);
    const auto& pr = probesOf(l);
    const auto& v = pr.lastValues()[0];
    ASSERT_EQ(v.size(), 5u);
    auto exact = [&](std::size_t i) { return rho0 * g * (H - pr.locations()[i][1]); };
    EXPECT_NEAR(v[0], exact(0), 1e-9 * exact(0)) << "at a particle";
    EXPECT_NEAR(v[1], exact(1), 1e-9 * exact(1)) << "centre of four particles";
    for (std::size_t i = 2; i < 5; ++i)
    {
        EXPECT_NEAR(v[i], exact(i), 0.01 * rho0 * g * dx) << "probe " << i;
        EXPECT_LT(std::abs(v[i] - exact(i)) / exact(i), 5e-3) << "the stated 0.5 % requirement";
    }
}

// Near the free surface the support is cut: the Shepard average is taken
// over particles lying mostly below the point, so it over-estimates p
// (documented in Probes.H). Measured 0.115 rho g dx one spacing below the
// surface; the test pins sign and size (0.05 to 0.3 rho g dx) so that a
// change of method is noticed.
TEST(Probes, NearFreeSurfaceIsBiasedHigh)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    auto l = build("probes { type probes; fields (p); probeLocations ((0.25 0.29));}", d, tmp.path);
    l.execute(d, true);
    const double err = probesOf(l).lastValues()[0][0] - rho0 * g * 0.01;
    EXPECT_GT(err, 0.05 * rho0 * g * dx);
    EXPECT_LT(err, 0.3 * rho0 * g * dx);
}

// Constant fields are reproduced exactly by Shepard interpolation anywhere
// the probe sees fluid (1e-12 relative: rounding of ~20 terms), even with
// a cut support; a probe with no fluid within 2h gives NaN.
TEST(Probes, ConstantFieldsAndDryProbe)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    addWater(d, 0.3, 0.2);
    for (std::size_t i = 0; i < d.p.size(); ++i) { d.p.u[i] = 1.5; d.p.v[i] = -0.25; d.p.rho[i] = 1003.0; }
    auto l = build("probes { type probes; fields (U rho); "
                   "probeLocations ((0.1 0.1) (0.299 0.199) (0.105 0.2209) (0.105 0.2211) (-1 -1));}",
                   d, tmp.path);
    l.execute(d, true);
    const auto& v = probesOf(l).lastValues();
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_NEAR(v[0][2 * i], 1.5, 1.5e-12);
        EXPECT_NEAR(v[0][2 * i + 1], -0.25, 0.25e-12);
        EXPECT_NEAR(v[1][i], 1003.0, 1003.0e-12);
    }
    // support 2h = 0.026: the top particle row is at 0.195, so 0.2209 above
    // the particle at x = 0.105 is inside the support, 0.2211 just outside
    EXPECT_FALSE(std::isnan(v[1][2]));
    EXPECT_TRUE(std::isnan(v[1][3]));
    EXPECT_TRUE(std::isnan(v[0][8]) && std::isnan(v[0][9]) && std::isnan(v[1][4]));
}

// Two phases side by side with equal particle volumes: on the interface
// line x = 0.25 the water fraction is 1/2 by mirror symmetry (exact to
// rounding), inside each phase it is exactly 1 or 0. "phase" is the liquid
// (largest rho0) whichever order the phases are listed in.
TEST(Probes, PhaseFraction)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData("phases (air water); water { rho0 1000; c0 20; } air { rho0 1; c0 200; gamma 1.4; }");
    const int air = 0, water = 1;
    const int n = 50;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            const bool w = x < 0.25;
            const double rho = w ? 1000.0 : 1.0;
            d.p.push(x, y, rho * dx * dx, rho, ParticleKind::fluid, w ? water : air);
        }
    auto l = build("probes { type probes; fields (phase alpha.air alpha.water); "
                   "probeLocations ((0.25 0.25) (0.1 0.2) (0.4 0.2) (0.2512 0.1703));}",
                   d, tmp.path);
    l.execute(d, true);
    const auto& v = probesOf(l).lastValues();
    EXPECT_NEAR(v[0][0], 0.5, 1e-12);
    EXPECT_NEAR(v[1][0], 0.5, 1e-12);
    EXPECT_NEAR(v[0][1], 1.0, 1e-12);
    EXPECT_NEAR(v[0][2], 0.0, 1e-12);
    EXPECT_NEAR(v[2][1], 1.0, 1e-12);
    EXPECT_NEAR(v[1][2], 1.0, 1e-12);
    // fractions add up to one anywhere
    EXPECT_NEAR(v[1][3] + v[2][3], 1.0, 1e-12);
    EXPECT_LT(v[0][3], 0.5);   // just right of the interface: less water
}

// Pressure sensor on a wall (the point on the wall surface y = 0) in
// hydrostatics, true value rho g H. Fluid only, the cut support averages
// the rows 0.5, 1.5, 2.5 dx above the wall: measured 0.64 rho g dx too low.
// wallProbes on adds the layer-0 wall particles (at -dx/2): measured
// -0.12 rho g dx. Asserted: fluid-only more than 0.5 rho g dx too low (the
// documented bias), wall probe within 0.25 rho g dx (2x the measured error;
// without the wall particles it fails) and less than half the fluid-only
// error.
TEST(Probes, WallProbeOnSurface)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    addBottomWall(d, 0.5, H);
    auto l = build("fluidOnly { type probes; fields (p); probeLocations ((0.253 0));}"
                   "sensor { type probes; fields (p U); probeLocations ((0.253 0) (0.253 0.1)); wallProbes on;}",
                   d, tmp.path);
    l.execute(d, true);
    const auto& fluidOnly = probesOf(l, 0);
    const auto& sensor = probesOf(l, 1);
    EXPECT_FALSE(fluidOnly.isWallProbe(0));
    EXPECT_TRUE(sensor.isWallProbe(0));
    EXPECT_FALSE(sensor.isWallProbe(1)) << "0.1 m above the wall is not a wall probe";
    const double exact = rho0 * g * H;
    const double errFluid = fluidOnly.lastValues()[0][0] - exact;
    const double errWall = sensor.lastValues()[0][0] - exact;
    EXPECT_LT(errFluid, -0.5 * rho0 * g * dx);
    EXPECT_LT(std::abs(errWall), 0.5 * std::abs(errFluid));
    EXPECT_LT(std::abs(errWall), 0.25 * rho0 * g * dx);
    // the second probe is an interior fluid probe: exact as above
    EXPECT_NEAR(sensor.lastValues()[0][1], rho0 * g * (H - 0.1), 0.01 * rho0 * g * dx);

    // a dry wall sensor stays NaN (wall particles alone do not count)
    SolverData dry = emptyData();
    addBottomWall(dry, 0.5, H);
    dry.p.push(0.45, 0.2, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    auto l2 = build("sensor { type probes; fields (p); probeLocations ((0.253 0)); wallProbes on;}", dry,
                    tmp.path / "dry");
    l2.execute(dry, true);
    EXPECT_TRUE(probesOf(l2).isWallProbe(0));
    EXPECT_TRUE(std::isnan(probesOf(l2).lastValues()[0][0]));
}

// interpolationScheme MLS: the same wall point read from the fluid alone by a first-order MLS
// fit gives the hydrostatic rho g H to round-off (the field is linear on the lattice), whatever
// the wall particles hold (their pressure set to nonsense here: the Shepard wall probe moves
// with it, the MLS one does not), and an interior probe as exactly. The documented Shepard
// errors above (0.64 and 0.12 rho g dx) are what this sensor removes.
TEST(Probes, MlsWallProbeIsExactForHydrostatics)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    addBottomWall(d, 0.5, H);
    for (std::size_t i = 0; i < d.p.size(); ++i)
        if (!d.p.isFluid(i)) d.p.p[i] = 1e6;
    auto l = build("mls { type probes; fields (p rho); probeLocations ((0.253 0) (0.253 0.1)); wallProbes on;"
                   " interpolationScheme MLS; }"
                   "shepard { type probes; fields (p); probeLocations ((0.253 0)); wallProbes on; }",
                   d, tmp.path);
    l.execute(d, true);
    const auto& mls = probesOf(l, 0);
    EXPECT_TRUE(mls.isWallProbe(0));
    EXPECT_NEAR(mls.lastValues()[0][0], rho0 * g * H, 1e-9 * rho0 * g * H);
    EXPECT_NEAR(mls.lastValues()[0][1], rho0 * g * (H - 0.1), 1e-9 * rho0 * g * H);
    EXPECT_GT(probesOf(l, 1).lastValues()[0][0], 2 * rho0 * g * H) << "the Shepard wall probe reads the walls";
    // an unknown scheme names file, line and key
    try
    {
        build("bad { type probes; fields (p); probeLocations ((0.253 0)); interpolationScheme cubic; }", d,
              tmp.path / "bad");
        ADD_FAILURE() << "interpolationScheme cubic accepted";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("interpolationScheme"), std::string::npos) << e.what();
    }
}

// A wall probe follows its wall: after a rigid translation of everything
// (fluid and wall) by (0.1, 0.05) the wall probe has moved with it and
// reads the same pressure (to rounding); a fluid probe stays fixed in space.
TEST(Probes, WallProbeMovesWithWall)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    addBottomWall(d, 0.5, H);
    auto l = build("sensor { type probes; fields (p); probeLocations ((0.253 0) (0.253 0.1)); wallProbes on;}",
                   d, tmp.path);
    l.execute(d, true);
    const double p0 = probesOf(l).lastValues()[0][0];
    for (std::size_t i = 0; i < d.p.size(); ++i)
    {
        d.p.x[i] += 0.1;
        d.p.y[i] += 0.05;
        d.p.wx[i] += 0.1;
        d.p.wy[i] += 0.05;
    }
    d.info.time = 0.1;
    d.info.step = 1;
    l.execute(d, true);
    const auto& pr = probesOf(l);
    EXPECT_NEAR(pr.locations()[0][0], 0.353, 1e-12);
    EXPECT_NEAR(pr.locations()[0][1], 0.05, 1e-12);
    EXPECT_NEAR(pr.lastValues()[0][0], p0, 1e-9 * p0);
    EXPECT_EQ(pr.locations()[1][0], 0.253);
    EXPECT_EQ(pr.locations()[1][1], 0.1);
}

// The files: one per field, OpenFOAM header, readable by
// readPostProcessingFile, NaN written as "nan".
TEST(Probes, OutputFiles)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    addWater(d, 0.3, 0.2);
    {
        auto l = build("probes { type probes; fields (p U); probeLocations ((0.1 0.05) (5 5));}", d, tmp.path);
        l.execute(d, true);
        d.info.time = 0.5;
        d.info.step = 10;
        l.execute(d, true);
        l.write();
    }
    const fs::path pFile = tmp.path / "postProcessing" / "probes" / "0" / "p";
    ASSERT_TRUE(fs::exists(pFile));
    const std::string text = slurp(pFile);
    EXPECT_NE(text.find("# Probe 0 (0.1 0.05)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# Probe 1 (5 5)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("nan"), std::string::npos) << text;
    const auto data = readPostProcessingFile(pFile);
    ASSERT_EQ(data.columnNames, (std::vector<std::string>{"Time", "0", "1"}));
    ASSERT_EQ(data.rows.size(), 2u);
    EXPECT_EQ(data.rows[1][0], 0.5);
    EXPECT_NEAR(data.rows[0][1], rho0 * g * 0.15, 1e-6 * rho0 * g * 0.15);
    EXPECT_TRUE(std::isnan(data.rows[0][2]));
    const auto u = readPostProcessingFile(tmp.path / "postProcessing" / "probes" / "0" / "U");
    EXPECT_EQ(u.columnNames, (std::vector<std::string>{"Time", "0_x", "0_y", "1_x", "1_y"}));
}

TEST(Probes, BadInput)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    auto message = [&](const std::string& text) {
        try
        {
            build(text, d, tmp.path);
        }
        catch (const FatalError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    auto m = message("probes { type probes; fields (p T); probeLocations ((0 0));}");
    EXPECT_NE(m.find("unknown field 'T'"), std::string::npos) << m;
    EXPECT_NE(m.find("alpha.water"), std::string::npos) << m;
    m = message("probes { type probes; fields (p); probeLocation ((0 0));}");
    EXPECT_NE(m.find("probeLocation"), std::string::npos) << m;
    m = message("probes { type probes; fields (p); probeLocations ();}");
    EXPECT_NE(m.find("at least one location"), std::string::npos) << m;
    m = message("probes { type probes; fields (p p); probeLocations ((0 0));}");
    EXPECT_NE(m.find("given twice"), std::string::npos) << m;
    m = message("probes { type probes; fields (alpha.oil); probeLocations ((0 0));}");
    EXPECT_NE(m.find("alpha.oil"), std::string::npos) << m;
}


// Flat surface at H = 0.3 (top particle row at H - dx/2): the colour
// crosses 0.5 at the surface; required within dx/4 (the scan step), for
// gauges at arbitrary x and with the three ways of giving the gauges
// (measured: 0.001 dx; dx/4 is the documented guarantee of the method).
TEST(WaveGauges, FlatSurface)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    addBottomWall(d, 0.5, H);
    auto l = build("g1 { type waveGauges; gaugeLocations ((0.05 0 0.6) (0.2537 0 0.6) (0.4 0.1 1));}"
                   "g2 { type waveGauges; x (0.05 0.3333); }"
                   "g3 { type waveGauges; x 0.1; yRange (0 0.5); }",
                   d, tmp.path);
    l.execute(d, true);
    for (std::size_t k = 0; k < 3; ++k)
        for (double h : gaugesOf(l, k).lastValues()) EXPECT_NEAR(h, H, 0.25 * dx) << "function " << k;
}

// Sloped surface y = 0.2 + 0.15 x (particles whose centre lies below it):
// required within dx/2. The particles resolve the line as a staircase of
// steps up to dx high, which dominates the error (measured over 200 gauges:
// 0.34 dx at slope 0.15, 0.42 dx at slope 0.05, 0.30 dx at slope 0.6).
TEST(WaveGauges, SlopedSurface)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    auto surface = [](double x) { return 0.2 + 0.15 * x; };
    for (int j = 0; j < 60; ++j)
        for (int i = 0; i < 50; ++i)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            if (y < surface(x)) d.p.push(x, y, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
        }
    auto l = build("g { type waveGauges; x (0.1 0.173 0.25 0.31 0.4); yRange (0 0.6); }", d, tmp.path);
    l.execute(d, true);
    const auto& gg = gaugesOf(l);
    for (std::size_t i = 0; i < gg.gauges().size(); ++i)
        EXPECT_NEAR(gg.lastValues()[i], surface(gg.gauges()[i].x), 0.5 * dx) << "gauge " << i;
}

// A dry line gives ymin, a line submerged to ymax gives ymax; in two-phase
// flow only the liquid counts (air above the water does not raise the
// surface), or the phase given.
TEST(WaveGauges, DrySubmergedAndTwoPhase)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 200; gamma 1.4; }");
    addWater(d, 0.5, 0.3, 0);
    const std::size_t nWater = d.p.size();
    for (int j = 30; j < 60; ++j)
        for (int i = 0; i < 50; ++i)
            d.p.push((i + 0.5) * dx, (j + 0.5) * dx, 1.0 * dx * dx, 1.0, ParticleKind::fluid, 1);
    ASSERT_GT(d.p.size(), nWater);
    auto l = build("g { type waveGauges; gaugeLocations ((0.25 0 0.6) (2 0.05 0.6) (0.25 0 0.2)); }"
                   "a { type waveGauges; x (0.25); yRange (0 0.5); phase air; }",
                   d, tmp.path);
    l.execute(d, true);
    const auto& v = gaugesOf(l, 0).lastValues();
    EXPECT_NEAR(v[0], 0.3, 0.25 * dx);
    EXPECT_EQ(v[1], 0.05) << "dry gauge gives ymin";
    EXPECT_EQ(v[2], 0.2) << "submerged gauge gives ymax";
    // air fills 0.3..0.6; its colour is >= 0.5 at the top of the range 0.5
    EXPECT_EQ(gaugesOf(l, 1).lastValues()[0], 0.5);
}

// Water on the lid (a film two particles thick under a lid at y = 0.6, as spray leaves it after
// a roof impact) over still water 0.3 deep: a gauge whose line reaches the lid reads the
// water's surface, not the lid (before 2026-12-24: 0.58, the film's underside); a film thicker
// than the kernel support below the line's top (a real layer) is still a surface; and the line
// submerged to its top with nothing below a gap still reads its top (DrySubmergedAndTwoPhase).
TEST(WaveGauges, WaterOnTheLidIsNotTheSurface)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    addWater(d, 0.5, 0.3);
    for (int j = 58; j < 60; ++j)
        for (int i = 0; i < 50; ++i) d.p.push((i + 0.5) * dx, (j + 0.5) * dx, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    auto l = build("g { type waveGauges; gaugeLocations ((0.25 0 0.6) (0.25 0 0.8)); }", d, tmp.path);
    l.execute(d, true);
    const auto& v = gaugesOf(l).lastValues();
    EXPECT_NEAR(v[0], 0.3, 0.25 * dx) << "the line to the lid reads the surface below the film";
    EXPECT_NEAR(v[1], 0.6, 0.25 * dx) << "a line 0.2 m above the film sees it as the surface";

    // water up to the top of the line with an air pocket below (a crest over entrained air):
    // the top stretch is thicker than the kernel support, so it is the surface, y1
    SolverData e = emptyData();
    for (int j = 0; j < 60; ++j)
        for (int i = 0; i < 50; ++i)
            if (j < 30 || j >= 40) e.p.push((i + 0.5) * dx, (j + 0.5) * dx, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    auto m = build("g { type waveGauges; gaugeLocations ((0.25 0 0.55)); }", e, tmp.path);
    m.execute(e, true);
    EXPECT_EQ(gaugesOf(m).lastValues()[0], 0.55) << "water over an air pocket, to the line's top";
}

// A dry line over a floor reads the floor, not below it: water 0 <= x <= 0.3 on a floor of
// three wall layers 0 <= x <= 0.5 (their centres at -dx/2 .. -5 dx/2); a gauge at x = 0.4
// without a y range, whose line then starts at the lowest wall particle (-2.5 dx), reads
// the floor's surface 0 to rounding, with either scan (before 2026-12-17: -2.5 dx); beyond
// the floor's end (x = 0.6, no wall within dx) it reads the line's bottom, as before.
TEST(WaveGauges, DryLineReadsTheFloor)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    addWater(d, 0.3, 0.2);
    addBottomWall(d, 0.5, 0.2);
    auto l = build("t { type waveGauges; x (0.15 0.4); }"
                   "b { type waveGauges; x (0.4 0.6); scan fromBottom; }", d, tmp.path);
    l.execute(d, true);
    EXPECT_NEAR(gaugesOf(l, 0).lastValues()[0], 0.2, 0.25 * dx) << "wet";
    EXPECT_NEAR(gaugesOf(l, 0).lastValues()[1], 0.0, 1e-12) << "dry, fromTop";
    EXPECT_NEAR(gaugesOf(l, 1).lastValues()[0], 0.0, 1e-12) << "dry, fromBottom";
    EXPECT_NEAR(gaugesOf(l, 1).lastValues()[1], -2.5 * dx, 1e-12) << "no floor under the line";
}

// scan fromBottom: the top of the column standing on the floor. A lattice
// column of depth H gives H within dx/4 (the colour crossing refines it;
// measured 0.001 dx); a blob of
// water flying 0.1 m above it is ignored (fromTop would report its top);
// a film one particle thick is seen (dx), where the floor-truncated colour
// function sees nothing; no particle near the floor gives ymin.
TEST(WaveGauges, FromBottomColumnFilmAndJet)
{
    TmpDir tmp("sphProbeTest");
    const double H = 0.2;
    SolverData d = emptyData();
    addWater(d, 0.3, H);                                   // 0 <= x <= 0.3
    for (int i = 0; i < 30; ++i)                           // film 0.3 < x < 0.6, one row
        d.p.push(0.3 + (i + 0.5) * dx, 0.5 * dx, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    for (int j = 0; j < 4; ++j)                            // blob above the column
        for (int i = 0; i < 10; ++i)
            d.p.push(0.1 + (i + 0.5) * dx, H + 0.1 + (j + 0.5) * dx, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    auto l = build("b { type waveGauges; x (0.15 0.45 0.8); yRange (0 1); scan fromBottom; }"
                   "t { type waveGauges; x (0.15); yRange (0 1); }", d, tmp.path);
    l.execute(d, true);
    const auto& v = gaugesOf(l, 0).lastValues();
    EXPECT_NEAR(v[0], H, 0.25 * dx) << "column";
    EXPECT_NEAR(v[1], dx, 1e-12) << "one-particle film";
    EXPECT_EQ(v[2], 0.0) << "dry";
    EXPECT_NEAR(gaugesOf(l, 1).lastValues()[0], H + 0.1 + 4 * dx, 0.25 * dx) << "fromTop sees the blob";
}

// scan wetLength (a resistance wave probe: floor + the length of line in water). On a floor:
// a column 0.15 m deep with a slab 0.25-0.35 m above it (an air cavity of 0.1 m between,
// a crest over entrained air) reads 0.15 + 0.10 = 0.25 within dx/2 (each of the three faces is
// a C = 0.5 crossing on a lattice, within dx/4 each: FlatSurface; measured 0.002 dx), where
// fromBottom reads the column (0.15) and fromTop the slab's top (0.35); a plain column reads
// its depth as the other scans do (within dx/4); a film one particle thick reads dx (the
// floor's zone walks the particles, as fromBottom); single spray particles 0.1 m above the
// column (colour 0.27 < 0.5) do not count; a dry line reads the floor.
TEST(WaveGauges, WetLengthCountsWaterOverACavity)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    addBottomWall(d, 1.0, 0.35);
    auto lattice = [&](double x0, double x1, double y0, double y1) {
        for (int j = static_cast<int>(std::lround(y0 / dx)); j < std::lround(y1 / dx); ++j)
            for (int i = static_cast<int>(std::lround(x0 / dx)); i < std::lround(x1 / dx); ++i)
                d.p.push((i + 0.5) * dx, (j + 0.5) * dx, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);
    };
    lattice(0.0, 0.3, 0.0, 0.15);     // column
    lattice(0.0, 0.3, 0.25, 0.35);    // slab over the cavity
    lattice(0.3, 0.6, 0.0, 0.15);     // plain column
    lattice(0.6, 0.8, 0.0, dx);       // film
    for (int i = 0; i < 3; ++i) d.p.push(0.45 + 0.1 * i, 0.25, rho0 * dx * dx, rho0, ParticleKind::fluid, 0);  // spray
    auto l = build("w { type waveGauges; x (0.15 0.45 0.7 0.9); yRange (0 0.6); scan wetLength; }"
                   "b { type waveGauges; x (0.15); yRange (0 0.6); scan fromBottom; }"
                   "t { type waveGauges; x (0.15); yRange (0 0.6); }", d, tmp.path);
    l.execute(d, true);
    const auto& v = gaugesOf(l, 0).lastValues();
    EXPECT_NEAR(v[0], 0.25, 0.5 * dx) << "column + slab over the cavity";
    EXPECT_NEAR(v[1], 0.15, 0.25 * dx) << "plain column, spray above it";
    EXPECT_NEAR(v[2], dx, 1e-12) << "one-particle film";
    EXPECT_NEAR(v[3], 0.0, 1e-12) << "dry: the floor";
    EXPECT_NEAR(gaugesOf(l, 1).lastValues()[0], 0.15, 0.25 * dx) << "fromBottom: the column";
    EXPECT_NEAR(gaugesOf(l, 2).lastValues()[0], 0.35, 0.25 * dx) << "fromTop: the slab's top";
    const std::string text = slurp(tmp.path / "postProcessing" / "w" / "0" / "height");
    EXPECT_NE(text.find("wetted length"), std::string::npos) << text;
}

// frame tank: a tank rolled by theta(1 s) = 0.3 sin(1) = 0.252 rad about
// (0.25, 0) (fluid, walls, foot points and normals turned rigidly, as the
// solver's walls are). In the tank frame the particles are the original
// lattice, so a tank-frame gauge must give the flat surface within dx/4
// (as FlatSurface) and a tank-frame probe the value at its tank point to
// rounding; a lab-frame gauge at the same x sees the tilted surface 4.2 dx
// lower (checked to differ by more than 3 dx: the frame is applied). The
// functions are built after the roll, as probeParticles on a later time is.
TEST(WaveGauges, TankFrameFollowsTheRoll)
{
    TmpDir tmp("sphProbeTest");
    fs::create_directories(tmp.path / "constant");
    std::ofstream(tmp.path / "constant" / "motionProperties")
        << "motion { type oscillatingRotating; origin (0.25 0); amplitude 0.3; omega 1; }\n";
    const double H = 0.3;
    SolverData d = emptyData();
    addWater(d, 0.5, H);
    addBottomWall(d, 0.5, H);
    auto unrolled = build("p { type probes; fields (p); probeLocations ((0.1 0.1) (0.25 0.2)); }", d, tmp.path);
    unrolled.execute(d, true);
    const auto p0 = probesOf(unrolled).lastValues()[0];

    const PrescribedMotion m = PrescribedMotion::read(tmp.path, d.info.groupNames);
    const double t = 1.0;
    for (std::size_t i = 0; i < d.p.size(); ++i)
    {
        const Vector2 r = m.toLab({d.p.x[i], d.p.y[i]}, t), w = m.toLab({d.p.wx[i], d.p.wy[i]}, t);
        const Vector2 n = m.toLab({0.25 + d.p.nx[i], d.p.ny[i]}, t), o = m.toLab({0.25, 0}, t);
        d.p.x[i] = r[0]; d.p.y[i] = r[1]; d.p.wx[i] = w[0]; d.p.wy[i] = w[1];
        d.p.nx[i] = n[0] - o[0]; d.p.ny[i] = n[1] - o[1];
    }
    d.info.time = t;
    auto l = build("g { type waveGauges; x (0.05 0.2 0.45); yRange (0 0.6); frame tank; }"
                   "lab { type waveGauges; x 0.05; yRange (-0.2 0.6); }"
                   "p { type probes; fields (p); probeLocations ((0.1 0.1) (0.25 0.2)); frame tank; }",
                   d, tmp.path);
    l.execute(d, true);
    for (double h : gaugesOf(l, 0).lastValues()) EXPECT_NEAR(h, H, 0.25 * dx);
    EXPECT_GT(std::abs(gaugesOf(l, 1).lastValues()[0] - H), 3 * dx);
    const auto& pr = dynamic_cast<const Probes&>(l[2]);
    for (std::size_t a = 0; a < 2; ++a) EXPECT_NEAR(pr.lastValues()[0][a], p0[a], 1e-9 * p0[a]);
    const Vector2 r = m.toLab({0.1, 0.1}, t);
    EXPECT_NEAR(pr.locations()[0][0], r[0], 1e-12);
    EXPECT_NEAR(pr.locations()[0][1], r[1], 1e-12);
    EXPECT_NE(slurp(tmp.path / "postProcessing/g/0/height").find("tank frame"), std::string::npos);
}

TEST(WaveGauges, BadInput)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData();
    auto message = [&](const std::string& text) {
        try
        {
            build(text, d, tmp.path);
        }
        catch (const FatalError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    auto m = message("g { type waveGauges; }");
    EXPECT_NE(m.find("either 'gaugeLocations"), std::string::npos) << m;
    m = message("g { type waveGauges; x (0.1); gaugeLocations ((0.1 0 1)); }");
    EXPECT_NE(m.find("either"), std::string::npos) << m;
    m = message("g { type waveGauges; gaugeLocations ((0.1 0)); }");
    EXPECT_NE(m.find("(x ymin ymax)"), std::string::npos) << m;
    m = message("g { type waveGauges; gaugeLocations ((0.1 1 0)); }");
    EXPECT_NE(m.find("ymax must be above ymin"), std::string::npos) << m;
    m = message("g { type waveGauges; gaugeLocations ((0.1 0 1)); yRange (0 1); }");
    EXPECT_NE(m.find("yRange"), std::string::npos) << m;
    m = message("g { type waveGauges; x (0.1); phase oil; }");
    EXPECT_NE(m.find("oil"), std::string::npos) << m;
    EXPECT_NE(m.find("water"), std::string::npos) << m;
}

// Marching squares of f = y - 0.3 on a 0.1-spaced grid: one straight line
// y = 0.3 across the grid, exactly (linear interpolation of a linear field).
TEST(Interface, MarchingSquaresOfALinearField)
{
    const std::size_t nx = 11, ny = 8;
    std::vector<double> f(nx * ny);
    for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) f[j * nx + i] = 0.1 * static_cast<double>(j) - 0.3 + 0.01;
    std::vector<std::array<double, 4>> seg;
    marchingSquares(f, nx, ny, 0.0, 0.0, 0.1, 0.01, seg);
    ASSERT_EQ(seg.size(), nx - 1);
    double len = 0;
    for (const auto& s : seg)
    {
        EXPECT_NEAR(s[1], 0.3, 1e-12);
        EXPECT_NEAR(s[3], 0.3, 1e-12);
        len += std::abs(s[2] - s[0]);
    }
    EXPECT_NEAR(len, 1.0, 1e-12);
    // a saddle cell gives two segments, never a crossing pair
    std::vector<double> sad = {1, 0, 1, 0};   // 2 x 2 nodes: (0,0)=1 (1,0)=0 (0,1)=1 (1,1)=0 -> not a saddle
    std::vector<double> saddle = {1, 0, 0, 1};
    seg.clear();
    marchingSquares(saddle, 2, 2, 0.0, 0.0, 1.0, 0.5, seg);
    EXPECT_EQ(seg.size(), 2u);
    seg.clear();
    marchingSquares(sad, 2, 2, 0.0, 0.0, 1.0, 0.5, seg);
    EXPECT_EQ(seg.size(), 1u);
}

// Water (y < 0.3) under air (0.3 < y < 0.5) on one lattice: by symmetry the
// volume fraction is 0.5 exactly on y = 0.3 midway between the rows; the
// grid nodes (dx/2 apart) do not lie on it and the fraction is not linear
// between them, so the contour is within 0.01 dx of it (measured 0.003 dx)
// wherever the support is full; the line runs across the lattice and ends
// where the fluid does (its colour 0.5, at the lattice's edge): length L
// within dx. One phase (the water alone): the colour's 0.5
// line of a flat surface is at the surface too (within dx/10; FlatSurface
// of the wave gauges). Files: interface_<step>.vtp and its series.
TEST(Interface, FlatInterfaceAndFreeSurface)
{
    TmpDir tmp("sphProbeTest");
    const double L = 0.5, H = 0.3;
    SolverData d = emptyData("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 20; }");
    addWater(d, L, H);
    const int ny = static_cast<int>(std::lround(0.2 / dx)), nx = static_cast<int>(std::lround(L / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            d.p.push((i + 0.5) * dx, H + (j + 0.5) * dx, dx * dx, 1.0, ParticleKind::fluid, 1);
    auto l = build("i { type interface; }", d, tmp.path);
    l.execute(d, true);
    l.write();
    const auto& fo = dynamic_cast<const Interface&>(l[0]);
    ASSERT_FALSE(fo.segments().empty());
    const double support = 2.0 * 1.3 * dx;
    for (const auto& s : fo.segments())
    {
        if (s[0] > support && s[0] < L - support) { EXPECT_NEAR(s[1], H, 0.01 * dx); }
    }
    EXPECT_NEAR(fo.length(), L, dx);
    EXPECT_TRUE(fs::exists(tmp.path / "VTK/i/interface_0.vtp"));
    EXPECT_NE(slurp(tmp.path / "VTK/i.vtp.series").find("\"i/interface_0.vtp\""), std::string::npos);
    EXPECT_FALSE(fs::exists(tmp.path / "postProcessing/i/0/interface_0.vtp"));
    EXPECT_NE(slurp(tmp.path / "postProcessing/i/0/interface.dat").find("length"), std::string::npos);

    SolverData w = emptyData();
    addWater(w, L, H);
    auto lw = build("i { type interface; spacing 0.002; }", w, tmp.path / "w");
    lw.execute(w, true);
    const auto& fw = dynamic_cast<const Interface&>(lw[0]);
    double top = 0;
    int n = 0;
    for (const auto& s : fw.segments())
        if (s[0] > support && s[0] < L - support && s[1] > 0.5 * H) { top += s[1]; ++n; }
    ASSERT_GT(n, 0);
    EXPECT_NEAR(top / n, H, 0.1 * dx);
}

// A water disc of radius 0.1 m (lattice nodes with r < R) in a box of air:
// the contour is a closed curve of length 2 pi R within 2 % (the lattice
// staircase of the disc edge, dx = R/10, and the grid's interpolation).
TEST(Interface, DiscLength)
{
    TmpDir tmp("sphProbeTest");
    SolverData d = emptyData("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 20; }");
    const double R = 0.1, c = 0.2;
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 40; ++i)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            const bool water = std::hypot(x - c, y - c) < R;
            d.p.push(x, y, (water ? 1000.0 : 1.0) * dx * dx, water ? 1000.0 : 1.0, ParticleKind::fluid, water ? 0 : 1);
        }
    auto l = build("i { type interface; }", d, tmp.path);
    l.execute(d, true);
    const auto& fo = dynamic_cast<const Interface&>(l[0]);
    EXPECT_NEAR(fo.length(), 2 * M_PI * R, 0.02 * 2 * M_PI * R);
    for (const auto& s : fo.segments()) EXPECT_NEAR(std::hypot(s[0] - c, s[1] - c), R, 0.5 * dx);
}
