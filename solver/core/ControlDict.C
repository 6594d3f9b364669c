#include "ControlDict.H"

#include <algorithm>
#include <cmath>

namespace sph
{

ControlDict ControlDict::read(const std::filesystem::path& caseDir)
{
    return fromDictionary(Dictionary::read(caseDir / "system" / "controlDict"));
}

double ControlDict::readStartTime(const std::filesystem::path& caseDir)
{
    const auto file = caseDir / "system" / "controlDict";
    if (!std::filesystem::exists(file)) return 0.0;
    return Dictionary::read(file).getOrDefaultInRange<double>("startTime", 0.0, 0.0, 1e12);
}

double ControlDict::nextWriteTime(double t) const
{
    const double k = std::floor((t - startTime) / writeInterval + 1e-9) + 1.0;
    double next = startTime + k * writeInterval;
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    for (const double w : writeTimes)
        if (w > t + eps) { next = std::min(next, w); break; }
    return next;
}

ControlDict ControlDict::fromDictionary(const Dictionary& d)
{
    // OpenFOAM's habit: function objects inside controlDict
    if (d.found("functions"))
        d.fatal("functions", "function objects go in their own file here, system/functions (the same entries: "
                             "move this dictionary's contents there; etc/caseDicts/annotated/functions lists them)");
    d.checkKeys({"application", "startFrom", "startTime", "endTime", "deltaT", "adjustTimeStep",
                 "maxCo", "maxDeltaT", "writeControl", "writeInterval", "writeTimes", "purgeWrite", "writeVTK",
                 "writeFormat", "writePrecision", "timePrecision", "stopAt", "runTimeModifiable"});
    ControlDict c;
    c.application = d.getOrDefault<std::string>("application", c.application);
    c.startFromLatest = d.getChoiceOrDefault("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime";
    c.startTime = d.getOrDefaultInRange<double>("startTime", 0.0, 0.0, 1e12);
    c.endTime = d.getInRange<double>("endTime", 0.0, 1e12);
    c.deltaT = d.getInRange<double>("deltaT", 1e-15, 1e6);
    c.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", true);
    c.maxCo = d.getOrDefaultInRange<double>("maxCo", 0.3, 1e-6, 1.0);
    c.maxDeltaT = d.getOrDefaultInRange<double>("maxDeltaT", 1e300, 1e-15, 1e300);
    const std::string wc = d.getChoiceOrDefault("writeControl", {"timeStep", "runTime", "adjustableRunTime"},
                                                "adjustableRunTime");
    c.writeControl = wc == "timeStep" ? WriteControl::timeStep
                   : wc == "runTime"  ? WriteControl::runTime : WriteControl::adjustableRunTime;
    c.writeInterval = d.getInRange<double>("writeInterval", 1e-15, 1e12);
    if (c.writeControl == WriteControl::timeStep && c.writeInterval != static_cast<double>(static_cast<long>(c.writeInterval)))
        d.fatal("writeInterval", "must be a whole number of steps with 'writeControl timeStep'");
    if (d.found("writeTimes"))
    {
        if (c.writeControl == WriteControl::timeStep)
            d.fatal("writeTimes", "extra write times need 'writeControl adjustableRunTime' (or runTime), not timeStep");
        c.writeTimes = d.get<std::vector<double>>("writeTimes");
        for (std::size_t i = 0; i < c.writeTimes.size(); ++i)
        {
            if (!std::isfinite(c.writeTimes[i]) || c.writeTimes[i] < 0.0)
                d.fatal("writeTimes", "times must be finite and >= 0");
            if (i > 0 && !(c.writeTimes[i] > c.writeTimes[i - 1]))
                d.fatal("writeTimes", "times must be in ascending order");
        }
    }
    c.purgeWrite = d.getOrDefaultInRange<int>("purgeWrite", 0, 0, 1000000);
    c.writeVTK = d.getOrDefault<bool>("writeVTK", true);
    const std::string sa = d.getChoiceOrDefault("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    c.stopAt = sa == "writeNow" ? StopAt::writeNow : sa == "noWriteNow" ? StopAt::noWriteNow
             : sa == "nextWrite" ? StopAt::nextWrite : StopAt::endTime;
    c.runTimeModifiable = d.getOrDefault<bool>("runTimeModifiable", true);
    d.getChoiceOrDefault("writeFormat", {"binary", "ascii"}, "binary");   // HDF5 state: always binary
    return c;
}

} // namespace sph
