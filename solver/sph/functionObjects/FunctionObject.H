/*---------------------------------------------------------------------------*\
  twoPhaseSph: FunctionObject

  Run-time post-processing, as OpenFOAM's function objects: each entry of
  system/functions is a sub-dictionary with `type <name>;` and its
  coefficients. The solver calls execute() after every time step (each
  object decides from its own executeControl whether to sample) and write()
  at every write time (flush files). The same objects serve probeParticles,
  which executes them on saved time directories.

  Output goes to postProcessing/<functionName>/<startTime>/<file> in
  OpenFOAM's layout (PostProcessingFile), or, with
  FunctionObjectOptions::toStdout (probeParticles -stdout), is kept in
  memory and printed by FunctionObjectList::print() in the same format.

  system/functions:

      FoamFile { version 2.0; format ascii; class dictionary; object functions; }

      wallPressure                      // function name: postProcessing/wallPressure
      {
          type            probes;       // probes waveGauges energy extremes interface
                                        // cavity forces
          executeControl  adjustableRunTime;   // or timeStep (default)
          executeInterval 1e-3;         // seconds (adjustableRunTime) or steps
                                        // (timeStep); default 1
          fields          (p);
          probeLocations  ((0 0.2));
          wallProbes      on;
      }

  Keys of every function object (each type adds its own, see its header):
      type              probes | waveGauges | energy | extremes | interface | cavity | forces
      executeControl    timeStep (default) | adjustableRunTime
      executeInterval   steps (integer >= 1) for timeStep, seconds for
                        adjustableRunTime; default 1 (every step). With
                        adjustableRunTime the object samples at the first
                        step that reaches each multiple of the interval (the
                        solver does not shorten its time step for sampling).
      region            none (accepted for OpenFOAM compatibility; a single
                        region) or region0
      enabled           on (default) | off
  Unknown keys are errors; OpenFOAM's writeControl/writeInterval/libs get
  a message saying what to use instead.

  The registration table of the types is explicit, in FunctionObjectList.C.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "SolverData.H"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

class FunctionObject
{
public:
    virtual ~FunctionObject() = default;
    virtual const std::string& name() const = 0;
    //- Sample the current state (time d.info.time). force = true ignores the
    //  object's executeControl (probeParticles on saved times).
    virtual void execute(const SolverData& d, bool force = false) = 0;
    //- Whether execute(d) would sample now (no side effect: a parallel run
    //  gathers the state only then)
    virtual bool due(const StateInfo&) const { return true; }
    //- Flush output (write times, end of run)
    virtual void write() {}
    //- Print the buffered samples (toStdout mode) to os; nothing otherwise
    virtual void print(std::ostream& os) const {}
    //- Wall patches whose load the solver must compute for this object
    //  (SphSolver::requestPatchLoads; forces on `patches`)
    virtual std::vector<std::string> loadedPatches() const { return {}; }
};

//- How a FunctionObjectList is built
struct FunctionObjectOptions
{
    //- Keep the samples in memory for print() instead of writing
    //  postProcessing files (probeParticles -stdout)
    bool toStdout = false;
    //- Build only the entry of this name (probeParticles -func); "" = all
    std::string only;
    //- A post-processing utility's name (probeParticles): its files say so and
    //  it does not overwrite the solver's files (PostProcessingFile) unless overwrite
    std::string writer;
    bool overwrite = false;
};

class FunctionObjectList
{
    std::vector<std::unique_ptr<FunctionObject>> objects_;

public:
    //- Read system/functions (absent file: no function objects).
    //  startTime names the postProcessing/<name>/<startTime> directory.
    static FunctionObjectList read(const std::filesystem::path& caseDir, const SolverData& d,
                                   double startTime, const FunctionObjectOptions& opts = {});
    //- From an already-read dictionary (tests, probeParticles -dict)
    static FunctionObjectList fromDictionary(const Dictionary& functions, const std::filesystem::path& caseDir,
                                             const SolverData& d, double startTime,
                                             const FunctionObjectOptions& opts = {});

    //- Valid `type` names
    static const std::vector<std::string>& typeNames();

    void execute(const SolverData& d, bool force = false) { for (auto& f : objects_) f->execute(d, force); }
    //- Whether an object would sample now
    bool due(const StateInfo& info) const
    {
        return std::any_of(objects_.begin(), objects_.end(), [&](const auto& f) { return f->due(info); });
    }
    void write() { for (auto& f : objects_) f->write(); }
    //- Print every object's buffered samples (toStdout mode)
    void print(std::ostream& os) const { for (const auto& f : objects_) f->print(os); }
    //- The union of the objects' loadedPatches, in order of first mention
    std::vector<std::string> loadedPatches() const
    {
        std::vector<std::string> all;
        for (const auto& f : objects_)
            for (const auto& p : f->loadedPatches())
                if (std::find(all.begin(), all.end(), p) == all.end()) all.push_back(p);
        return all;
    }
    std::size_t size() const { return objects_.size(); }
    bool empty() const { return objects_.empty(); }
    FunctionObject& operator[](std::size_t i) { return *objects_[i]; }
    //- Append an object (the list owns it)
    void add(std::unique_ptr<FunctionObject> f) { objects_.push_back(std::move(f)); }
};

} // namespace sph
