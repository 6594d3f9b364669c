/*---------------------------------------------------------------------------*\
  twoPhaseSph: DensityReinitialisation

  Periodic re-initialisation of the fluid densities, chosen by
  `densityReinitialisation { type ...; }` in system/sphSchemes from the
  table in DensityReinitialisation.C, one line per method:

  - MLS    MlsReinit_ColagrossiLandrini2003.H (default: the paper's, every 20 steps)
  - none   NoReinitialisation (below)
  - lightPhaseSummation  LightPhaseSummation_Rezavand2020.H (the air's density by
           summation every step, MLS for the water)

  Each method reads its own coefficients from that dictionary. Called by
  the solver after a step (the stage, not a pair term); a method may also
  have the step's pair loop sum for it (pairLoopCounts, afterPairRates).
\*---------------------------------------------------------------------------*/
#pragma once

#include "SelectionTable.H"
#include "SolverData.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct LightPhaseCounts;   // LightPhaseCount_Rezavand2020.H

class DensityReinitialisation
{
public:
    using Table = SelectionTable<DensityReinitialisation, const Dictionary&>;
    //- type -> constructor, one line per method (DensityReinitialisation.C)
    static const Table& table();
    //- The method of system/sphSchemes (the default if none is given)
    static std::unique_ptr<DensityReinitialisation> New(const Dictionary& sphSchemes);

    virtual ~DensityReinitialisation() = default;
    virtual std::string name() const = 0;
    //- Whether to re-initialise after the step that made d.info.step
    virtual bool due(std::int64_t step) const = 0;
    //- Re-initialise the fluid densities (the particles are sorted by cell)
    virtual void apply(SolverData& d) = 0;
    //- One line for the log
    virtual std::string describe() const { return name(); }
    //- A method that sums in the step's pair loop: the counts that loop is to
    //  fill, sized for d (null: none; the default)
    virtual LightPhaseCounts* pairLoopCounts(const SolverData&) { return nullptr; }
    //- After the step's pair loop has filled pairLoopCounts, before the update
    virtual void afterPairRates(SolverData&) {}
};

//- No re-initialisation
class NoReinitialisation : public DensityReinitialisation
{
public:
    static constexpr const char* typeName = "none";
    static std::vector<std::string> coefficientKeys() { return {}; }
    explicit NoReinitialisation(const Dictionary&) {}

    std::string name() const override { return typeName; }
    bool due(std::int64_t) const override { return false; }
    void apply(SolverData&) override {}
};

} // namespace sph
