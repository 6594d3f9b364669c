// Unit tests of the library side of seedParticles and makeBoundaryParticles
// (solver/geometry/FluidSeeding, BoundaryParticles, ParticleSubsets):
// dictionaries parsed from text, geometry from tests/data/geometry.
#include "BoundaryParticles.H"
#include "FluidSeeding.H"
#include "ParticleSubsets.H"

#include "Dictionary.H"
#include "Error.H"
#include "PhaseProperties.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace sph;

namespace
{

const std::filesystem::path dataDir = std::filesystem::path(SPH_TEST_DATA_DIR) / "geometry";

PhaseProperties waterAndAir()
{
    return PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air);\nbackgroundPressure 100;\n"
        "water { rho0 1000; gamma 7; c0 30; }\nair { rho0 1; gamma 1.4; c0 300; }\n",
        "constant/phaseProperties"));
}

Dictionary seedDict(const std::string& regions, const std::string& extra = "")
{
    return Dictionary::parse("geometry \"" + (dataDir / "rectangle.geo").string() + "\";\nregions\n{\n" + regions
                             + "\n}\n" + extra, "system/seedDict");
}

std::string fatalMessage(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no FatalError)";
}

const Vector2 g{0.0, -9.81};

} // namespace


// soundSpeed { type fromDepth; }: the depth of the water's region (0.6 m), recorded for the
// state file, and the hydrostatic densities from the c0 it gives (20 sqrt(g 0.6))
TEST(SeedFluid, liquidDepthAndSoundSpeedFromIt)
{
    const PhaseProperties phases = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air);\nbackgroundPressure 0;\n"
        "water { rho0 1000; gamma 7; soundSpeed { type fromDepth; } }\nair { rho0 1; gamma 1.4; c0 300; }\n",
        "constant/phaseProperties"));
    const auto res = seedFluid(seedDict("water { surface water; phase water; } air { surface air; phase air; }"),
                               ".", phases, g, 0.02);
    EXPECT_NEAR(res.liquidDepth, 0.6, 1e-12);   // the region's outline, not the lattice (0.58 + dx)
    ASSERT_TRUE(res.phases.resolved());
    const Phase& w = res.phases[0];
    EXPECT_NEAR(w.c0, 20.0 * std::sqrt(9.81 * 0.6), 1e-12);
    std::size_t nWater = 0;
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
        if (res.fluid.phase[i] == 0)
        {
            ++nWater;
            EXPECT_NEAR(w.pressure(res.fluid.rho[i]), res.fluid.p[i], 1e-6 * (1.0 + res.fluid.p[i]));
        }
    EXPECT_EQ(nWater, 1500u);
    // without a region of the liquid: no depth, and fromDepth says what to do
    const std::string msg = fatalMessage([&] { seedFluid(seedDict("air { surface air; phase air; }"), ".", phases, g, 0.02); });
    EXPECT_NE(msg.find("water/soundSpeed/type"), std::string::npos) << msg;
    EXPECT_NE(msg.find("records none"), std::string::npos) << msg;
}

