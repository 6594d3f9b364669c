#include "FunctionObjectBase.H"

#include "Error.H"

#include <cmath>

namespace sph
{

const std::vector<std::string>& ExecuteControl::commonKeys()
{
    static const std::vector<std::string> k = {"type", "executeControl", "executeInterval", "region", "enabled"};
    return k;
}


ExecuteControl::ExecuteControl(const Dictionary& dict)
{
    const std::string m = dict.getChoiceOrDefault("executeControl", {"timeStep", "adjustableRunTime"}, "timeStep");
    mode_ = m == "timeStep" ? Mode::timeStep : Mode::adjustableRunTime;
    if (mode_ == Mode::timeStep)
    {
        if (dict.found("executeInterval"))
        {
            const double v = dict.get<double>("executeInterval");
            if (v != std::floor(v))
                dict.fatal("executeInterval", "executeControl timeStep counts steps: give an integer, or use "
                                              "'executeControl adjustableRunTime;' for an interval in seconds");
        }
        interval_ = dict.getOrDefaultInRange<int>("executeInterval", 1, 1, std::numeric_limits<int>::max());
    }
    else
    {
        if (!dict.found("executeInterval"))
            dict.fatal("executeInterval", "executeControl adjustableRunTime needs 'executeInterval <seconds>;'");
        interval_ = dict.getInRange<double>("executeInterval", 1e-12, 1e12);
    }
    if (dict.found("region")) dict.getChoice("region", {"none", "region0"});
    enabled_ = dict.getOrDefault<bool>("enabled", true);
}


bool ExecuteControl::wouldBeDue(const StateInfo& info) const
{
    if (!enabled_) return false;
    const std::int64_t now = mode_ == Mode::timeStep ? info.step
                                                     : static_cast<std::int64_t>(std::floor(info.time / interval_ + 1e-6));
    if (now == last_) return false;
    return mode_ != Mode::timeStep || now % static_cast<std::int64_t>(interval_) == 0;
}

bool ExecuteControl::due(const StateInfo& info, bool force)
{
    std::int64_t now;
    if (mode_ == Mode::timeStep)
        now = info.step;
    else
        now = static_cast<std::int64_t>(std::floor(info.time / interval_ + 1e-6));

    if (force)
    {
        last_ = now;
        return true;
    }
    if (now == last_) return false;
    if (mode_ == Mode::timeStep && now % static_cast<std::int64_t>(interval_) != 0) return false;
    last_ = now;
    return true;
}


namespace
{

//- Check the keys of a function object's dictionary; returns it
const Dictionary& checkedKeys(const Dictionary& dict, const std::vector<std::string>& typeKeys)
{
    if (dict.found("writeControl") || dict.found("writeInterval"))
        dict.fatal(dict.found("writeControl") ? "writeControl" : "writeInterval",
                   "function objects here write every sample they take: use 'executeControl' "
                   "(timeStep | adjustableRunTime) and 'executeInterval' instead");
    if (dict.found("libs"))
        dict.fatal("libs", "not needed: the function objects are built in; remove this entry");
    std::vector<std::string> allowed = ExecuteControl::commonKeys();
    allowed.insert(allowed.end(), typeKeys.begin(), typeKeys.end());
    dict.checkKeys(allowed);
    return dict;
}

} // namespace


FunctionObjectBase::FunctionObjectBase(const std::string& name, const Dictionary& dict, const SampleOutput& out,
                                       const std::vector<std::string>& typeKeys)
:   name_(name), control_(checkedKeys(dict, typeKeys)), out_(out)
{}


SampleTable& FunctionObjectBase::addTable(const std::string& fileName, std::vector<std::string> headerLines,
                                          std::vector<std::string> columnNames)
{
    tables_.push_back(std::make_unique<SampleTable>(out_, name_, fileName, std::move(headerLines),
                                                    std::move(columnNames)));
    return *tables_.back();
}


void FunctionObjectBase::write()
{
    for (auto& t : tables_) t->flush();
}


void FunctionObjectBase::print(std::ostream& os) const
{
    for (const auto& t : tables_) t->print(os);
}


int FunctionObjectBase::readPhase(const Dictionary& dict, const SolverData& d, int fallback)
{
    if (!dict.found("phase")) return fallback;
    if (d.phases.size() == 0) dict.fatal("phase", "the case has no phases");
    return d.phases.index(dict.getChoice("phase", d.phases.names()));
}


SamplingScales SamplingScales::of(const SolverData& d)
{
    SamplingScales s;
    s.h = d.schemes.h > 0.0 ? d.schemes.h : d.info.h;
    s.dx = d.schemes.dx > 0.0 ? d.schemes.dx : d.info.dx;
    if (!(s.h > 0.0) || !(s.dx > 0.0))
        throw FatalError("function objects: the smoothing length h and the particle spacing dx are unknown "
                         "(neither system/sphSchemes nor the state file gives them)");
    s.kernel = d.schemes.kernel;
    s.support = s.kernel.supportFactor() * s.h;
    return s;
}

} // namespace sph
