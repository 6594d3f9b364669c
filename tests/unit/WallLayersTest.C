// Unit tests of WallLayerGenerator (solver/geometry): counts, normals,
// foot points and the side of the solid for tanks, bodies and open walls.
#include "GmshGeometry.H"
#include "PolygonRegion.H"
#include "WallLayerGenerator.H"

#include "Error.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace sph;

namespace
{

const std::filesystem::path dataDir = std::filesystem::path(SPH_TEST_DATA_DIR) / "geometry";

Polyline rectangle(double x0, double y0, double w, double h, bool clockwise = false)
{
    Polyline l;
    l.closed = true;
    l.points = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
    if (clockwise) std::reverse(l.points.begin(), l.points.end());
    return l;
}

double minPairDistance(const std::vector<WallParticle>& w)
{
    double d = 1e300;
    for (std::size_t i = 0; i < w.size(); ++i)
        for (std::size_t j = i + 1; j < w.size(); ++j) d = std::min(d, norm(w[i].position - w[j].position));
    return d;
}

bool onLattice(double v, double o, double dx)
{
    const double i = (v - o) / dx - 0.5;
    return std::abs(i - std::round(i)) < 1e-9;
}

//- Checks every generator result must pass: unit normals, normal = direction
//  to the foot point, foot point on the curves, no two particles closer than dx/2
void checkCommon(const std::vector<WallParticle>& w, const std::vector<Polyline>& curves, double dx, int nLayers)
{
    const SegmentIndex idx(curves, dx);
    for (const auto& p : w)
    {
        EXPECT_NEAR(norm(p.normal), 1.0, 1e-12);
        const double dist = norm(p.foot - p.position);
        EXPECT_NEAR(p.position[0] + dist * p.normal[0], p.foot[0], 1e-12);
        EXPECT_NEAR(p.position[1] + dist * p.normal[1], p.foot[1], 1e-12);
        EXPECT_LT(idx.closest(p.foot).distance, 1e-12);                       // foot on the curve
        EXPECT_NEAR(idx.closest(p.position).distance, dist, 1e-12);           // and the closest point
        EXPECT_GE(p.layer, 0);
        EXPECT_LT(p.layer, nLayers);
        EXPECT_GE(dist, (p.layer + 0.5) * dx - 0.25 * dx - 1e-12);
    }
    EXPECT_GE(minPairDistance(w), 0.5 * dx - 1e-12);
}

} // namespace


TEST(WallLayers, rectangularTankIsTheLatticeContinued)
{
    const double dx = 0.02;
    const int n = 3;
    const GmshGeometry g(dataDir / "rectangle.geo", dx / 4);
    const auto& walls = g.curve("walls");
    const auto w = WallLayerGenerator(dx, n).generate(walls, FluidSide::inside);

    // 4 walls of 50 dx, n layers, plus 4 complete n x n corner blocks
    EXPECT_EQ(w.size(), std::size_t(n * (2 * 50 + 2 * 50) + 4 * n * n));
    std::vector<int> perLayer(n, 0);
    for (const auto& p : w) perLayer[p.layer]++;
    for (int k = 0; k < n; ++k) EXPECT_EQ(perLayer[k], 4 * 50 + 4 * (2 * k + 1)) << "layer " << k;

    checkCommon(w, walls, dx, n);
    const PolygonRegion tank(walls);
    for (const auto& p : w)
    {
        EXPECT_FALSE(tank.contains(p.position));
        EXPECT_TRUE(onLattice(p.position[0], 0.0, dx));
        EXPECT_TRUE(onLattice(p.position[1], 0.0, dx));
        // outside the tank by at most n dx in x and in y
        EXPECT_GT(p.position[0], -n * dx);
        EXPECT_LT(p.position[0], 1.0 + n * dx);
        EXPECT_GT(p.position[1], -n * dx);
        EXPECT_LT(p.position[1], 1.0 + n * dx);
        // the normal points into the tank
        const Vector2 c{0.5, 0.5};
        EXPECT_GT(dot(p.normal, c - p.position), 0.0);
        const Vector2 inside = p.foot + (0.01 * dx) * p.normal;
        EXPECT_TRUE(tank.contains(inside));
    }
    // a wall particle level with the fluid: layer 0 below the bottom, normal (0, 1)
    bool found = false;
    for (const auto& p : w)
        if (std::abs(p.position[0] - 0.51) < 1e-9 && std::abs(p.position[1] + 0.01) < 1e-9)
        {
            found = true;
            EXPECT_EQ(p.layer, 0);
            EXPECT_NEAR(p.normal[1], 1.0, 1e-12);
            EXPECT_NEAR(p.foot[1], 0.0, 1e-12);
        }
    EXPECT_TRUE(found);
}

