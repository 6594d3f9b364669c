/*---------------------------------------------------------------------------*\
  Unit tests of sph::ArgList and sph::runApplication (solver/core/ArgList.H):
  option parsing, standard options, usage errors (exit 2), fatal errors
  (exit 1), -help (exit 0, usage on stdout).
\*---------------------------------------------------------------------------*/
#include "ArgList.H"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

//- argv that outlives the call
struct Argv
{
    std::vector<std::string> args;
    std::vector<char*> ptrs;
    Argv(std::initializer_list<std::string> a) : args(a)
    {
        for (auto& s : args) ptrs.push_back(s.data());
        ptrs.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(args.size()); }
    char** argv() { return ptrs.data(); }
};

const std::vector<OptionSpec> opts{
    {"entry", "name", "Entry to select"},
    {"latestTime", "", "Only the latest time"},
    {"scale", "factor", "Scale factor"},
    {"n", "count", "How many"}};

const std::string usage = "  Application\n      testApp\n\n  Usage\n      testApp [OPTIONS] <file>\n";

template<class E, class F> std::string errorMessage(F&& f)
{
    try { f(); }
    catch (const E& e) { return e.what(); }
    ADD_FAILURE() << "expected exception not thrown";
    return "";
}

} // namespace

TEST(ArgList, OptionsFlagsPositional)
{
    Argv a{"/usr/bin/testApp", "-entry", "boundary/type", "file.dict", "-latestTime"};
    ArgList args(a.argc(), a.argv(), usage, opts, 1);
    EXPECT_EQ(args.executable(), "testApp");
    EXPECT_TRUE(args.found("entry"));
    EXPECT_EQ(args.get("entry"), "boundary/type");
    EXPECT_TRUE(args.found("latestTime"));
    EXPECT_FALSE(args.found("scale"));
    EXPECT_FALSE(args.found("undeclared"));
    EXPECT_EQ(args.positional(), (std::vector<std::string>{"file.dict"}));
    EXPECT_EQ(args.caseDir(), fs::path("."));
    EXPECT_EQ(args.commandLine(), "testApp -entry boundary/type file.dict -latestTime");
}

TEST(ArgList, TypedGetters)
{
    Argv a{"testApp", "-scale", "2.5e-1", "-n", "-7", "-entry", "a b"};
    ArgList args(a.argc(), a.argv(), usage, opts);
    EXPECT_DOUBLE_EQ(args.getOrDefault<double>("scale", 1.0), 0.25);
    EXPECT_EQ(args.getOrDefault<int>("n", 0), -7);
    EXPECT_EQ(args.getOrDefault<std::int64_t>("n", 0), -7);
    EXPECT_EQ(args.getOrDefault<std::string>("entry", ""), "a b");
    EXPECT_EQ(args.getOrDefault("latestTime", "dflt"), "dflt");
    EXPECT_DOUBLE_EQ(args.getOrDefault<double>("latestTime", 3.0), 3.0);
    EXPECT_EQ(args.commandLine(), "testApp -scale 2.5e-1 -n -7 -entry 'a b'");

    Argv b{"testApp", "-scale", "abc", "-n", "2.5"};
    ArgList bad(b.argc(), b.argv(), usage, opts);
    EXPECT_NE(errorMessage<UsageError>([&] { bad.getOrDefault<double>("scale", 1.0); })
                  .find("option '-scale': expected a number, found 'abc'"), std::string::npos);
    EXPECT_NE(errorMessage<UsageError>([&] { bad.getOrDefault<int>("n", 1); })
                  .find("option '-n': expected an integer, found '2.5'"), std::string::npos);
    EXPECT_NE(errorMessage<UsageError>([&] { bad.get("entry"); }).find("'-entry'"), std::string::npos);
}

TEST(ArgList, LastOccurrenceWinsAndNegativeNumbersArePositional)
{
    Argv a{"testApp", "-n", "1", "-n", "2", "-5"};
    ArgList args(a.argc(), a.argv(), usage, opts, 1);
    EXPECT_EQ(args.getOrDefault<int>("n", 0), 2);
    EXPECT_EQ(args.positional(), (std::vector<std::string>{"-5"}));
}

TEST(ArgList, UsageErrors)
{
    {
        Argv a{"testApp", "-foo"};
        const std::string m = errorMessage<UsageError>([&] { ArgList(a.argc(), a.argv(), usage, opts); });
        EXPECT_NE(m.find("unknown option '-foo'"), std::string::npos) << m;
        EXPECT_NE(m.find("valid options: -case, -entry, -latestTime, -scale, -n, -help"), std::string::npos) << m;
    }
    {
        Argv a{"testApp", "-entry"};
        const std::string m = errorMessage<UsageError>([&] { ArgList(a.argc(), a.argv(), usage, opts); });
        EXPECT_NE(m.find("option '-entry' needs an argument <name>"), std::string::npos) << m;
    }
    {
        Argv a{"testApp", "x", "y"};
        const std::string m = errorMessage<UsageError>([&] { ArgList(a.argc(), a.argv(), usage, opts, 1); });
        EXPECT_NE(m.find("expected 1 argument, found 2: 'x' 'y'"), std::string::npos) << m;
    }
    {
        Argv a{"testApp"};
        const std::string m = errorMessage<UsageError>([&] { ArgList(a.argc(), a.argv(), usage, opts, 1); });
        EXPECT_NE(m.find("expected 1 argument, found 0"), std::string::npos) << m;
    }
}

