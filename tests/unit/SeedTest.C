// Unit tests of the lattice seeding (solver/geometry/LatticeSeeder).
#include "GmshGeometry.H"
#include "LatticeSeeder.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace sph;

namespace
{

const std::filesystem::path dataDir = std::filesystem::path(SPH_TEST_DATA_DIR) / "geometry";

Polyline rectangle(double x0, double y0, double w, double h)
{
    Polyline l;
    l.closed = true;
    l.points = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
    return l;
}

//- is v = o + (i + 1/2) dx for an integer i (to round-off)?
bool onLattice(double v, double o, double dx)
{
    const double i = (v - o) / dx - 0.5;
    return std::abs(i - std::round(i)) < 1e-9;
}

} // namespace


TEST(LatticeSeeder, rectangleCountIsExactAndHalfASpacingFromTheWalls)
{
    const double dx = 0.05;
    const PolygonRegion r({rectangle(-0.1, 0.2, 0.3, 0.2)});
    const auto pts = seedLattice(r, dx);
    ASSERT_EQ(pts.size(), 6u * 4u);
    for (const auto& p : pts)
    {
        EXPECT_TRUE(onLattice(p[0], -0.1, dx));
        EXPECT_TRUE(onLattice(p[1], 0.2, dx));
        EXPECT_GE(p[0], -0.1 + 0.5 * dx - 1e-12);
        EXPECT_LE(p[0], 0.2 - 0.5 * dx + 1e-12);
        EXPECT_GE(p[1], 0.2 + 0.5 * dx - 1e-12);
        EXPECT_LE(p[1], 0.4 - 0.5 * dx + 1e-12);
    }
}

TEST(LatticeSeeder, gmshWaterColumnCountIsExact)
{
    const double dx = 0.02;
    const GmshGeometry g(dataDir / "rectangle.geo", dx / 4);
    const auto water = seedLattice(PolygonRegion(g.surface("water")), dx);
    EXPECT_EQ(water.size(), 50u * 30u);
    const auto air = seedLattice(PolygonRegion(g.surface("air")), dx);
    EXPECT_EQ(air.size(), 50u * 20u);
    // both regions align with the tank's corner, so they continue one lattice
    for (const auto& p : air) EXPECT_TRUE(onLattice(p[1], 0.0, dx));
}

TEST(LatticeSeeder, nonMultipleWidthKeepsOnlyInsideNodes)
{
    const PolygonRegion r({rectangle(0, 0, 0.105, 0.02)});
    EXPECT_EQ(seedLattice(r, 0.02).size(), 5u);   // x = 0.01 ... 0.09; 0.11 is outside
}

TEST(LatticeSeeder, discCountWithinOnePercentOfArea)
{
    const double R = 0.5, dx = 0.01;
    const GmshGeometry g(dataDir / "disc.geo", dx / 4);
    const auto pts = seedLattice(PolygonRegion(g.surface("disc")), dx);
    const double expected = std::numbers::pi * R * R / (dx * dx);
    EXPECT_NEAR(double(pts.size()), expected, 0.01 * expected);
    for (const auto& p : pts) EXPECT_LT(std::hypot(p[0] - 1.0, p[1] - 2.0), R);
}

TEST(LatticeSeeder, holesStayEmpty)
{
    const double dx = 0.01;
    const GmshGeometry g(dataDir / "ring.geo", dx / 4);
    const PolygonRegion ring(g.surface("ring"));
    const auto pts = seedLattice(ring, dx);
    const double expected = ring.area() / (dx * dx);
    EXPECT_NEAR(double(pts.size()), expected, 0.01 * expected);
    for (const auto& p : pts)
    {
        const double r = std::hypot(p[0], p[1]);
        EXPECT_GT(r, 0.2);
        EXPECT_LT(r, 0.5);
    }
}

TEST(LatticeSeeder, latticeOriginOverridesTheAlignment)
{
    const double dx = 0.02;
    const PolygonRegion r({rectangle(0, 0, 1, 1)});
    const Vector2 o{0.013, -0.004};
    const auto pts = seedLattice(r, dx, o);
    ASSERT_FALSE(pts.empty());
    for (const auto& p : pts)
    {
        EXPECT_TRUE(onLattice(p[0], o[0], dx));
        EXPECT_TRUE(onLattice(p[1], o[1], dx));
        EXPECT_TRUE(r.contains(p));
    }
    // x nodes 0.003 + 0.02 i in (0, 1): i = 0..49 -> 50; y nodes 0.006 + 0.02 j: j = 0..49 -> 50
    EXPECT_EQ(pts.size(), 2500u);
}
