/*---------------------------------------------------------------------------*\
  Unit tests of system/controlDict (solver/core/ControlDict.H): the write
  times (startTime + k writeInterval, also after a restart off the grid,
  and the extra writeTimes), their errors (file, line and key named), and
  the start time the pre-processing utilities write their state at.
\*---------------------------------------------------------------------------*/
#include "ControlDict.H"
#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

const std::string base = "endTime 1; deltaT 1e-4; writeInterval 0.1; ";

ControlDict parse(const std::string& text)
{
    return ControlDict::fromDictionary(Dictionary::parse(text, "system/controlDict"));
}

std::string errorOf(const std::string& text)
{
    try
    {
        parse(text);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(ControlDict, WriteTimesOnTheIntervalGrid)
{
    const ControlDict c = parse(base + "startTime 0.2;");
    EXPECT_NEAR(c.nextWriteTime(0.2), 0.3, 1e-12);
    EXPECT_NEAR(c.nextWriteTime(0.3), 0.4, 1e-12);          // at a write time: the next one
    EXPECT_NEAR(c.nextWriteTime(0.3 - 1e-12), 0.4, 1e-12);  // within rounding of it: the same
    EXPECT_NEAR(c.nextWriteTime(0.3501), 0.4, 1e-12);       // a restart off the grid
}

TEST(ControlDict, ExtraWriteTimesComeFirstWhenEarlier)
{
    const ControlDict c = parse(base + "writeTimes (0.235 0.267 0.3);");
    ASSERT_EQ(c.writeTimes.size(), 3u);
    EXPECT_NEAR(c.nextWriteTime(0.0), 0.1, 1e-12);
    EXPECT_NEAR(c.nextWriteTime(0.2), 0.235, 1e-12);
    EXPECT_NEAR(c.nextWriteTime(0.235), 0.267, 1e-12);
    EXPECT_NEAR(c.nextWriteTime(0.267), 0.3, 1e-12);        // on the grid as well: once
    EXPECT_NEAR(c.nextWriteTime(0.3), 0.4, 1e-12);
    EXPECT_NEAR(c.nextWriteTime(0.95), 1.0, 1e-12);
}

TEST(ControlDict, WriteTimesErrorsNameTheKey)
{
    for (const auto& [text, expect] : std::vector<std::pair<std::string, std::string>>{
             {base + "writeTimes (0.3 0.2);", "ascending"},
             {base + "writeTimes (0.3 0.3);", "ascending"},
             {base + "writeTimes (-1);", ">= 0"},
             {"endTime 1; deltaT 1e-4; writeControl timeStep; writeInterval 10; writeTimes (0.5);", "timeStep"},
             {base + "writeTimes 0.5;", "writeTimes"}})
    {
        const std::string e = errorOf(text);
        EXPECT_NE(e.find("writeTimes"), std::string::npos) << text << " -> " << e;
        EXPECT_NE(e.find(expect), std::string::npos) << text << " -> " << e;
        EXPECT_NE(e.find("system/controlDict"), std::string::npos) << e;
    }
}

TEST(ControlDict, ReadStartTimeForThePreProcessingUtilities)
{
    const sphtest::TmpDir tmp("sphControlDictTest");
    const fs::path& dir = tmp.path;
    EXPECT_EQ(ControlDict::readStartTime(dir), 0.0);        // no system/controlDict
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << "application twoPhaseSph;\n";
    EXPECT_EQ(ControlDict::readStartTime(dir), 0.0);        // no startTime
    std::ofstream(dir / "system" / "controlDict") << "startTime 0.195;\n";   // nothing else needed
    EXPECT_DOUBLE_EQ(ControlDict::readStartTime(dir), 0.195);
    std::ofstream(dir / "system" / "controlDict") << "startTime -1;\n";
    EXPECT_THROW(ControlDict::readStartTime(dir), FatalError);
}