TEST(SeedFluid, hydrostaticWaterColumn)
{
    const PhaseProperties phases = waterAndAir();
    const double dx = 0.02;
    const auto res = seedFluid(seedDict("water { surface water; phase water; }"), ".", phases, g, dx);
    ASSERT_EQ(res.fluid.size(), 1500u);
    ASSERT_EQ(res.regions.size(), 1u);
    EXPECT_NEAR(res.regions[0].freeSurface, 0.6, 1e-12);
    EXPECT_NEAR(res.regions[0].surfaceArea, 0.6, 1e-12);
    const Phase& w = phases[0];
    double mass = 0.0;
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
    {
        EXPECT_TRUE(res.fluid.isFluid(i));
        EXPECT_EQ(res.fluid.phase[i], 0);
        EXPECT_EQ(res.fluid.id[i], std::int64_t(i));
        const double pExpected = 100.0 + 1000.0 * 9.81 * (0.6 - res.fluid.y[i]);
        EXPECT_NEAR(res.fluid.p[i], pExpected, 1e-9 * pExpected);
        EXPECT_NEAR(w.pressure(res.fluid.rho[i]), res.fluid.p[i], 1e-6 * pExpected);   // EOS consistent
        EXPECT_NEAR(res.fluid.m[i], res.fluid.rho[i] * dx * dx, 1e-15);
        EXPECT_EQ(res.fluid.u[i], 0.0);
        mass += res.fluid.m[i];
    }
    EXPECT_NEAR(res.regions[0].mass, mass, 1e-9 * mass);
    // bottom row: y = dx/2
    std::size_t bottom = 0;
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
        if (std::abs(res.fluid.y[i] - 0.01) < 1e-12)
        {
            ++bottom;
            EXPECT_NEAR(res.fluid.p[i], 100.0 + 1000.0 * 9.81 * 0.59, 1e-6);
        }
    EXPECT_EQ(bottom, 50u);
}

TEST(SeedFluid, twoPhasesFreeSurfaceAndHydrostaticOff)
{
    const PhaseProperties phases = waterAndAir();
    const double dx = 0.05;
    const auto res = seedFluid(seedDict("water { phase water; freeSurface 0.5; }\nair { phase air; }", "hydrostatic off;"),
                               ".", phases, g, dx);
    ASSERT_EQ(res.regions.size(), 2u);
    EXPECT_EQ(res.regions[0].nParticles, 20u * 12u);
    EXPECT_EQ(res.regions[1].nParticles, 20u * 8u);
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
    {
        const int ph = res.fluid.phase[i];
        EXPECT_EQ(res.fluid.p[i], 100.0);
        EXPECT_EQ(res.fluid.rho[i], phases[std::size_t(ph)].rho0);
        EXPECT_EQ(ph, res.fluid.y[i] < 0.6 ? 0 : 1);
    }
    const auto hyd = seedFluid(seedDict("water { phase water; freeSurface 0.5; }"), ".", phases, g, dx);
    for (std::size_t i = 0; i < hyd.fluid.size(); ++i)
        EXPECT_NEAR(hyd.fluid.p[i], 100.0 + 9810.0 * (0.5 - hyd.fluid.y[i]), 1e-6);
}

// Water (0 <= y <= 0.6) under air (0.6 <= y <= 1): the two-layer formula of
// shared/reference/README.md, p = chi + rho_a g (H - y) in the air and
// chi + rho_a g (H - h_w) + rho_w g (h_w - y) in the water, to rounding
// (1e-12 relative: a sum of two exact products).
TEST(SeedFluid, twoLayerHydrostaticStart)
{
    const PhaseProperties phases = waterAndAir();
    const auto res = seedFluid(seedDict("water { phase water; }\nair { phase air; }"), ".", phases, g, 0.05);
    ASSERT_EQ(res.fluid.size(), 400u);
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
    {
        const double y = res.fluid.y[i];
        const bool water = res.fluid.phase[i] == 0;
        const double p = water ? 100.0 + 1.0 * 9.81 * 0.4 + 1000.0 * 9.81 * (0.6 - y) : 100.0 + 1.0 * 9.81 * (1.0 - y);
        EXPECT_NEAR(res.fluid.p[i], p, 1e-12 * p) << "y " << y;
        EXPECT_NEAR(res.fluid.rho[i], phases[water ? 0 : 1].density(p), 1e-12 * res.fluid.rho[i]);
    }
}

