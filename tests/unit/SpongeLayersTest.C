// SpongeLayers (sponge zones of system/sphSchemes): the damping rate's
// profile (0 outside and on the inner edge, `strength` on the outer edge,
// monotone and C1 in between), factor() giving the solver's velocity factor
// exp(-beta dt), and the errors a user meets (file, line and key named).
#include "Error.H"
#include "SpongeLayers.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

using namespace sph;

namespace
{

SpongeLayers parse(const std::string& text)
{
    const Dictionary d = Dictionary::parse(text, "system/sphSchemes");
    return SpongeLayers::fromDictionary(d.subDict("sponge"));
}

std::string error(const std::string& text)
{
    try { parse(text); }
    catch (const FatalError& e) { return e.what(); }
    return "no error";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

} // namespace

TEST(SpongeLayers, NoZonesIsInactive)
{
    EXPECT_FALSE(SpongeLayers().active());
    EXPECT_FALSE(parse("sponge { }").active());
    EXPECT_DOUBLE_EQ(SpongeLayers().rate(0.0, 0.0), 0.0);
}

TEST(SpongeLayers, RateProfileAcrossARightZone)
{
    // zone x in [5, 7], damping towards the right wall
    const SpongeLayers s = parse("sponge { right { box ((5 0) (7 1)); towards (1 0); strength 6; } }");
    ASSERT_TRUE(s.active());
    ASSERT_EQ(s.zones().size(), 1u);
    EXPECT_EQ(s.zones()[0].name, "right");
    EXPECT_DOUBLE_EQ(s.zones()[0].width, 2.0);
    // outside the box (before, above, below, beyond): 0
    EXPECT_DOUBLE_EQ(s.rate(4.9, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(6.0, 1.1), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(6.0, -0.1), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(7.1, 0.5), 0.0);
    // inner edge 0, outer edge `strength`, the middle strength/2 (f(1/2) = 1/2), f(1/4) = 5/32
    EXPECT_DOUBLE_EQ(s.rate(5.0, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(7.0, 0.5), 6.0);
    EXPECT_NEAR(s.rate(6.0, 0.5), 3.0, 1e-12);
    EXPECT_NEAR(s.rate(5.5, 0.5), 6.0 * 5.0 / 32.0, 1e-12);
    // independent of the position across the zone
    EXPECT_DOUBLE_EQ(s.rate(6.3, 0.0), s.rate(6.3, 1.0));
}

TEST(SpongeLayers, RateIsMonotoneAndSmooth)
{
    // left zone: damping grows towards x = 0; the outer edge is min x
    const SpongeLayers s = parse("sponge { left { min (0 0); max (0.5 4); towards (-2 0); strength 50; } }");
    EXPECT_DOUBLE_EQ(s.rate(0.5, 2.0), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(0.0, 2.0), 50.0);
    const int n = 2000;
    const double w = 0.5, dx = w / n;
    double prev = s.rate(w + dx, 2.0), prevSlope = 0.0, maxJump = 0.0;
    for (int i = 0; i <= n + 1; ++i)
    {
        // from outside the inner edge (x > 0.5) to the outer edge x = 0
        const double x = w + dx - i * dx;
        const double b = s.rate(std::max(x, 0.0), 2.0);
        EXPECT_GE(b, prev - 1e-12) << "not monotone at x " << x;
        const double slope = (b - prev) / dx;   // d beta / d(distance into the zone)
        if (i > 0) maxJump = std::max(maxJump, std::abs(slope - prevSlope));
        prev = b;
        prevSlope = slope;
    }
    // C1: the slope changes by at most beta'' dx per sample (|beta''| <= 6 strength / w^2)
    // and has no jump at the edges: its largest change is O(dx), not O(strength / w)
    EXPECT_LT(maxJump, 6.0 * 50.0 / (w * w) * dx * 1.01);
    // zero slope at both edges: one sample in, the rate is second order in dx
    EXPECT_LT(s.rate(w - dx, 2.0), 50.0 * 3.0 * (dx / w) * (dx / w) * 1.01);
    EXPECT_GT(s.rate(dx, 2.0), 50.0 * (1.0 - 3.0 * (dx / w) * (dx / w) * 1.01));
    // the profile itself
    EXPECT_DOUBLE_EQ(SpongeLayers::profile(-1.0), 0.0);
    EXPECT_DOUBLE_EQ(SpongeLayers::profile(2.0), 1.0);
    EXPECT_DOUBLE_EQ(SpongeLayers::profile(0.5), 0.5);
}

TEST(SpongeLayers, DiagonalTowardsAndOverlappingZonesAdd)
{
    // towards (1 1) over the unit box: s = (x + y) / 2, the ramp from corner (0 0) to (1 1)
    const SpongeLayers s = parse(
        "sponge { a { box ((0 0) (1 1)); towards (1 1); strength 4; }"
        "         b { box ((0.5 0) (1 1)); towards (0 1); strength 2; } }");
    EXPECT_DOUBLE_EQ(s.rate(0.0, 0.0), 0.0);
    EXPECT_NEAR(s.rate(1.0, 0.0), 4.0 * 0.5, 1e-12);    // only a: s = 1/2
    EXPECT_NEAR(s.rate(0.2, 0.8), 4.0 * 0.5, 1e-12);    // the same level line x + y = 1
    EXPECT_NEAR(s.rate(1.0, 1.0), 4.0 + 2.0, 1e-12);    // both at their outer edge: rates add
    EXPECT_NEAR(s.rate(0.75, 0.5), 4.0 * SpongeLayers::profile(0.625) + 2.0 * 0.5, 1e-12);
}

TEST(SpongeLayers, FactorIsExpMinusBetaDt)
{
    // the solver's kick loop multiplies a fluid particle's velocity by factor(x, y, dtAvg)
    // (SphSolver.C; walls are skipped there); tests/regression/spongeWave.sh runs it
    const SpongeLayers s = parse("sponge { right { box ((5 0) (7 1)); towards (1 0); strength 6; } }");
    const double dt = 1e-3;
    for (const double x : {4.0, 5.5, 6.0, 7.0})
        EXPECT_DOUBLE_EQ(s.factor(x, 0.5, dt), std::exp(-s.rate(x, 0.5) * dt)) << x;
    EXPECT_DOUBLE_EQ(s.factor(6.0, 0.5, dt), std::exp(-3.0 * dt));   // half way: s^2 (3 - 2 s) = 1/2
    EXPECT_DOUBLE_EQ(s.factor(4.0, 0.5, dt), 1.0);                   // outside: untouched
    EXPECT_DOUBLE_EQ(s.factor(6.0, 1.5, dt), 1.0);
    EXPECT_DOUBLE_EQ(s.factor(7.0, 0.5, dt), std::exp(-6e-3));      // outer edge: the full strength
    // any beta dt: the factor stays in [0, 1], a velocity never changes sign
    EXPECT_GE(s.factor(7.0, 0.5, 100.0), 0.0);
    EXPECT_LT(s.factor(7.0, 0.5, 100.0), 1e-100);
    // inactive: 1 everywhere
    EXPECT_FALSE(SpongeLayers().active());
    EXPECT_DOUBLE_EQ(SpongeLayers().factor(6.0, 0.5, 1.0), 1.0);
}

TEST(SpongeLayers, ErrorsNameFileLineAndKey)
{
    auto e = error("sponge\n{\n    left { box ((0.5 0) (0 4)); towards (-1 0); strength 50; }\n}");
    EXPECT_TRUE(contains(e, "system/sphSchemes:3")) << e;
    EXPECT_TRUE(contains(e, "sponge/left/box")) << e;
    e = error("sponge { left { min (0 1); max (0.5 1); towards (-1 0); strength 50; } }");
    EXPECT_TRUE(contains(e, "sponge/left/max")) << e;           // zero height
    e = error("sponge\n{\n  left\n  {\n    box ((0 0) (0.5 4));\n    towards (0 0);\n    strength 50;\n  }\n}");
    EXPECT_TRUE(contains(e, "system/sphSchemes:6")) << e;
    EXPECT_TRUE(contains(e, "sponge/left/towards")) << e;
    e = error("sponge\n{\n  left { box ((0 0) (0.5 4)); towards (-1 0);\n  strength -1; }\n}");
    EXPECT_TRUE(contains(e, "system/sphSchemes:4")) << e;
    EXPECT_TRUE(contains(e, "sponge/left/strength")) << e;
    e = error("sponge\n{\n  left { box ((0 0) (0.5 4)); towards (-1 0); strength 5;\n  strenght 5; }\n}");
    EXPECT_TRUE(contains(e, "system/sphSchemes:4")) << e;
    EXPECT_TRUE(contains(e, "strenght")) << e;
    EXPECT_TRUE(contains(e, "did you mean 'strength'")) << e;
    e = error("sponge { strength 5; }");                          // a key, not a zone
    EXPECT_TRUE(contains(e, "sponge/strength")) << e;
    EXPECT_TRUE(contains(e, "zone sub-dictionary")) << e;
    e = error("sponge { left { towards (-1 0); strength 5; } }");
    EXPECT_TRUE(contains(e, "sponge/left/box")) << e;             // no box at all
    e = error("sponge { left { min (0 0); towards (-1 0); strength 5; } }");
    EXPECT_TRUE(contains(e, "max")) << e;                         // half a box
    e = error("sponge { left { box ((0 0) (1 1)); min (0 0); max (1 1); towards (-1 0); strength 5; } }");
    EXPECT_TRUE(contains(e, "not both")) << e;
    e = error("sponge { left { box ((0 0) (1 1) (2 2)); towards (-1 0); strength 5; } }");
    EXPECT_TRUE(contains(e, "two corners")) << e;
    e = error("sponge { left { box ((0 0) (1 1)); strength 5; } }");
    EXPECT_TRUE(contains(e, "towards")) << e;                     // required
    e = error("sponge { left { box ((0 0) (1 1)); towards (1 0); } }");
    EXPECT_TRUE(contains(e, "strength")) << e;                    // required
}

TEST(SpongeLayers, AnnotatedDictionaryIsReadByTheReader)
{
    // the `sponge` block of etc/caseDicts/annotated/sphSchemes (the documentation
    // cannot drift from the code)
    const auto file = std::filesystem::path(SPH_SOURCE_DIR) / "etc" / "caseDicts" / "annotated" / "sphSchemes";
    const SpongeLayers s = SpongeLayers::fromDictionary(Dictionary::read(file).subDict("sponge"));
    ASSERT_EQ(s.zones().size(), 2u);
    EXPECT_TRUE(s.active());
}
