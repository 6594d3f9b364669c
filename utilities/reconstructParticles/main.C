/*---------------------------------------------------------------------------*\
Application
    reconstructParticles

Description
    Put a decomposed case back together, as OpenFOAM's reconstructPar:
    reads <case>/processor<N>/<time>/particles.h5 of every processor for
    the selected times (those of processor0) and writes

        <case>/<time>/particles.h5

    with every processor's particles in id order and the serial scalar
    state (the processors' shares of the wall work and impulses and of the
    guard's corrections summed; solver/parallel/DecomposedState.H). The
    processors' files must come from one decomposition and one run: the
    same time, step, spacing, phases, bodies and boxes, each file the
    processor it is named for (else a fatal error naming the file). A
    time that already has a particles.h5 in the case is overwritten, or
    kept with -newTimes. The processor directories are not touched.
    A reconstructed state of a decomposed seed state is the seed state
    itself (bitwise, when it was in id order: seedParticles writes so).

Usage
    reconstructParticles [-case DIR] [-time LIST | -latestTime] [-newTimes]

    -newTimes   only the times the case does not have yet

    Exit status: 0 success, 1 fatal error (no processor directories, a
    processor without the time, states that do not fit together), 2 bad
    command line.

Examples
    reconstructParticles                 # every time of the processors
    reconstructParticles -latestTime     # the newest one
    reconstructParticles -newTimes && sphToVTK -latestTime
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "DecomposedState.H"
#include "Error.H"
#include "Log.H"
#include "StateFile.H"
#include "TimeDirs.H"
#include "reconstructParticlesUsage.H"

#include <filesystem>
#include <system_error>

int main(int argc, char** argv)
{
    using namespace sph;
    namespace fs = std::filesystem;
    std::vector<OptionSpec> options = timeSelectionOptions();
    options.push_back({"newTimes", "", "Only the times the case does not have yet"});
    return runApplication(argc, argv, applicationUsage, options, [](const ArgList& args) {
        logToStdout(true);
        printBanner(args.executable(), args);
        const auto& caseDir = args.caseDir();
        const auto procs = processorDirs(caseDir);
        if (procs.empty())
            throw FatalError(caseDir.string() + ": no processor directories (processor0 ...): "
                             "decomposeParticles makes them, a parallel run fills them");
        const auto times = selectTimes(procs[0], args);
        if (times.empty()) throw FatalError(procs[0].string() + ": no time directories to reconstruct");

        std::size_t done = 0;
        for (const auto& t : times)
        {
            const fs::path out = caseDir / t.name / "particles.h5";
            if (args.found("newTimes") && fs::exists(out)) continue;
            std::vector<ProcessorState> parts(procs.size());
            std::vector<std::string> files;
            for (std::size_t n = 0; n < procs.size(); ++n)
            {
                const fs::path f = procs[n] / t.name / "particles.h5";
                files.push_back(f.string());
                if (!fs::exists(f))
                    throw FatalError(f.string() + ": missing (processor0 has time " + t.name
                                     + "; every processor writes every time)");
                readState(f, parts[n].particles, parts[n].info);
            }
            const ProcessorState whole = reconstructState(parts, files);
            std::error_code ec;
            fs::create_directories(out.parent_path(), ec);
            if (ec) throw FatalError(out.parent_path().string() + ": cannot create: " + ec.message());
            writeState(out, whole.particles, whole.info);
            Info << "Time " << t.name << ": " << whole.particles.size() << " particles from " << procs.size()
                 << " processors -> " << out.string() << '\n';
            ++done;
        }
        Info << "Reconstructed " << done << " time director" << (done == 1 ? "y" : "ies") << '\n';
        return 0;
    });
}
