#include "CaseGeometry.H"

#include "Error.H"

#include <filesystem>
#include <system_error>

namespace sph
{

GmshGeometry readCaseGeometry(const Dictionary& dict, const std::filesystem::path& caseDir, double dx, bool verbose)
{
    const std::filesystem::path rel = dict.get<std::string>("geometry");
    const std::filesystem::path file = rel.is_absolute() ? rel : (caseDir / rel).lexically_normal();
    std::error_code ec;
    if (std::filesystem::is_symlink(file, ec) && !std::filesystem::exists(file, ec))
        dict.fatal("geometry", file.string() + " is a symbolic link to "
                                   + std::filesystem::read_symlink(file, ec).string()
                                   + ", which does not exist (a case copied with its links? copy it with "
                                     "'cp -rL', or put the geometry file itself there)");
    if (!std::filesystem::is_regular_file(file))
        dict.fatal("geometry", "geometry file not found: " + file.string());
    try
    {
        return GmshGeometry(file, 0.25 * dx, verbose);
    }
    catch (const FatalError& e)
    {
        dict.fatal("geometry", e.what());
    }
}

} // namespace sph
