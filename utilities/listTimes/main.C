/*---------------------------------------------------------------------------*\
Application
    listTimes

Description
    List the time directories of a case, as OpenFOAM's foamListTimes does:
    one time name per line on stdout, in ascending order (0 included unless
    -noZero). With -rm the selected time directories are removed instead,
    each named in the log: the way to drop an earlier run's later times
    before a re-run (twoPhaseSph warns about them), or to thin a finished
    run. Time 0 (the seeded state) is never removed unless -withZero is
    given with -rm. The VTK series are not touched: after -rm, sphToVTK
    rebuilds them from the states left.

Usage
    listTimes [-case DIR] [-time LIST | -latestTime] [-noZero] [-rm [-withZero]]

    -rm        remove the selected time directories (log to stderr)
    -withZero  with -rm: time 0 too

    Exit status: 0 success (also with no time directory: nothing listed),
    1 fatal error (a directory that cannot be removed), 2 bad command line.

Examples
    listTimes                          # every time of the current case
    listTimes -latestTime              # the newest one
    listTimes -time '0.5:' -rm         # remove t >= 0.5 (an earlier run's tail)
    for t in $(listTimes -noZero); do probeParticles -time $t -stdout ...; done
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "Error.H"
#include "Log.H"
#include "TimeDirs.H"
#include "listTimesUsage.H"

#include <filesystem>
#include <iostream>
#include <system_error>

int main(int argc, char** argv)
{
    using namespace sph;
    std::vector<OptionSpec> options = timeSelectionOptions();
    options.push_back({"rm", "", "Remove the selected time directories instead of listing them"});
    options.push_back({"withZero", "", "With -rm: remove time 0 too"});
    return runApplication(argc, argv, applicationUsage, options, [](const ArgList& args) {
        if (args.found("withZero") && !args.found("rm")) throw UsageError("-withZero goes with -rm");
        const auto& caseDir = args.caseDir();
        if (!std::filesystem::is_directory(caseDir))
            throw FatalError(caseDir.string() + ": no such case directory");
        const auto times = selectTimes(caseDir, args);
        if (!args.found("rm"))
        {
            for (const auto& t : times) std::cout << t.name << '\n';   // data: stdout
            return 0;
        }
        int removed = 0;
        for (const auto& t : times)
        {
            if (t.value == 0.0 && !args.found("withZero")) continue;
            std::error_code ec;
            std::filesystem::remove_all(t.path, ec);
            if (ec) throw FatalError(t.path.string() + ": cannot remove: " + ec.message());
            Info << "Removed " << t.path.string() << '\n';
            ++removed;
        }
        Info << removed << " time director" << (removed == 1 ? "y" : "ies") << " removed\n";
        return 0;
    });
}
