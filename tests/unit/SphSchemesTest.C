// system/sphSchemes: defaults, every model choice, and the errors a user
// meets (unknown key with the file line, wrong type name, out-of-range value).
#include "Error.H"
#include "SphSchemes.H"

#include <gtest/gtest.h>

using namespace sph;

namespace
{

SphSchemes parse(const std::string& text)
{
    return SphSchemes::fromDictionary(Dictionary::parse(text, "system/sphSchemes"));
}

std::string error(const std::string& text)
{
    try { parse(text); }
    catch (const FatalError& e) { return e.what(); }
    return "no error";
}

} // namespace

TEST(SphSchemes, DefaultsAreThePapers)
{
    const SphSchemes s = parse("particleSpacing 0.01;");
    EXPECT_DOUBLE_EQ(s.h, 0.013);
    EXPECT_EQ(s.kernel, KernelType::cubicSpline);
    EXPECT_EQ(s.boundary, BoundaryType::pressureInterpolation);
    EXPECT_EQ(s.reinit, ReinitType::MLS);
    EXPECT_EQ(s.reinitInterval, 20);
    EXPECT_DOUBLE_EQ(s.projectionDistance, 3.0);
    EXPECT_FALSE(s.densityDiffusion);
    EXPECT_DOUBLE_EQ(s.support(), 0.026);
}

TEST(SphSchemes, EveryChoice)
{
    const SphSchemes s = parse(
        "particleSpacing 0.02; hByDx 1.5; kernel WendlandC2;"
        "artificialViscosity { alpha 0.1; switch off; }"
        "XSPH { epsilon 0.5; }"
        "densityReinitialisation { type none; }"
        "densityDiffusion { type MolteniColagrossi2009; delta 0.2; hydrostaticCorrection off; }"
        "boundary { type dynamic; projectionDistance 2; minWallDistance 0; }"
        "domain { min (-1 -1); max (4 2); }");
    EXPECT_EQ(s.kernel, KernelType::WendlandC2);
    EXPECT_FALSE(s.viscositySwitch);
    EXPECT_EQ(s.reinit, ReinitType::none);
    EXPECT_TRUE(s.densityDiffusion);
    EXPECT_DOUBLE_EQ(s.diffusionDelta, 0.2);
    EXPECT_FALSE(s.diffusionHydrostatic);
    // switching the boundary type keeps the other type's coefficients valid
    EXPECT_EQ(s.boundary, BoundaryType::dynamic);
    EXPECT_DOUBLE_EQ(s.minWallDistance, 0.0);
    EXPECT_TRUE(s.hasDomain);
}

TEST(SphSchemes, ErrorsNameFileLineAndKey)
{
    auto e = error("particleSpacing 0.01;\nkernal cubicSpline;");
    EXPECT_NE(e.find("system/sphSchemes:2"), std::string::npos) << e;
    EXPECT_NE(e.find("kernel"), std::string::npos) << e;                  // did you mean
    e = error("particleSpacing 0.01; kernel gaussian;");
    EXPECT_NE(e.find("WendlandC2"), std::string::npos) << e;              // lists the valid kernels
    e = error("particleSpacing 0.01; boundary { type mirror; }");
    EXPECT_NE(e.find("pressureInterpolation"), std::string::npos) << e;
    e = error("particleSpacing 0.01; XSPH { epsilon 2; }");
    EXPECT_NE(e.find("epsilon"), std::string::npos) << e;
    e = error("hByDx 1.3;");
    EXPECT_NE(e.find("particleSpacing"), std::string::npos) << e;
    e = error("particleSpacing 0.01; domain { min (1 1); max (0 2); }");
    EXPECT_NE(e.find("max"), std::string::npos) << e;
    e = error("particleSpacing 0.01; densityDiffusion { type none; deltaa 0.1; }");
    EXPECT_NE(e.find("deltaa"), std::string::npos) << e;
}
