/*---------------------------------------------------------------------------*\
  Unit tests of time directories (solver/core/TimeDirs.H): timeName,
  listTimeDirs (only numeric directory names, sorted by value) and
  selectTimes (-time lists and ranges, -latestTime, -noZero, errors).
\*---------------------------------------------------------------------------*/
#include "TimeDirs.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

//- A temporary case directory with the given sub-directories
struct Case : sphtest::TmpDir
{
    explicit Case(std::initializer_list<std::string> dirs) : TmpDir("sphTimeTest")
    {
        for (const auto& d : dirs) fs::create_directories(path / d);
    }
};

struct Args
{
    std::vector<std::string> s;
    std::vector<char*> p;
    std::unique_ptr<ArgList> args;
    Args(std::initializer_list<std::string> a) : s(a)
    {
        s.insert(s.begin(), "testApp");
        for (auto& x : s) p.push_back(x.data());
        p.push_back(nullptr);
        args = std::make_unique<ArgList>(static_cast<int>(s.size()), p.data(), "", timeSelectionOptions());
    }
};

std::vector<std::string> names(const std::vector<TimeDir>& t)
{
    std::vector<std::string> n;
    for (const auto& d : t) n.push_back(d.name);
    return n;
}

const std::initializer_list<std::string> standardCase{
    "0", "0.1", "1e-05", "0.5", "2", "constant", "system", "0.orig", "VTK", "postProcessing", "1.5x"};

} // namespace

TEST(TimeDirs, TimeName)
{
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.1), "0.1");
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(2.5), "2.5");
    EXPECT_EQ(timeName(100.0), "100");
    EXPECT_EQ(timeName(0.30000000000000004), "0.3");
    EXPECT_EQ(timeName(1.23456789), "1.23457");
    EXPECT_EQ(timeName(1.23456789, 9), "1.23456789");
    EXPECT_EQ(timeName(1e6), "1e+06");
}

TEST(TimeDirs, ListOnlyNumericDirectoriesSorted)
{
    Case c(standardCase);
    std::ofstream(c.path / "3") << "a file, not a directory\n";
    const auto t = listTimeDirs(c.path);
    EXPECT_EQ(names(t), (std::vector<std::string>{"0", "1e-05", "0.1", "0.5", "2"}));
    ASSERT_EQ(t.size(), 5u);
    EXPECT_DOUBLE_EQ(t[1].value, 1e-5);
    EXPECT_EQ(t[4].path, c.path / "2");
}

TEST(TimeDirs, ListErrors)
{
    try
    {
        listTimeDirs("/no/such/case");
        ADD_FAILURE() << "no FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("'/no/such/case'"), std::string::npos) << e.what();
    }
    Case empty({});
    EXPECT_TRUE(listTimeDirs(empty.path).empty());
}

TEST(TimeDirs, SelectDefaultLatestAndNoZero)
{
    Case c(standardCase);
    EXPECT_EQ(names(selectTimes(c.path, *Args{}.args)), (std::vector<std::string>{"0", "1e-05", "0.1", "0.5", "2"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-latestTime"}.args)), (std::vector<std::string>{"2"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-noZero"}.args)), (std::vector<std::string>{"1e-05", "0.1", "0.5", "2"}));
    // union of -time and -latestTime
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0", "-latestTime"}.args)), (std::vector<std::string>{"0", "2"}));
}

TEST(TimeDirs, SelectTimeListsAndRanges)
{
    Case c(standardCase);
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.1,0.5:2"}.args)), (std::vector<std::string>{"0.1", "0.5", "2"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.1000000001"}.args)), (std::vector<std::string>{"0.1"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "1e-5"}.args)), (std::vector<std::string>{"1e-05"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", ":0.1"}.args)), (std::vector<std::string>{"0", "1e-05", "0.1"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.4:"}.args)), (std::vector<std::string>{"0.5", "2"}));
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.2:0.4,2"}.args)), (std::vector<std::string>{"2"}));
    // closed range: the ends are included (within the tolerance)
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.10000001:0.49999999"}.args)),
              (std::vector<std::string>{"0.1", "0.5"}));
    // 0.11 is not 0.1 (tolerance is relative 1e-6)
    testing::internal::CaptureStderr();
    EXPECT_EQ(names(selectTimes(c.path, *Args{"-time", "0.11,2"}.args)), (std::vector<std::string>{"2"}));
    EXPECT_NE(testing::internal::GetCapturedStderr().find("no time directory 0.11"), std::string::npos);
}

TEST(TimeDirs, SelectErrors)
{
    Case c(standardCase);
    testing::internal::CaptureStderr();
    try
    {
        selectTimes(c.path, *Args{"-time", "0.3"}.args);
        ADD_FAILURE() << "no FatalError";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("no time directory matches -time '0.3'"), std::string::npos) << m;
        EXPECT_NE(m.find("available times: 0 1e-05 0.1 0.5 2"), std::string::npos) << m;
    }
    testing::internal::GetCapturedStderr();
    EXPECT_THROW(selectTimes(c.path, *Args{"-time", "abc"}.args), UsageError);
    EXPECT_THROW(selectTimes(c.path, *Args{"-time", "1:2:3"}.args), UsageError);

    Case empty({"constant"});
    EXPECT_THROW(selectTimes(empty.path, *Args{"-latestTime"}.args), FatalError);
    EXPECT_TRUE(selectTimes(empty.path, *Args{}.args).empty());
}