// A curved surface (a disc of radius 0.5 centred at (1, 2)): the pressure
// is that under the local top y_t(x) = 2 + sqrt(0.25 - (x - 1)^2), not
// under the highest point. The gmsh polygon of the circle is a chord
// approximation: its sagitta (segments of about dx = 0.05) is below
// 1e-3 m, hence the tolerance 1e-3 rho g.
TEST(SeedFluid, hydrostaticUnderACurvedSurface)
{
    const PhaseProperties phases = waterAndAir();
    const auto d = Dictionary::parse("geometry \"" + (dataDir / "disc.geo").string()
                                     + "\";\nregions { disc { phase water; } }\n", "system/seedDict");
    const auto res = seedFluid(d, ".", phases, g, 0.05);
    ASSERT_GT(res.fluid.size(), 250u);
    double worst = 0;
    for (std::size_t i = 0; i < res.fluid.size(); ++i)
    {
        const double x = res.fluid.x[i], y = res.fluid.y[i];
        const double top = 2.0 + std::sqrt(0.25 - (x - 1.0) * (x - 1.0));
        worst = std::max(worst, std::abs(res.fluid.p[i] - (100.0 + 9810.0 * (top - y))));
    }
    EXPECT_LT(worst, 1e-3 * 9810.0);
}

TEST(SeedFluid, errorsNameTheDictionaryAndTheChoices)
{
    const PhaseProperties phases = waterAndAir();
    const std::string surf = fatalMessage([&] { seedFluid(seedDict("water { surface oil; phase water; }"), ".", phases, g, 0.05); });
    EXPECT_NE(surf.find("system/seedDict:"), std::string::npos) << surf;
    EXPECT_NE(surf.find("'oil'"), std::string::npos) << surf;
    EXPECT_NE(surf.find("water"), std::string::npos) << surf;
    EXPECT_NE(surf.find("air"), std::string::npos) << surf;

    const std::string phase = fatalMessage([&] { seedFluid(seedDict("water { phase oil; }"), ".", phases, g, 0.05); });
    EXPECT_NE(phase.find("system/seedDict:"), std::string::npos) << phase;
    EXPECT_NE(phase.find("oil"), std::string::npos) << phase;

    const std::string overlap = fatalMessage([&] {
        seedFluid(seedDict("water { phase water; }\nmore { surface water; phase air; }"), ".", phases, g, 0.05); });
    EXPECT_NE(overlap.find("'water'"), std::string::npos) << overlap;
    EXPECT_NE(overlap.find("'more'"), std::string::npos) << overlap;
    EXPECT_NE(overlap.find("overlap"), std::string::npos) << overlap;

    const std::string key = fatalMessage([&] { seedFluid(seedDict("water { phase water; }", "hydrostatik on;"), ".", phases, g, 0.05); });
    EXPECT_NE(key.find("hydrostatic"), std::string::npos) << key;

    const std::string geo = fatalMessage([&] {
        seedFluid(Dictionary::parse("geometry \"nothere.geo\";\nregions { water { } }\n", "system/seedDict"), "/tmp",
                  phases, g, 0.05); });
    EXPECT_NE(geo.find("system/seedDict:1"), std::string::npos) << geo;
    EXPECT_NE(geo.find("nothere.geo"), std::string::npos) << geo;
}

