#include "ControlDict.H"

namespace sph
{

ControlDict ControlDict::read(const std::filesystem::path& caseDir)
{
    return fromDictionary(Dictionary::read(caseDir / "system" / "controlDict"));
}

ControlDict ControlDict::fromDictionary(const Dictionary& d)
{
    d.checkKeys({"application", "startFrom", "startTime", "endTime", "deltaT", "adjustTimeStep",
                 "maxCo", "maxDeltaT", "writeControl", "writeInterval", "purgeWrite", "writeVTK",
                 "writeFormat", "writePrecision", "timePrecision"});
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
    c.purgeWrite = d.getOrDefaultInRange<int>("purgeWrite", 0, 0, 1000000);
    c.writeVTK = d.getOrDefault<bool>("writeVTK", true);
    d.getChoiceOrDefault("writeFormat", {"binary", "ascii"}, "binary");   // HDF5 state: always binary
    return c;
}

} // namespace sph