TEST(ArgList, HelpSkipsValidation)
{
    Argv a{"testApp", "-foo", "-help"};
    ArgList args(a.argc(), a.argv(), usage, opts, 1);
    EXPECT_TRUE(args.found("help"));
    const std::string h = args.helpText();
    EXPECT_NE(h.find("testApp [OPTIONS] <file>"), std::string::npos);
    for (const char* o : {"-case <dir>", "-entry <name>", "-latestTime", "-scale <factor>", "-help"})
        EXPECT_NE(h.find(o), std::string::npos) << o;
}

TEST(ArgList, CaseDirectory)
{
    const fs::path data = fs::path(SPH_TEST_DATA_DIR);
    const std::string c = (data / "dict" / "").string();   // trailing slash is dropped
    Argv a{"testApp", "-case", c};
    ArgList args(a.argc(), a.argv(), usage, opts);
    EXPECT_EQ(args.caseDir(), (data / "dict").lexically_normal());

    Argv b{"testApp", "-case", "/no/such/case/dir"};
    const std::string m = errorMessage<FatalError>([&] { ArgList(b.argc(), b.argv(), usage, opts); });
    EXPECT_NE(m.find("case directory '/no/such/case/dir' does not exist"), std::string::npos) << m;
}

TEST(RunApplication, ExitCodesAndStreams)
{
    int calls = 0;
    auto ok = [&](const ArgList& args) { ++calls; return args.found("latestTime") ? 3 : 0; };

    {
        Argv a{"testApp", "-help"};
        testing::internal::CaptureStdout();
        EXPECT_EQ(runApplication(a.argc(), a.argv(), usage, opts, ok, 1), 0);
        const std::string out = testing::internal::GetCapturedStdout();
        EXPECT_NE(out.find("Usage"), std::string::npos);
        EXPECT_NE(out.find("-entry <name>"), std::string::npos);
        EXPECT_EQ(calls, 0);
    }
    {
        Argv a{"testApp", "-latestTime", "f"};
        EXPECT_EQ(runApplication(a.argc(), a.argv(), usage, opts, ok, 1), 3);
        EXPECT_EQ(calls, 1);
    }
    {
        Argv a{"testApp", "-bogus", "f"};
        testing::internal::CaptureStderr();
        EXPECT_EQ(runApplication(a.argc(), a.argv(), usage, opts, ok, 1), 2);
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_NE(err.find("unknown option '-bogus'"), std::string::npos) << err;
        EXPECT_NE(err.find("-scale <factor>"), std::string::npos) << err;
    }
    {
        Argv a{"testApp", "-entry"};
        testing::internal::CaptureStderr();
        EXPECT_EQ(runApplication(a.argc(), a.argv(), usage, opts, ok, 0), 2);
        testing::internal::GetCapturedStderr();
    }
    {
        Argv a{"testApp"};
        testing::internal::CaptureStderr();
        const int rc = runApplication(a.argc(), a.argv(), usage, opts,
            [](const ArgList&) -> int { throw FatalError("system/controlDict:3: endTime: bad"); });
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_EQ(rc, 1);
        EXPECT_NE(err.find("--> FATAL ERROR: system/controlDict:3: endTime: bad"), std::string::npos) << err;
    }
    {
        Argv a{"testApp"};
        testing::internal::CaptureStderr();
        const int rc = runApplication(a.argc(), a.argv(), usage, opts,
            [](const ArgList&) -> int { throw std::runtime_error("boom"); });
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_EQ(rc, 1);
        EXPECT_NE(err.find("--> FATAL ERROR: boom"), std::string::npos) << err;
    }
    {
        Argv a{"testApp", "-case", "/no/such/case/dir"};
        testing::internal::CaptureStderr();
        EXPECT_EQ(runApplication(a.argc(), a.argv(), usage, opts, ok), 1);
        testing::internal::GetCapturedStderr();
    }
}

TEST(RunApplication, BannerOnStderr)
{
    Argv a{"testApp", "-latestTime"};
    ArgList args(a.argc(), a.argv(), usage, opts);
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    printBanner("testApp", args);
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(out.empty()) << out;
    for (const char* s : {"twoPhaseSph 0.1.0", "Exec     : testApp -latestTime", "Date", "Time", "Host", "PID",
                          "Case", "nThreads"})
        EXPECT_NE(err.find(s), std::string::npos) << s << "\n" << err;
}