TEST(BoundaryParticles, tankPatchAndBodyPatch)
{
    const PhaseProperties phases = waterAndAir();
    const double dx = 0.02;
    const Dictionary d = Dictionary::parse(
        "geometry \"" + (dataDir / "rectangle.geo").string() + "\";\n"
        "patches\n{\n"
        "    tank { curves (walls); type wall; fluidSide inside; }\n"
        "    floorBody { curves floor; type body; fluidSide right; layers 2; phase air; }\n"
        "}\n", "system/boundaryDict");
    const auto res = makeBoundary(d, ".", phases, dx, 1.3 * dx);
    ASSERT_EQ(res.groupNames, (std::vector<std::string>{"tank", "floorBody"}));
    ASSERT_EQ(res.patches.size(), 2u);
    EXPECT_EQ(res.patches[0].nLayers, 3);   // ceil(2 * 1.3)
    EXPECT_EQ(res.patches[0].nParticles, 636u);
    EXPECT_EQ(res.patches[1].nParticles, 100u);
    EXPECT_EQ(res.walls.size(), 736u);
    for (std::size_t i = 0; i < res.walls.size(); ++i)
    {
        const bool tank = i < 636;
        EXPECT_EQ(res.walls.group[i], tank ? 0 : 1);
        EXPECT_EQ(res.walls.kind[i], std::uint8_t(tank ? ParticleKind::wall : ParticleKind::body));
        EXPECT_EQ(res.walls.rho[i], tank ? 1000.0 : 1.0);
        EXPECT_NEAR(res.walls.m[i], res.walls.rho[i] * dx * dx, 1e-15);
        EXPECT_EQ(res.walls.p[i], 100.0);
        EXPECT_NEAR(std::hypot(res.walls.nx[i], res.walls.ny[i]), 1.0, 1e-12);
        EXPECT_EQ(res.walls.id[i], std::int64_t(i));
    }
    // the body on the floor (fluid to its right = below it) overlaps nothing of
    // the tank's layers but sits on the fluid side of the tank floor
    EXPECT_EQ(res.nCrossPatchClose, 0u);
}

TEST(BoundaryParticles, errors)
{
    const PhaseProperties phases = waterAndAir();
    auto dict = [](const std::string& patch) {
        return Dictionary::parse("geometry \"" + (dataDir / "rectangle.geo").string() + "\";\npatches\n{\n" + patch
                                 + "\n}\n", "system/boundaryDict");
    };
    const std::string open = fatalMessage([&] {
        makeBoundary(dict("bottom { curves (floor); type wall; fluidSide inside; }"), ".", phases, 0.05, 0.065); });
    EXPECT_NE(open.find("system/boundaryDict:4"), std::string::npos) << open;
    EXPECT_NE(open.find("fluidSide"), std::string::npos) << open;
    EXPECT_NE(open.find("left or right"), std::string::npos) << open;

    const std::string curve = fatalMessage([&] {
        makeBoundary(dict("tank { curves (wals); type wall; fluidSide inside; }"), ".", phases, 0.05, 0.065); });
    EXPECT_NE(curve.find("system/boundaryDict:4"), std::string::npos) << curve;
    EXPECT_NE(curve.find("'wals'"), std::string::npos) << curve;
    EXPECT_NE(curve.find("walls"), std::string::npos) << curve;

    const std::string type = fatalMessage([&] {
        makeBoundary(dict("tank { curves (walls); type moving; fluidSide inside; }"), ".", phases, 0.05, 0.065); });
    EXPECT_NE(type.find("wall"), std::string::npos) << type;
    EXPECT_NE(type.find("body"), std::string::npos) << type;

    const std::string side = fatalMessage([&] {
        makeBoundary(dict("tank { curves (walls); type wall; }"), ".", phases, 0.05, 0.065); });
    EXPECT_NE(side.find("fluidSide"), std::string::npos) << side;
}

TEST(ParticleSubsets, assembleAndOverlap)
{
    ParticleSet f, w;
    f.push(0.0, 0.0, 1.0, 1000.0, ParticleKind::fluid, 0);
    f.push(1.0, 0.0, 1.0, 1000.0, ParticleKind::fluid, 0);
    w.push(1.004, 0.0, 1.0, 1000.0, ParticleKind::wall, 0);
    w.layer[0] = 2;
    const auto all = assemble(f, w);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all.id[2], 2);
    EXPECT_EQ(all.layer[2], 2);
    EXPECT_EQ(selectFluid(all, true).size(), 2u);
    EXPECT_EQ(selectFluid(all, false).x[0], 1.004);
    EXPECT_EQ(closerThan(f, w, 0.01), std::vector<std::size_t>{1});
    EXPECT_TRUE(closerThan(f, w, 0.003).empty());
}
