/*---------------------------------------------------------------------------*\
  Unit tests of PostProcessingFile: OpenFOAM layout and header, fixed-width
  columns, round trip through readPostProcessingFile, reader errors, and
  validation.dat.
\*---------------------------------------------------------------------------*/
#include "PostProcessingFile.H"

#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace
{

namespace fs = std::filesystem;

using sphtest::TmpDir;

std::vector<std::string> lines(const fs::path& file)
{
    std::ifstream in(file);
    std::vector<std::string> out;
    std::string l;
    while (std::getline(in, l)) out.push_back(l);
    return out;
}

std::string fatalMessageOf(const fs::path& file)
{
    try
    {
        sph::readPostProcessingFile(file);
    }
    catch (const sph::FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace


TEST(PostProcessingFile, layoutHeaderAndRoundTrip)
{
    TmpDir tmp("sphPostTest");
    fs::path path;
    {
        sph::PostProcessingFile f(tmp.path, "probes", 0.0, "p", {"Probe 0 (0.1 0.2)", "Probe 1 (0.3 0.4)"},
                                  {"p0", "aVeryLongColumnNameIndeed_1"});
        path = f.path();
        EXPECT_EQ(f.nColumns(), 2u);
        f.writeRow(0.001, {1234.5, -0.25});
        f.writeRow(0.002, {-1.0 / 3.0, 1e-300});
        f.flush();
        EXPECT_EQ(lines(path).size(), 5u);   // flushed rows are on disk
        f.writeRow(0.003, {std::numeric_limits<double>::quiet_NaN(), 6.02214076e23});
    }   // destructor flushes
    EXPECT_EQ(path, tmp.path / "postProcessing" / "probes" / "0" / "p");

    const auto l = lines(path);
    ASSERT_EQ(l.size(), 6u);
    EXPECT_EQ(l[0], "# Probe 0 (0.1 0.2)");
    EXPECT_EQ(l[1], "# Probe 1 (0.3 0.4)");
    EXPECT_EQ(l[2].rfind("# Time", 0), 0u) << l[2];

    // fixed width: each column starts at the same position in every line
    auto starts = [](const std::string& s) {
        std::vector<std::size_t> st;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s[i] != ' ' && (i == 0 || s[i - 1] == ' ')) st.push_back(i);
        return st;
    };
    const auto head = starts(l[2].substr(2));   // skip "# "
    std::vector<std::size_t> headCols;
    for (auto s : head) headCols.push_back(s + 2);
    headCols[0] = 0;   // "Time" sits under "# "
    for (std::size_t k = 3; k < l.size(); ++k) EXPECT_EQ(starts(l[k]), headCols) << l[k];

    const auto d = sph::readPostProcessingFile(path);
    EXPECT_EQ(d.headerLines, (std::vector<std::string>{"Probe 0 (0.1 0.2)", "Probe 1 (0.3 0.4)"}));
    EXPECT_EQ(d.columnNames, (std::vector<std::string>{"Time", "p0", "aVeryLongColumnNameIndeed_1"}));
    ASSERT_EQ(d.rows.size(), 3u);
    EXPECT_EQ(d.rows[0], (std::vector<double>{0.001, 1234.5, -0.25}));
    // %.10g keeps 10 significant digits
    EXPECT_NEAR(d.rows[1][1], -1.0 / 3.0, 1e-10);
    EXPECT_DOUBLE_EQ(d.rows[1][2], 1e-300);
    EXPECT_TRUE(std::isnan(d.rows[2][1]));
    EXPECT_DOUBLE_EQ(d.rows[2][2], 6.02214076e23);
    EXPECT_EQ(d.column("Time"), (std::vector<double>{0.001, 0.002, 0.003}));
    EXPECT_EQ(d.columnIndex("p0"), 1u);
    EXPECT_THROW(d.columnIndex("p2"), sph::FatalError);
}


TEST(PostProcessingFile, startTimeDirectoryAndRestartOverwrites)
{
    TmpDir tmp("sphPostTest");
    {
        sph::PostProcessingFile f(tmp.path, "forces", 0.5, "force.dat", {}, {"Fx", "Fy"});
        f.writeRow(0.5, {1, 2});
        f.writeRow(0.6, {3, 4});
    }
    const auto file = tmp.path / "postProcessing" / "forces" / "0.5" / "force.dat";
    ASSERT_TRUE(fs::exists(file));
    EXPECT_EQ(sph::readPostProcessingFile(file).rows.size(), 2u);
    {
        sph::PostProcessingFile f(tmp.path, "forces", 0.5, "force.dat", {}, {"Fx", "Fy"});
        f.writeRow(0.5, {1, 2});
    }
    const auto d = sph::readPostProcessingFile(file);
    EXPECT_TRUE(d.headerLines.empty());
    EXPECT_EQ(d.rows.size(), 1u);
}


TEST(PostProcessingFile, badInputIsFatal)
{
    TmpDir tmp("sphPostTest");
    EXPECT_THROW(sph::PostProcessingFile(tmp.path, "probes", 0.0, "p", {}, {"p 0"}), sph::FatalError);
    EXPECT_THROW(sph::PostProcessingFile(tmp.path, "probes", 0.0, "p", {}, {""}), sph::FatalError);
    EXPECT_THROW(sph::PostProcessingFile(tmp.path, "", 0.0, "p", {}, {"a"}), sph::FatalError);
    sph::PostProcessingFile f(tmp.path, "probes", 0.0, "p", {}, {"a", "b"});
    EXPECT_THROW(f.writeRow(0.0, {1.0}), sph::FatalError);

    // a file where a directory is needed
    std::ofstream(tmp.path / "blocked") << "x";
    EXPECT_THROW(sph::PostProcessingFile(tmp.path / "blocked", "probes", 0.0, "p", {}, {"a"}), sph::FatalError);
}


TEST(PostProcessingFile, readerReadsOpenFoamFilesAndReportsBadRows)
{
    TmpDir tmp("sphPostTest");
    const auto of = tmp.path / "openfoam.dat";
    std::ofstream(of) << "# Probe 0 (0.1 0.2 0)\n# Probe 1 (0.3 0.4 0)\n#    Time           0              1\n"
                         "0.01\t+1.5e+03\t-2\r\n\n0.02\t1600\t-2.5\n";
    auto d = sph::readPostProcessingFile(of);
    EXPECT_EQ(d.headerLines.size(), 2u);
    EXPECT_EQ(d.columnNames, (std::vector<std::string>{"Time", "0", "1"}));
    ASSERT_EQ(d.rows.size(), 2u);
    EXPECT_EQ(d.rows[0], (std::vector<double>{0.01, 1500.0, -2.0}));
    EXPECT_EQ(d.column("1"), (std::vector<double>{-2.0, -2.5}));

    const auto plain = tmp.path / "plain.dat";
    std::ofstream(plain) << "0 1\n1 2\n";
    d = sph::readPostProcessingFile(plain);
    EXPECT_TRUE(d.columnNames.empty());
    EXPECT_EQ(d.rows.size(), 2u);

    const auto bad = tmp.path / "bad.dat";
    std::ofstream(bad) << "# Time a b\n0 1 2\n1 2\n";
    std::string msg = fatalMessageOf(bad);
    EXPECT_NE(msg.find(bad.string() + ":3:"), std::string::npos) << msg;

    std::ofstream(bad) << "# Time a\n0 1\n1 x2\n";
    msg = fatalMessageOf(bad);
    EXPECT_NE(msg.find(bad.string() + ":3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("x2"), std::string::npos) << msg;

    msg = fatalMessageOf(tmp.path / "missing.dat");
    EXPECT_NE(msg.find("missing.dat"), std::string::npos) << msg;
}


TEST(PostProcessingFile, validationLine)
{
    TmpDir tmp("sphPostTest");
    sph::writeValidationLine(tmp.path, {{"case", "damBreak"}, {"frontX", "1.2345"}, {"tolerance", "0.05"}});
    const auto file = tmp.path / "postProcessing" / "validation.dat";
    const auto l = lines(file);
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l[0], "# case frontX tolerance");
    EXPECT_EQ(l[1], "damBreak 1.2345 0.05");
    EXPECT_FALSE(fs::exists(tmp.path / "postProcessing" / "validation.dat.tmp"));

    sph::writeValidationLine(tmp.path, {{"a", "1"}});   // replaces the file
    EXPECT_EQ(lines(file), (std::vector<std::string>{"# a", "1"}));

    EXPECT_THROW(sph::writeValidationLine(tmp.path, {{"a b", "1"}}), sph::FatalError);
    EXPECT_THROW(sph::writeValidationLine(tmp.path, {{"a", ""}}), sph::FatalError);
    EXPECT_EQ(lines(file), (std::vector<std::string>{"# a", "1"}));
}