TEST(WallLayers, orientationOfTheClosedCurveDoesNotMatter)
{
    const double dx = 0.05;
    const auto ccw = WallLayerGenerator(dx, 2).generate({rectangle(0, 0, 1, 0.5)}, FluidSide::inside);
    const auto cw = WallLayerGenerator(dx, 2).generate({rectangle(0, 0, 1, 0.5, true)}, FluidSide::inside);
    EXPECT_EQ(ccw.size(), std::size_t(2 * (2 * 20 + 2 * 10) + 4 * 4));
    EXPECT_EQ(cw.size(), ccw.size());
}

TEST(WallLayers, squareBodyLayersInside)
{
    const double dx = 0.02;
    const int n = 3;
    const Polyline sq = rectangle(0.3, 0.3, 0.4, 0.4);
    const auto w = WallLayerGenerator(dx, n).generate({sq}, FluidSide::outside);
    // layer k: the ring of the (20 - 2k) x (20 - 2k) lattice block
    std::vector<int> perLayer(n, 0);
    for (const auto& p : w) perLayer[p.layer]++;
    for (int k = 0; k < n; ++k) EXPECT_EQ(perLayer[k], 4 * (20 - 2 * k) - 4) << "layer " << k;
    checkCommon(w, {sq}, dx, n);
    const PolygonRegion body({sq});
    for (const auto& p : w)
    {
        EXPECT_TRUE(body.contains(p.position));
        EXPECT_TRUE(onLattice(p.position[0], 0.3, dx));
        EXPECT_TRUE(onLattice(p.position[1], 0.3, dx));
        EXPECT_FALSE(body.contains(p.foot + (0.01 * dx) * p.normal));
    }
}

TEST(WallLayers, wedgeBodyParticlesInsideNormalsOut)
{
    const double dx = 0.01;
    const int n = 3;
    const GmshGeometry g(dataDir / "wedge.geo", dx / 4);
    const auto& hull = g.curve("hull");
    const auto w = WallLayerGenerator(dx, n).generate(hull, FluidSide::outside);
    checkCommon(w, hull, dx, n);
    const PolygonRegion wedge(hull);
    for (const auto& p : w)
    {
        EXPECT_TRUE(wedge.contains(p.position));
        EXPECT_FALSE(wedge.contains(p.foot + (0.01 * dx) * p.normal));
    }
    // layer 0 follows the whole hull: about one particle per dx of perimeter
    // (fewer at the three concave corners, where the offsets overlap)
    const double perimeter = hull[0].length();
    int layer0 = 0;
    for (const auto& p : w) layer0 += p.layer == 0;
    EXPECT_GT(layer0, 0.9 * perimeter / dx);
    EXPECT_LE(layer0, 1.01 * perimeter / dx);
}

TEST(WallLayers, sharpWedgeBodyStaysInside)
{
    // a 20 degree tip and a 10 degree corner: offsets of one side run out of
    // the body across the other side there, only the solid-side test removes them
    const double dx = 0.01;
    const int n = 4;
    for (const Polyline& tri : {Polyline{{{0, 0}, {0.4, 0}, {0.2, -1.1}}, true},
                                Polyline{{{0, 0}, {1.0, 0}, {1.0, 0.18}}, true}})
    {
        const auto w = WallLayerGenerator(dx, n).generate({tri}, FluidSide::outside);
        checkCommon(w, {tri}, dx, n);
        const PolygonRegion wedge({tri});
        for (const auto& p : w)
        {
            EXPECT_TRUE(wedge.contains(p.position)) << p.position[0] << " " << p.position[1];
            EXPECT_FALSE(wedge.contains(p.foot + (0.01 * dx) * p.normal));
        }
        EXPECT_GT(w.size(), std::size_t(0.8 * tri.length() / dx));
    }
}

