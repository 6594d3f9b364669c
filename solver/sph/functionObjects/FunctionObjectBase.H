/*---------------------------------------------------------------------------*\
  twoPhaseSph: FunctionObjectBase

  What every function object type shares: its name, the common keys of
  system/functions (type, executeControl, executeInterval, region, enabled;
  see FunctionObject.H), the decision whether a call of execute() samples
  (ExecuteControl), and its output tables (SampleTable). A type implements
  sample(d) and creates its tables in its constructor.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"
#include "SampleTable.H"

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

class ExecuteControl
{
public:
    enum class Mode { timeStep, adjustableRunTime };

    //- The keys every function object accepts
    static const std::vector<std::string>& commonKeys();

    //- Reads executeControl, executeInterval, region and enabled of dict
    explicit ExecuteControl(const Dictionary& dict);

    //- Whether to sample now. force: always (and remembered). Otherwise:
    //  timeStep: step is a multiple of the interval; adjustableRunTime: the
    //  time reached a new multiple of the interval (relative tolerance
    //  1e-6 of the interval). Never twice for the same step / multiple.
    bool due(const StateInfo& info, bool force);
    //- Whether due(info, false) would say yes, without remembering it
    bool wouldBeDue(const StateInfo& info) const;

    bool enabled() const { return enabled_; }
    Mode mode() const { return mode_; }
    double interval() const { return interval_; }

private:
    Mode mode_ = Mode::timeStep;
    double interval_ = 1.0;
    bool enabled_ = true;
    static constexpr std::int64_t none = std::numeric_limits<std::int64_t>::min();
    std::int64_t last_ = none;   //!< last sampled step or interval index
};


class FunctionObjectBase : public FunctionObject
{
public:
    const std::string& name() const override { return name_; }
    void execute(const SolverData& d, bool force = false) final
    {
        if (control_.due(d.info, force)) sample(d);
    }
    bool due(const StateInfo& info) const final { return control_.wouldBeDue(info); }
    void write() override;
    void print(std::ostream& os) const override;

    const ExecuteControl& control() const { return control_; }
    const std::vector<std::unique_ptr<SampleTable>>& tables() const { return tables_; }

protected:
    //- Checks the keys of dict: the common ones plus typeKeys (unknown key
    //  -> FatalError naming it); translates OpenFOAM-only keys to a hint.
    FunctionObjectBase(const std::string& name, const Dictionary& dict, const SampleOutput& out,
                       const std::vector<std::string>& typeKeys);

    //- Take one sample of the state d (time d.info.time)
    virtual void sample(const SolverData& d) = 0;

    //- Create an output table postProcessing/<name>/<t0>/<fileName>
    SampleTable& addTable(const std::string& fileName, std::vector<std::string> headerLines,
                          std::vector<std::string> columnNames);

    const SampleOutput& output() const { return out_; }

    //- The key `phase` of dict: its index in d.phases, or fallback when absent
    //  (FatalError naming the key for an unknown phase or a case without phases)
    static int readPhase(const Dictionary& dict, const SolverData& d, int fallback);

private:
    std::string name_;
    ExecuteControl control_;
    SampleOutput out_;
    std::vector<std::unique_ptr<SampleTable>> tables_;
};


//- Kernel support radius, smoothing length and particle spacing a function
//  object uses: the case's sphSchemes (d.schemes), or, where those are unset
//  (zero), the values saved in the state (d.info).
struct SamplingScales
{
    double h = 0.0, dx = 0.0, support = 0.0;
    KernelType kernel;
    static SamplingScales of(const SolverData& d);
};

} // namespace sph
