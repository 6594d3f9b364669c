// A fresh, empty directory for one test: <temp>/<prefix>.XXXXXX made by
// mkdtemp (unique, so tests that run side by side under ctest -j, or a
// second run while an old directory is left over, never share files), and
// removed with everything in it when the TmpDir goes out of scope. Not
// copyable: two owners would remove the directory twice.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sphtest
{

struct TmpDir
{
    std::filesystem::path path;

    //- prefix names the test in the directory name, e.g. "sphProbeTest"
    explicit TmpDir(const std::string& prefix)
    {
        std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + ".XXXXXX")).string();
        if (!mkdtemp(tmpl.data()))
            throw std::system_error(errno, std::generic_category(), "mkdtemp " + tmpl);
        path = tmpl;
    }

    ~TmpDir()
    {
        std::error_code ec;   // a destructor must not throw; a leftover is harmless
        std::filesystem::remove_all(path, ec);
    }

    TmpDir(const TmpDir&) = delete;
    TmpDir& operator=(const TmpDir&) = delete;
};

} // namespace sphtest
