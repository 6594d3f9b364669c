/*---------------------------------------------------------------------------*\
Application
    decomposeParticles

Description
    Split a case over processors for a parallel run, as OpenFOAM's
    decomposePar splits a mesh: reads system/decomposeParDict and the
    selected time directories' particles.h5, and writes

        <case>/processor<N>/<time>/particles.h5    N = 0 .. numberOfSubdomains-1

    each with the particles whose position lies in processor N's box, the
    serial state's layout plus the processor's index and every processor's
    box (solver/parallel/DecomposedState.H). The boxes are cut once, at the
    fluid particles of the first selected time, and every selected time is
    split with them. The log gives each processor's fluid and wall particles
    and the load imbalance (the most fluid particles on one processor over
    the mean). The case's system/ and constant/ stay where they are: the
    solver's ranks read them from the case.

    system/decomposeParDict (solver/parallel/Decomposition.H):

        numberOfSubdomains  4;
        method              rcb;            // or simple, hierarchical
        hierarchicalCoeffs  { n (2 2); order xy; }

    An existing decomposition is not overwritten unless -force is given
    (which removes every processor directory first, as decomposePar -force).

Usage
    decomposeParticles [-case DIR] [-time LIST | -latestTime] [-dict FILE] [-force]

    -dict FILE   the decomposition dictionary (default system/decomposeParDict)
    -force       remove existing processor directories first

    Exit status: 0 success, 1 fatal error (no dictionary, a bad entry, an
    existing decomposition without -force, no time directory), 2 bad
    command line.

Examples
    decomposeParticles                     # every time of the case (usually 0)
    decomposeParticles -latestTime -force  # re-decompose the newest state
    reconstructParticles -latestTime       # the way back (reconstructParticles)
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "DecomposedState.H"
#include "Decomposition.H"
#include "Dictionary.H"
#include "Error.H"
#include "Log.H"
#include "NumberFormat.H"
#include "StateFile.H"
#include "TimeDirs.H"
#include "decomposeParticlesUsage.H"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

int main(int argc, char** argv)
{
    using namespace sph;
    namespace fs = std::filesystem;
    std::vector<OptionSpec> options = timeSelectionOptions();
    options.push_back({"dict", "file", "Decomposition dictionary (default system/decomposeParDict)"});
    options.push_back({"force", "", "Remove existing processor directories first"});
    return runApplication(argc, argv, applicationUsage, options, [](const ArgList& args) {
        logToStdout(true);
        printBanner(args.executable(), args);
        const auto& caseDir = args.caseDir();
        const fs::path dictFile = args.found("dict") ? fs::path(args.get("dict")) : caseDir / "system" / "decomposeParDict";
        const Dictionary dict = Dictionary::read(dictFile);

        const auto times = selectTimes(caseDir, args);
        if (times.empty())
            throw FatalError(caseDir.string() + ": no time directory to decompose (expected e.g. "
                             + (caseDir / "0" / "particles.h5").string() + ")");

        const auto existing = processorDirs(caseDir);
        if (!existing.empty())
        {
            if (!args.found("force"))
                throw FatalError(caseDir.string() + ": already decomposed into " + std::to_string(existing.size())
                                 + " processor directories (" + existing.front().filename().string()
                                 + " ...): give -force to remove them and decompose again, or reconstructParticles first");
            for (const auto& d : existing)
            {
                std::error_code ec;
                fs::remove_all(d, ec);
                if (ec) throw FatalError(d.string() + ": cannot remove: " + ec.message());
            }
            Info << "Removed " << existing.size() << " processor directories\n";
        }

        std::optional<Decomposition> dec;
        for (const auto& t : times)
        {
            const auto file = t.path / "particles.h5";
            ParticleSet p;
            StateInfo info;
            readState(file, p, info);
            validateState(file, p, info);
            if (info.processor >= 0)
                throw FatalError(file.string() + ": already a processor's state (attribute 'processor')");
            if (!dec)
            {
                std::vector<double> fx, fy;
                for (std::size_t i = 0; i < p.size(); ++i)
                    if (p.isFluid(i)) { fx.push_back(p.x[i]); fy.push_back(p.y[i]); }
                dec = Decomposition::fromDict(dict, fx, fy);
                Info << "Decomposition " << dict.get<std::string>("method") << " into " << dec->size()
                     << " subdomains, cut at the " << fx.size() << " fluid particles of time " << t.name << ":\n";
                for (std::size_t n = 0; n < dec->size(); ++n)
                {
                    const auto& b = (*dec)[n];
                    Info << "    processor" << n << ": x [" << formatNumber(b.x0) << ", " << formatNumber(b.x1) << "), y ["
                         << formatNumber(b.y0) << ", " << formatNumber(b.y1) << ")\n";
                }
            }
            const auto parts = decomposeState(p, info, *dec);
            std::size_t maxFluid = 0, nFluid = 0;
            Info << "Time " << t.name << ":\n";
            for (std::size_t n = 0; n < parts.size(); ++n)
            {
                const auto& q = parts[n].particles;
                const std::size_t f = static_cast<std::size_t>(std::count(q.kind.begin(), q.kind.end(), std::uint8_t{0}));
                maxFluid = std::max(maxFluid, f);
                nFluid += f;
                const fs::path dir = processorDir(caseDir, n) / t.name;
                std::error_code ec;
                fs::create_directories(dir, ec);
                if (ec) throw FatalError(dir.string() + ": cannot create: " + ec.message());
                writeState(dir / "particles.h5", q, parts[n].info);
                Info << "    processor" << n << ": " << f << " fluid, " << q.size() - f << " wall and body particles\n";
            }
            const double mean = static_cast<double>(nFluid) / static_cast<double>(parts.size());
            Info << "    fluid particles per processor: max " << maxFluid << ", mean " << shortNumber(mean)
                 << ", imbalance (max/mean) " << shortNumber(mean > 0 ? static_cast<double>(maxFluid) / mean : 0.0) << '\n';
        }
        Info << "Decomposed " << times.size() << " time director" << (times.size() == 1 ? "y" : "ies") << '\n';
        return 0;
    });
}
