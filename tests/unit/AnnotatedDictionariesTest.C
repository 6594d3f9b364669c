// Every annotated dictionary in etc/caseDicts/annotated/ is read by the code
// that reads the real one, so the documentation cannot drift from the code
// (an unknown key in the annotated file is an error there too). The functions
// dictionary has its own test (FunctionObjectTest), seedDict and boundaryDict
// are checked by their utilities' cli tests.
#include "ControlDict.H"
#include "PhaseProperties.H"
#include "PrescribedMotion.H"
#include "RigidBodies.H"
#include "SphModels.H"
#include "SphSchemes.H"

#include <gtest/gtest.h>

using namespace sph;

namespace
{
const std::filesystem::path annotated = std::filesystem::path(SPH_SOURCE_DIR) / "etc" / "caseDicts" / "annotated";
}

TEST(AnnotatedDictionaries, ReadByTheirReaders)
{
    const SphSchemes s = SphSchemes::fromDictionary(Dictionary::read(annotated / "sphSchemes"));
    EXPECT_TRUE(s.hasDomain);
    const SphModels models = SphModels::read(s.dict);   // every model's own reader
    EXPECT_TRUE(models.diffusion);
    EXPECT_EQ(models.boundary->name(), "pressureInterpolation");
    EXPECT_TRUE(models.sponge.active());
    const PhaseProperties pp = PhaseProperties::fromDictionary(Dictionary::read(annotated / "phaseProperties"));
    EXPECT_EQ(pp.size(), 2u);
    const Dictionary g = Dictionary::read(annotated / "g");
    g.checkKeys({"value", "dimensions"});
    EXPECT_DOUBLE_EQ(g.get<Vector2>("value")[1], -9.81);
    const ControlDict c = ControlDict::fromDictionary(Dictionary::read(annotated / "controlDict"));
    EXPECT_TRUE(c.adjustTimeStep);
    const Dictionary mp = Dictionary::read(annotated / "motionProperties");
    const PrescribedMotion m = PrescribedMotion::fromDictionary(mp, {"tank", "wedge"});
    EXPECT_TRUE(m.active());
    const RigidBodies b = RigidBodies::fromDictionary(mp, {"tank", "wedge"});
    ASSERT_EQ(b.size(), 1u);
    EXPECT_TRUE(b.body(0).freeY);
    EXPECT_FALSE(b.body(0).freeX);
}
