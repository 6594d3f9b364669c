// The layering of solver/: a file may include only headers of its own folder
// or of a lower level (README, "Layout"):
//
//   core <- io <- sph base (kernels, phases, schemes; parallel: the
//   decomposition of states over processors) <- fields (particle
//   data, cell list) <- models (boundary, pairTerms, reinit, motion, timeStep)
//   <- functionObjects <- stepper (sph/solver) <- applications' libraries
//   (geometry, signal) <- applications (twoPhaseSph, utilities)
//
// Headers are included by file name (one flat include path per library), so
// the test maps each project header to its folder and checks every
// #include "..." of every file under solver/ and utilities/. A folder that is
// not in the table fails the test: a new folder must be given its level.
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

const fs::path source = fs::path(SPH_SOURCE_DIR);

//- Level of a folder relative to the source tree (-1: not in the table)
int levelOf(const std::string& folder)
{
    static const std::map<std::string, int> levels = {
        {"solver/core", 0},
        {"solver/io", 1},
        {"solver/sph/kernels", 2}, {"solver/sph/phases", 2}, {"solver/sph/schemes", 2},
        {"solver/parallel", 2},
        {"solver/sph/fields", 3},
        {"solver/sph/boundary", 4}, {"solver/sph/pairTerms", 4}, {"solver/sph/reinit", 4},
        {"solver/sph/motion", 4}, {"solver/sph/timeStep", 4},
        {"solver/sph/functionObjects", 5},
        {"solver/sph/solver", 6},
        {"solver/geometry", 7}, {"solver/signal", 7},
        {"solver/twoPhaseSph", 8},
    };
    if (folder.rfind("utilities/", 0) == 0) return 8;
    const auto it = levels.find(folder);
    return it == levels.end() ? -1 : it->second;
}

bool isSource(const fs::path& p)
{
    return p.extension() == ".C" || p.extension() == ".H";
}

//- header file name -> folder, for every header under solver/
std::map<std::string, std::string> headerFolders()
{
    std::map<std::string, std::string> m;
    for (const auto& e : fs::recursive_directory_iterator(source / "solver"))
        if (e.is_regular_file() && e.path().extension() == ".H")
            m[e.path().filename().string()] = fs::relative(e.path().parent_path(), source).generic_string();
    return m;
}

//- The upward includes of a file that sits in `folder`, one line each
std::string upwardIncludes(const fs::path& file, const std::string& folder,
                           const std::map<std::string, std::string>& folders)
{
    const int own = levelOf(folder);
    if (own < 0) return folder + ": folder has no level in LayeringTest.C\n";
    static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
    std::ostringstream out;
    std::ifstream in(file);
    std::string line;
    int n = 0;
    while (std::getline(in, line))
    {
        ++n;
        std::smatch mt;
        if (!std::regex_search(line, mt, include)) continue;
        const auto it = folders.find(fs::path(mt[1].str()).filename().string());
        if (it == folders.end()) continue;   // generated (<app>Usage.H) or a library's
        const int theirs = levelOf(it->second);
        if (theirs > own)
            out << file.filename().string() << ":" << n << ": includes " << mt[1] << " of " << it->second
                << " (level " << theirs << " > " << own << ")\n";
    }
    return out.str();
}

} // namespace

TEST(Layering, NoIncludePointsUpward)
{
    const auto folders = headerFolders();
    ASSERT_GT(folders.size(), 50u);
    std::string violations;
    int files = 0;
    for (const char* top : {"solver", "utilities"})
        for (const auto& e : fs::recursive_directory_iterator(source / top))
        {
            if (!e.is_regular_file() || !isSource(e.path())) continue;
            ++files;
            const std::string folder = fs::relative(e.path().parent_path(), source).generic_string();
            violations += upwardIncludes(e.path(), folder, folders);
        }
    EXPECT_GT(files, 100);
    EXPECT_EQ(violations, "");
}

TEST(Layering, TheCheckFindsAnUpwardInclude)
{
    // the control: a boundary treatment that includes the stepper is caught,
    // one that includes the fields is not
    const auto folders = headerFolders();
    EXPECT_EQ(folders.at("SphSolver.H"), "solver/sph/solver");
    EXPECT_EQ(folders.at("SolverData.H"), "solver/sph/fields");
    const sphtest::TmpDir tmp("sphLayering");
    const fs::path file = tmp.path / "Upward.H";
    {
        std::ofstream out(file);
        out << "#pragma once\n#include \"SolverData.H\"\n#include <vector>\n  #include \"SphSolver.H\"\n";
    }
    const std::string v = upwardIncludes(file, "solver/sph/boundary", folders);
    EXPECT_NE(v.find(":4: includes SphSolver.H of solver/sph/solver (level 6 > 4)"), std::string::npos) << v;
    EXPECT_EQ(v.find("SolverData.H"), std::string::npos) << v;
    EXPECT_NE(upwardIncludes(file, "solver/sph/nowhere", folders).find("has no level"), std::string::npos);
}