TEST(WallLayers, openCurveFluidSideLeftOrRight)
{
    const double dx = 0.02;
    const GmshGeometry g(dataDir / "rectangle.geo", dx / 4);
    const auto& floor = g.curve("floor");   // (0,0) -> (1,0)
    const auto below = WallLayerGenerator(dx, 3).generate(floor, FluidSide::left);
    EXPECT_EQ(below.size(), 150u);   // no end caps on an open curve
    for (const auto& p : below)
    {
        EXPECT_LT(p.position[1], 0.0);
        EXPECT_NEAR(p.normal[1], 1.0, 1e-12);
    }
    const auto above = WallLayerGenerator(dx, 3).generate(floor, FluidSide::right);
    EXPECT_EQ(above.size(), 150u);
    for (const auto& p : above) EXPECT_GT(p.position[1], 0.0);
}

TEST(WallLayers, circularTankAndCylinder)
{
    const double dx = 0.01, R = 0.5;
    const int n = 3;
    const GmshGeometry g(dataDir / "disc.geo", dx / 4);
    const auto& rim = g.curve("rim");
    const Vector2 c{1.0, 2.0};

    const auto tank = WallLayerGenerator(dx, n).generate(rim, FluidSide::inside);
    checkCommon(tank, rim, dx, n);
    std::vector<int> perLayer(n, 0);
    for (const auto& p : tank)
    {
        perLayer[p.layer]++;
        const double d = (p.layer + 0.5) * dx;
        EXPECT_NEAR(norm(p.position - c), R + d, 1e-3 * dx);   // polygon sagitta (dx/4)^2/(8R) << dx
        EXPECT_GT(dot(p.normal, c - p.position), 0.999 * norm(c - p.position));   // radial, inwards
    }
    for (int k = 0; k < n; ++k)
        EXPECT_NEAR(perLayer[k], 2.0 * std::numbers::pi * (R + (k + 0.5) * dx) / dx, 1.0) << "layer " << k;

    const auto cylinder = WallLayerGenerator(dx, n).generate(rim, FluidSide::outside);
    checkCommon(cylinder, rim, dx, n);
    for (const auto& p : cylinder)
    {
        EXPECT_NEAR(norm(p.position - c), R - (p.layer + 0.5) * dx, 1e-3 * dx);
        EXPECT_LT(dot(p.normal, c - p.position), 0.0);   // outwards, into the fluid
    }
}

TEST(WallLayers, triangularTankHasNoGapsAtItsCorners)
{
    // fluid inside a triangle: the three corners are convex seen from the
    // solid and get arc points; every point of the solid band must be within
    // 0.75 dx of a particle (a square lattice has 0.707 dx)
    const double dx = 0.02;
    const int n = 3;
    Polyline tri;
    tri.closed = true;
    tri.points = {{0, 0}, {1, 0}, {0.3, 0.7}};
    const auto w = WallLayerGenerator(dx, n).generate({tri}, FluidSide::inside);
    checkCommon(w, {tri}, dx, n);
    const PolygonRegion inside({tri});
    const SegmentIndex idx({tri}, dx);
    int tested = 0;
    for (double x = -0.1; x <= 1.1; x += 0.0037)
        for (double y = -0.1; y <= 0.8; y += 0.0041)
        {
            const Vector2 q{x, y};
            const double d = idx.closest(q).distance;
            if (inside.contains(q) || d < 0.5 * dx || d > (n - 0.5) * dx) continue;
            double best = 1e300;
            for (const auto& p : w) best = std::min(best, norm(p.position - q));
            EXPECT_LT(best, 0.75 * dx) << "gap at (" << x << " " << y << ")";
            ++tested;
        }
    EXPECT_GT(tested, 1000);
}

TEST(WallLayers, insideOutsideNeedClosedCurves)
{
    Polyline open;
    open.points = {{0, 0}, {1, 0}};
    EXPECT_THROW(WallLayerGenerator(0.1, 2).generate({open}, FluidSide::inside), FatalError);
    EXPECT_THROW(WallLayerGenerator(0.1, 0), FatalError);
}
