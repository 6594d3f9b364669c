/*---------------------------------------------------------------------------*\
Application
    sphToVTK

Description
    Rebuild the ParaView output of a case from its saved states: reads
    <case>/<time>/particles.h5 of the selected time directories and writes

        <case>/VTK/fluid_<step>.vtu   fluid particles (all phases)
        <case>/VTK/walls_<step>.vtu   wall and body particles (if any)
        <case>/VTK/fluid.vtu.series   ParaView time series (open this one)
        <case>/VTK/walls.vtu.series

    Point data: velocity, pressure, density, mass, phase, kind, id; the
    walls files also carry normal, layer and group. Existing series files
    are updated: entries of the converted times are replaced, others kept.
    A selected time directory without particles.h5 is skipped with a
    warning. The log goes to stdout (nothing else is written there).

Usage
    sphToVTK [-case DIR] [-time LIST | -latestTime]

    Exit status: 0 success, 1 fatal error (no time directories, unreadable
    state file), 2 bad command line.

Examples
    sphToVTK                              # every time of the current case
    sphToVTK -case damBreak -latestTime   # only the newest time
    sphToVTK -time '0,0.5:1'              # time 0 and 0.5 <= t <= 1
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "Error.H"
#include "Log.H"
#include "StateFile.H"
#include "TimeDirs.H"
#include "VtkWriter.H"
#include "sphToVTKUsage.H"

#include <map>
#include <optional>

int main(int argc, char** argv)
{
    using namespace sph;
    return runApplication(argc, argv, applicationUsage, timeSelectionOptions(), [](const ArgList& args) {
        logToStdout(true);   // no data on stdout: the log goes there
        printBanner(args.executable(), args);
        const auto& caseDir = args.caseDir();

        const auto times = selectTimes(caseDir, args);
        if (times.empty())
            throw FatalError(caseDir.string() + ": no time directories to convert (expected e.g. "
                             + (caseDir / "0" / "particles.h5").string() + ")");

        const auto vtkDir = caseDir / "VTK";
        VtkSeriesWriter fluid(vtkDir, "fluid", VtkSeriesWriter::Update::merge);
        std::optional<VtkSeriesWriter> walls;

        ParticleSet p;
        StateInfo info;
        std::vector<std::size_t> fluidIdx, wallIdx;
        std::map<std::int64_t, std::string> stepToTime;
        std::size_t nConverted = 0;

        for (const auto& t : times)
        {
            const auto file = t.path / "particles.h5";
            if (!std::filesystem::exists(file))
            {
                warning(t.path.string() + ": no particles.h5, skipped");
                continue;
            }
            readState(file, p, info);

            const auto [it, isNew] = stepToTime.emplace(info.step, t.name);
            if (!isNew)
                warning(file.string() + ": step " + std::to_string(info.step) + " also saved in time " + it->second
                        + "; its VTK files are overwritten");

            fluidIdx.clear();
            wallIdx.clear();
            for (std::size_t i = 0; i < p.size(); ++i) (p.isFluid(i) ? fluidIdx : wallIdx).push_back(i);

            Info << "Time = " << t.name << " (step " << info.step << "): " << fluidIdx.size() << " fluid, "
                 << wallIdx.size() << " wall/body particles\n";

            fluid.write(info.time, info.step, p, fluidIdx);
            if (!wallIdx.empty())
            {
                if (!walls) walls.emplace(vtkDir, "walls", VtkSeriesWriter::Update::merge);
                walls->write(info.time, info.step, p, wallIdx);
            }
            ++nConverted;
        }

        if (nConverted == 0)
            throw FatalError(caseDir.string() + ": none of the selected time directories holds particles.h5");

        Info << "Wrote " << nConverted << " time(s) to " << vtkDir.string() << "\n\nEnd\n";
        return 0;
    });
}
