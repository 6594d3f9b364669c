/*---------------------------------------------------------------------------*\
Application
    probeParticles

Description
    Run the function objects of a case (probes, waveGauges, energy,
    extremes, interface, cavity, forces; see etc/caseDicts/annotated/functions)
    on its saved states
    <case>/<time>/particles.h5, as OpenFOAM's postProcess does: for a run
    made without them, with other probe locations, or to get one series on
    stdout for a pipeline. The kernel, h and dx come from system/sphSchemes,
    the phases from constant/phaseProperties, gravity from constant/g.

    Output goes to <case>/postProcessing/<name>/<firstTime>/<field>, the
    first selected time naming the directory; the file's first line is
    "# written by probeParticles". A file of the same name that probeParticles
    did not write (the solver's run-time output of the same function object
    from the same start time) is not overwritten: the run stops with an error
    naming it, before writing anything, unless -overwrite is given (a file
    probeParticles wrote is replaced). With -stdout the tables go to stdout instead, one block
    per field in the same format ("# ..." header lines, the "# Time ..."
    column line, then one row per time, a blank line after each block).

    Quick probes without a dictionary (written to stdout, "# ..." header
    lines then rows "time value"):
      -probe "(x y)"  pressure p [Pa] at the point (Shepard interpolation of
                      the fluid particles within 2h; on a wall surface the
                      wall particles of layer 0 count too: wallProbes on)
      -gauge X        free-surface elevation [m] at x = X (waveGauges, the
                      liquid phase, over the particles' vertical extent)
    Both may be given (two blocks); they replace system/functions.

    A selected time directory without particles.h5 is skipped with a
    warning. The log goes to stdout, or to stderr where the samples go to
    stdout (-stdout, -probe, -gauge), which then carries data only.

Usage
    probeParticles [-case DIR] [-time LIST | -latestTime] [-noZero]
                   [-dict FILE] [-func NAME] [-stdout] [-overwrite]
                   [-probe "(x y)"] [-gauge X]

    -dict FILE   function objects from FILE instead of system/functions
                 (a relative path is looked up in the case first, then in
                 the current directory)
    -func NAME   run only the entry NAME (also if it is 'enabled off')
    -overwrite   replace postProcessing files the solver wrote

    Exit status: 0 success, 1 fatal error (no time directories, no
    function objects, unreadable state or dictionary), 2 bad command line.

Examples
    probeParticles                                   # system/functions, all times
    probeParticles -func wallPressure -stdout | chebyshevFilter <options>
    probeParticles -latestTime -probe "(0 0.2)"      # p at a point
    probeParticles -time '0:2' -gauge 0.05 > gauge.dat
    probeParticles -dict system/moreProbes -func gauges
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "Dictionary.H"
#include "Error.H"
#include "FunctionObject.H"
#include "Log.H"
#include "PhaseProperties.H"
#include "SolverData.H"
#include "SphSchemes.H"
#include "StateFile.H"
#include "TimeDirs.H"
#include "probeParticlesUsage.H"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace
{

namespace fs = std::filesystem;
using namespace sph;

//- "(x y)" (also "x y" or "x,y") -> point; UsageError otherwise
Vector2 parsePoint(const std::string& text)
{
    auto bad = [&] { return UsageError("option '-probe': expected a point \"(x y)\", found '" + text + "'"); };
    const auto b = text.find_first_not_of(" \t"), e = text.find_last_not_of(" \t");
    if (b == std::string::npos || (text[b] == '(') != (text[e] == ')')) throw bad();
    std::string s = text;
    for (char& c : s)
        if (c == '(' || c == ')' || c == ',') c = ' ';
    const char* p = s.c_str();
    char* end = nullptr;
    Vector2 r{};
    for (int k = 0; k < 2; ++k)
    {
        r[static_cast<std::size_t>(k)] = std::strtod(p, &end);
        if (end == p) throw bad();
        p = end;
    }
    while (*p == ' ') ++p;
    if (*p || !std::isfinite(r[0]) || !std::isfinite(r[1])) throw bad();
    return r;
}

fs::path dictFile(const fs::path& caseDir, const std::string& arg)
{
    const fs::path f(arg);
    if (f.is_absolute()) return f;
    if (fs::exists(caseDir / f)) return caseDir / f;
    if (fs::exists(f)) return f;
    throw FatalError(arg + ": -dict file not found (looked in " + caseDir.string() + " and the current directory)");
}

} // namespace


int main(int argc, char** argv)
{
    std::vector<OptionSpec> options = timeSelectionOptions();
    options.push_back({"dict", "file", "Function objects from this file instead of system/functions"});
    options.push_back({"func", "name", "Run only this function object"});
    options.push_back({"stdout", "", "Write the samples to stdout instead of postProcessing/"});
    options.push_back({"overwrite", "", "Replace postProcessing files the solver wrote"});
    options.push_back({"probe", "(x y)", "Pressure at a point, to stdout (no dictionary)"});
    options.push_back({"gauge", "x", "Free-surface elevation at x, to stdout (no dictionary)"});

    return runApplication(argc, argv, applicationUsage, options, [](const ArgList& args) {
        const bool inlineProbes = args.found("probe") || args.found("gauge");
        if (inlineProbes && (args.found("dict") || args.found("func")))
            throw UsageError("-probe/-gauge replace the function objects: do not combine them with -dict or -func");
        std::string inlineText;
        if (args.found("probe"))
        {
            const Vector2 r = parsePoint(args.get("probe"));
            inlineText += "probe { type probes; fields (p); probeLocations ((" + formatNumber(r[0]) + " "
                        + formatNumber(r[1]) + ")); wallProbes on; }\n";
        }
        if (args.found("gauge"))
        {
            const double x = args.getOrDefault<double>("gauge", 0.0);
            if (!std::isfinite(x)) throw UsageError("option '-gauge': expected a finite x");
            inlineText += "gauge { type waveGauges; x (" + formatNumber(x) + "); }\n";
        }

        // the log to stdout unless the samples go there (-stdout, -probe, -gauge)
        logToStdout(!(inlineProbes || args.found("stdout")));
        printBanner(args.executable(), args);
        const fs::path& caseDir = args.caseDir();

        std::vector<TimeDir> times;
        for (const auto& t : selectTimes(caseDir, args))
        {
            if (fs::exists(t.path / "particles.h5")) times.push_back(t);
            else warning(t.path.string() + ": no particles.h5, skipped");
        }
        if (times.empty())
            throw FatalError(caseDir.string() + ": no time directory with a particles.h5 to post-process (expected e.g. "
                             + (caseDir / "0" / "particles.h5").string() + ")");

        SolverData d;
        d.schemes = SphSchemes::read(caseDir);
        d.phases = PhaseProperties::read(caseDir);
        d.g = readGravity(caseDir);

        readState(times.front().path / "particles.h5", d.p, d.info);
        validateState(times.front().path / "particles.h5", d.p, d.info);
        d.phases.resolveSoundSpeeds(d.info.liquidDepth, d.g, (times.front().path / "particles.h5").string());
        if (d.info.dx > 0.0 && !sameParticleSpacing(d.info.dx, d.schemes.dx))
            warning((times.front().path / "particles.h5").string() + ": saved with dx " + formatNumber(d.info.dx)
                    + ", system/sphSchemes has particleSpacing " + formatNumber(d.schemes.dx)
                    + "; sampling uses system/sphSchemes");

        FunctionObjectOptions opts;
        opts.toStdout = inlineProbes || args.found("stdout");
        opts.writer = "probeParticles";
        opts.overwrite = args.found("overwrite");
        if (args.found("func")) opts.only = args.get("func");
        const double t0 = times.front().value;

        FunctionObjectList functions;
        if (inlineProbes)
            functions = FunctionObjectList::fromDictionary(Dictionary::parse(inlineText, "command line"), caseDir, d,
                                                           t0, opts);
        else if (args.found("dict"))
            functions = FunctionObjectList::fromDictionary(Dictionary::read(dictFile(caseDir, args.get("dict"))),
                                                           caseDir, d, t0, opts);
        else
        {
            if (!fs::exists(caseDir / "system" / "functions") && !args.found("func"))
                throw FatalError((caseDir / "system" / "functions").string()
                                 + ": no such file, so nothing to do; give -dict FILE, -probe \"(x y)\" or -gauge X");
            functions = FunctionObjectList::read(caseDir, d, t0, opts);
        }
        if (functions.empty()) throw FatalError("no enabled function objects to run");

        for (std::size_t k = 0; k < times.size(); ++k)
        {
            if (k > 0)
            {
                readState(times[k].path / "particles.h5", d.p, d.info);
                validateState(times[k].path / "particles.h5", d.p, d.info);
            }
            Info << "Time = " << times[k].name << '\n';
            functions.execute(d, true);
        }
        functions.write();
        if (opts.toStdout) functions.print(std::cout);
        std::cout.flush();

        Info << "\nEnd\n";
        return 0;
    });
}
