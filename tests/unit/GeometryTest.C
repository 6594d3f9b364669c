// Unit tests of solver/geometry: GmshGeometry (gmsh .geo/.msh, meshio
// conversion), PolygonRegion, Polyline helpers.
#include "GmshGeometry.H"
#include "PolygonRegion.H"

#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace sph;

namespace
{

const std::filesystem::path dataDir = std::filesystem::path(SPH_TEST_DATA_DIR) / "geometry";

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

} // namespace


TEST(GmshGeometry, rectangleTankSurfacesAndCurves)
{
    const GmshGeometry g(dataDir / "rectangle.geo", 0.005);
    EXPECT_EQ(g.surfaceNames(), (std::vector<std::string>{"air", "water"}));
    EXPECT_EQ(g.curveNames(), (std::vector<std::string>{"floor", "walls"}));

    const auto& water = g.surface("water");
    ASSERT_EQ(water.size(), 1u);
    EXPECT_TRUE(water[0].closed);
    EXPECT_NEAR(std::abs(water[0].signedArea()), 0.6, 1e-12);
    const BoundingBox b = water[0].bounds();
    EXPECT_NEAR(b.min[0], 0.0, 1e-12);
    EXPECT_NEAR(b.max[0], 1.0, 1e-12);
    EXPECT_NEAR(b.max[1], 0.6, 1e-12);
    // mesh size 0.005 is honoured (points every <= 0.005 along the boundary)
    for (std::size_t s = 0; s < water[0].nSegments(); ++s)
        EXPECT_LE(norm(water[0].segmentEnd(s) - water[0].segmentStart(s)), 0.005 + 1e-12);

    // the six wall lines chain into one closed polyline of length 4
    const auto& walls = g.curve("walls");
    ASSERT_EQ(walls.size(), 1u);
    EXPECT_TRUE(walls[0].closed);
    EXPECT_NEAR(walls[0].length(), 4.0, 1e-12);
    EXPECT_NEAR(std::abs(walls[0].signedArea()), 1.0, 1e-12);

    // an open curve keeps its direction: Line(1) = {1, 2}, (0,0) -> (1,0)
    const auto& floor = g.curve("floor");
    ASSERT_EQ(floor.size(), 1u);
    EXPECT_FALSE(floor[0].closed);
    EXPECT_NEAR(floor[0].points.front()[0], 0.0, 1e-12);
    EXPECT_NEAR(floor[0].points.back()[0], 1.0, 1e-12);
}

TEST(GmshGeometry, discIsApproximatedBelowTheMeshSize)
{
    const double R = 0.5, h = 0.0025;
    const GmshGeometry g(dataDir / "disc.geo", h);
    const auto& loops = g.surface("disc");
    ASSERT_EQ(loops.size(), 1u);
    // polygon inscribed in the circle, edges <= h: area error <= pi R h^2 / (4 R) (sagitta h^2/8R times perimeter)
    const double exact = std::numbers::pi * R * R;
    EXPECT_NEAR(std::abs(loops[0].signedArea()), exact, std::numbers::pi * h * h / 2.0);
    for (const auto& p : loops[0].points) EXPECT_NEAR(std::hypot(p[0] - 1.0, p[1] - 2.0), R, 1e-9);
    const auto& rim = g.curve("rim");
    ASSERT_EQ(rim.size(), 1u);
    EXPECT_TRUE(rim[0].closed);
}

TEST(GmshGeometry, surfaceWithHoleGivesTwoLoops)
{
    const GmshGeometry g(dataDir / "ring.geo", 0.005);
    const PolygonRegion ring(g.surface("ring"));
    EXPECT_EQ(ring.loops().size(), 2u);
    const double exact = std::numbers::pi * (0.5 * 0.5 - 0.2 * 0.2);
    EXPECT_NEAR(ring.area(), exact, 1e-3 * exact);
    EXPECT_FALSE(ring.contains({0.0, 0.0}));
    EXPECT_TRUE(ring.contains({0.35, 0.0}));
    EXPECT_TRUE(ring.contains({0.0, -0.3}));
    EXPECT_FALSE(ring.contains({0.6, 0.0}));
}

TEST(GmshGeometry, unknownNameListsTheAvailableNames)
{
    const GmshGeometry g(dataDir / "rectangle.geo", 0.05);
    const std::string m = fatalMessage([&] { g.surface("oil"); });
    EXPECT_NE(m.find("rectangle.geo"), std::string::npos) << m;
    EXPECT_NE(m.find("'oil'"), std::string::npos) << m;
    EXPECT_NE(m.find("water"), std::string::npos) << m;
    EXPECT_NE(m.find("air"), std::string::npos) << m;
    EXPECT_NE(m.find("walls"), std::string::npos) << m;
    EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
    const std::string typo = fatalMessage([&] { g.curve("wals"); });
    EXPECT_NE(typo.find("did you mean 'walls'?"), std::string::npos) << typo;

    const std::string c = fatalMessage([&] { g.curve("water"); });
    EXPECT_NE(c.find("is a physical surface"), std::string::npos) << c;
}

