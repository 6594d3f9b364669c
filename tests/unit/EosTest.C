// Tait EOS with background pressure, eq. (6): round trip and sound speed.
#include "PhaseProperties.H"

#include <gtest/gtest.h>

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
