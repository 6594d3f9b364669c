#include "CaseGeometry.H"

#include "Error.H"

namespace sph
{

GmshGeometry readCaseGeometry(const Dictionary& dict, const std::filesystem::path& caseDir, double dx, bool verbose)
{
    const std::filesystem::path rel = dict.get<std::string>("geometry");
    const std::filesystem::path file = rel.is_absolute() ? rel : (caseDir / rel).lexically_normal();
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
