// Tait EOS with background pressure, eq. (6): round trip and sound speed.
#include "PhaseProperties.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

TEST(Eos, RoundTripWaterAndAir)
{
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air); backgroundPressure 1000;"
        "water { rho0 1000; gamma 7; B 2.8e6; } air { rho0 1; gamma 1.4; c0 340; }", "phaseProperties"));
    ASSERT_EQ(pp.size(), 2u);
    EXPECT_DOUBLE_EQ(pp[1].B, 1.0 * 340 * 340 / 1.4);
    for (const auto& ph : pp.phases())
    {
        EXPECT_DOUBLE_EQ(ph.pressure(ph.rho0), 1000.0);  // chi at rest density
        for (double p : {-500.0, 0.0, 1000.0, 5886.0, 1e5})
            EXPECT_NEAR(ph.pressure(ph.density(p)), p, 1e-9 * std::max(1.0, std::abs(p)) + 1e-7);
        // c^2 = dP/drho (central difference)
        const double r = 1.01 * ph.rho0, e = 1e-6 * ph.rho0;
        const double dpdr = (ph.pressure(r + e) - ph.pressure(r - e)) / (2 * e);
        EXPECT_NEAR(ph.soundSpeed(r), std::sqrt(dpdr), 1e-6 * std::sqrt(dpdr));
    }
}

TEST(Eos, BadPhaseDictionariesNameTheKey)
{
    auto msg = [](const std::string& text) {
        try { PhaseProperties::fromDictionary(Dictionary::parse(text, "constant/phaseProperties")); }
        catch (const FatalError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_NE(msg("phases (water); water { rho0 1000; }").find("c0"), std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; B 1; c0 2; }").find("exactly one"), std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; c0 20; gama 7; }").find("gamma"), std::string::npos);
    EXPECT_NE(msg("phases (water);").find("water"), std::string::npos);
}

// soundSpeed { type fromDepth; } / { type fromSpeed; } (issue 14): c0 from the scene
TEST(Eos, SoundSpeedFromTheScene)
{
    auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water air); backgroundPressure 0;"
        "water { rho0 1000; gamma 7; soundSpeed { type fromDepth; } }"
        "air { rho0 1.2; gamma 1.4; soundSpeed { type fromSpeed; speed 6.15; } }", "phaseProperties"));
    // fromSpeed: known at once, c0 = speed / Mach 0.1
    EXPECT_DOUBLE_EQ(pp[1].c0, 61.5);
    EXPECT_DOUBLE_EQ(pp[1].B, 1.2 * 61.5 * 61.5 / 1.4);
    // fromDepth: unknown (NaN) until the depth is
    EXPECT_FALSE(pp.resolved());
    EXPECT_TRUE(std::isnan(pp[0].c0));
    pp.resolveSoundSpeeds(0.6, {0.0, -9.81}, "test");
    EXPECT_TRUE(pp.resolved());
    EXPECT_NEAR(pp[0].c0, 20.0 * std::sqrt(9.81 * 0.6), 1e-12);   // 48.52 m/s (DualSPHysics's 20 sqrt(g h))
    EXPECT_DOUBLE_EQ(pp[0].B, 1000.0 * pp[0].c0 * pp[0].c0 / 7.0);
    EXPECT_NE(pp.describeSoundSpeeds().find("H = 0.6 m (the seeded depth)"), std::string::npos);

    // a given depth and coefficient win over the seeded depth
    auto given = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); water { rho0 1000; soundSpeed { type fromDepth; coefficient 10; depth 2; } }", "p"));
    given.resolveSoundSpeeds(0.0, {0.0, -9.81}, "test");   // no seeded depth needed
    EXPECT_NEAR(given[0].c0, 10.0 * std::sqrt(9.81 * 2.0), 1e-12);
}

TEST(Eos, SoundSpeedErrorsNameFileLineAndKey)
{
    const std::string file = "constant/phaseProperties";
    auto msg = [&](const std::string& text, double depth = 0.6, Vector2 g = {0.0, -9.81}) {
        try
        {
            auto pp = PhaseProperties::fromDictionary(Dictionary::parse(text, file));
            pp.resolveSoundSpeeds(depth, g, "state file 0/particles.h5");
        }
        catch (const FatalError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    const std::string depthCase = "phases (water);\nwater\n{\n rho0 1000;\n soundSpeed { type fromDepth; }\n}\n";
    const std::string noDepth = msg(depthCase, 0.0);
    EXPECT_NE(noDepth.find(file + ":5: "), std::string::npos) << noDepth;
    EXPECT_NE(noDepth.find("water/soundSpeed/type"), std::string::npos) << noDepth;
    EXPECT_NE(noDepth.find("state file 0/particles.h5 records none"), std::string::npos) << noDepth;
    EXPECT_NE(noDepth.find("give 'depth'"), std::string::npos) << noDepth;
    EXPECT_NE(msg(depthCase, 0.6, {0.0, 0.0}).find("gravity"), std::string::npos);
    EXPECT_EQ(msg(depthCase), "no error");
    EXPECT_NE(msg("phases (water); water { rho0 1000; B 1; soundSpeed { type fromDepth; } }").find("exactly one"),
              std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; soundSpeed { type fromDeph; } }").find("fromDepth"),
              std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; soundSpeed { type fromSpeed; } }").find("speed"),
              std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; soundSpeed { type fromSpeed; speed 5; mach 0.9; } }")
                  .find("mach"), std::string::npos);
    EXPECT_NE(msg("phases (water); water { rho0 1000; soundSpeed { type fromDepth; speed 5; } }").find("speed"),
              std::string::npos);
}