TEST(GmshGeometry, badFilesAreFatalErrorsNamingTheFile)
{
    const std::string missing = fatalMessage([] { GmshGeometry(dataDir / "noSuchFile.geo", 0.01); });
    EXPECT_NE(missing.find("noSuchFile.geo"), std::string::npos) << missing;

    const std::string syntax = fatalMessage([] { GmshGeometry(dataDir / "bad.geo", 0.01); });
    EXPECT_NE(syntax.find("bad.geo"), std::string::npos) << syntax;
    EXPECT_NE(syntax.find("line 3"), std::string::npos) << syntax;

    const sphtest::TmpDir tmp("sphGeometryTest");
    const auto junk = tmp.path / "junk.xyz";
    std::ofstream(junk) << "this is not a mesh\n";
    const std::string conv = fatalMessage([&] { GmshGeometry(junk, 0.01); });
    EXPECT_NE(conv.find(junk.filename().string()), std::string::npos) << conv;
    EXPECT_NE(conv.find("meshio"), std::string::npos) << conv;
}

TEST(GmshGeometry, mshWithoutPhysicalGroupsExposesAll)
{
    const GmshGeometry g(dataDir / "square.msh", 0.01);
    EXPECT_EQ(g.surfaceNames(), std::vector<std::string>{"all"});
    const auto& all = g.surface("all");
    ASSERT_EQ(all.size(), 1u);
    EXPECT_NEAR(std::abs(all[0].signedArea()), 1.0, 1e-12);
    EXPECT_EQ(all[0].points.size(), 4u);   // the inner diagonal edge cancels
    ASSERT_TRUE(g.hasCurve("boundary"));
    EXPECT_NEAR(g.curve("boundary")[0].length(), 4.0, 1e-12);
}

TEST(GmshGeometry, foreignFormatThroughMeshio)
{
    const GmshGeometry g(dataDir / "rectangle2x1.vtu", 0.01);
    const PolygonRegion r(g.surface("all"));
    EXPECT_NEAR(r.area(), 2.0, 1e-12);
    EXPECT_TRUE(r.contains({1.9, 0.9}));
    EXPECT_FALSE(r.contains({2.1, 0.5}));
}

TEST(Polyline, simplifiedRemovesCollinearPointsOnly)
{
    Polyline l;
    l.closed = true;
    l.points = {{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0, 1}, {0, 1}};
    const Polyline s = simplified(l, 1e-12);
    EXPECT_EQ(s.points.size(), 4u);
    EXPECT_NEAR(s.signedArea(), 1.0, 1e-15);

    Polyline open;
    open.points = {{0, 0}, {1, 0}, {2, 0}, {2, 1}};
    EXPECT_EQ(simplified(open, 1e-12).points.size(), 3u);
}

// selfCrossing: a bow-tie's crossing point is found; a square, a 200-gon, a loop with a
// repeated vertex and a loop that only touches itself at a vertex (a hole's corner on the
// outline, chained into one loop by GmshGeometry) are not crossings.
TEST(Polyline, selfCrossingFindsBowTiesOnly)
{
    Polyline bow;
    bow.closed = true;
    bow.points = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    const auto x = selfCrossing(bow);
    ASSERT_TRUE(x.has_value());
    EXPECT_NEAR((*x)[0], 0.5, 1e-12);
    EXPECT_NEAR((*x)[1], 0.5, 1e-12);

    Polyline sq;
    sq.closed = true;
    sq.points = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}};
    EXPECT_FALSE(selfCrossing(sq).has_value());
    Polyline ring;
    ring.closed = true;
    for (int i = 0; i < 200; ++i)
    {
        const double a = 2.0 * std::numbers::pi * i / 200.0;
        ring.points.push_back({std::cos(a), std::sin(a)});
    }
    EXPECT_FALSE(selfCrossing(ring).has_value());
    // outline (0,0)-(2,0)-(2,2)-(0,2) chained with a triangle hole whose corner touches (1,0)
    Polyline touch;
    touch.closed = true;
    touch.points = {{0, 0}, {1, 0}, {1.3, 0.5}, {0.7, 0.5}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_FALSE(selfCrossing(touch).has_value());
}

TEST(SegmentIndex, closestPointMatchesBruteForce)
{
    Polyline l;
    l.closed = true;
    for (int i = 0; i < 200; ++i)
    {
        const double a = 2.0 * std::numbers::pi * i / 200.0;
        l.points.push_back({std::cos(a) * (1.0 + 0.3 * std::sin(5 * a)), std::sin(a)});
    }
    const SegmentIndex idx({l}, 0.05);
    for (int k = 0; k < 500; ++k)
    {
        const Vector2 p{-1.6 + 3.2 * ((k * 37) % 101) / 100.0, -1.5 + 3.0 * ((k * 53) % 97) / 96.0};
        double best = 1e300;
        for (std::size_t s = 0; s < l.nSegments(); ++s)
            best = std::min(best, projectOnSegment(p, l.segmentStart(s), l.segmentEnd(s)).distance);
        EXPECT_DOUBLE_EQ(idx.closest(p).distance, best);
    }
}
