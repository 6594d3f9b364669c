/*---------------------------------------------------------------------------*\
  twoPhaseSph: Cavity

  Air cavities: regions of the light phase enclosed by the liquid (or by
  the liquid and a wall or body), cut off from the atmosphere, with their
  volume, mean pressure and centroid over time, like the closed cavity
  behind the wedge of Gong et al. (2016), Figs. 16-17 (pressure and volume
  change of the cavity after its closure), or the air pocket trapped by the
  plunging wave of the two-phase dam break.

      cavity
      {
          type            cavity;
          phase           air;          // default: the lightest phase (smallest rho0)
          openAbove       0.55;         // [m]; default: the topmost air particle's y - 2h
          minParticles    3;            // default 3
          maxCavities     4;            // default 4
          executeControl  adjustableRunTime;
          executeInterval 0.001;
      }

  Definition
  - Clusters: two particles of the phase are connected when their distance
    is below the kernel support 2h (where they see each other in the SPH
    sums); a cluster is a connected component (union-find over a cell
    list: O(N) per sample). Whatever lies between two clusters (water, a
    wall, a body) separates them only where the air particles on its two
    sides are at least 2h apart: with h = 1.3 dx a water wall of two
    particle layers separates (gap 3 dx >= 2.6 dx), one layer does not
    (gap 2 dx), so a film one particle thick does not close a cavity.
  - Open or closed: a cluster is open (part of the atmosphere) when one of
    its particles lies at y >= openAbove. The default height is the
    topmost particle of the phase minus 2h: a cluster that reaches the top
    layer of the air is open. In a closed tank filled with air that layer
    is the air under the lid, in a wedge case with an air box over the
    water it is the box's upper boundary (the atmosphere). Air reaching the
    top is open even where the liquid splits the atmosphere into pieces
    (water touching the lid of a sloshing tank). Other clusters are closed
    cavities; what encloses them (water only, water and the tank bottom,
    water and the wedge) does not matter, so there is no `liquid` key: the
    definition needs only the phase that forms the cavities.
    Give openAbove where the default does not fit: a case whose air is only
    in bubbles (no atmosphere: the default would call the topmost bubble
    open), or an open air box from whose top a few particles may drift away
    (the height is then taken at the stray particles).
  - Noise: clusters of fewer than minParticles particles (single air
    particles dragged into the water) are neither cavities nor used for the
    default openAbove.

  Output, per sample: postProcessing/<name>/<startTime>/cavity.dat with the
  columns cavities (number of closed cavities), volume (their total volume),
  then for the largest maxCavities cavities, largest first:
  volume_<k> [m^2 per metre of depth] (sum of particle volumes m/rho),
  p_<k> [Pa] (volume-weighted mean sum V p / sum V), x_<k> y_<k> [m]
  (volume-weighted centroid); nan where there are fewer cavities. A cavity
  keeps its column only as long as its rank by volume does: when the
  wedge's jet splits the cavity into two, the larger part stays cavity 1
  (the total volume column follows the air through the split).

  Cost: a private neighbour search over the phase (ParticleSubsetSearch)
  and one pass over its pairs, O(N): 11-14 ms per sample for 46,000 air
  particles on one thread (three runs of a dx = 0.01 lattice of the Zhou
  tank, December 2026), half a solver step of the paper's two-phase case
  (23 ms on one thread). Sample every millisecond or so (about 1000 of
  its steps), not every step.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"
#include "ParticleSubsetSearch.H"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{

class Cavity : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "cavity";

    //- One closed cavity of a sample
    struct Region
    {
        double volume = 0.0;        //!< sum of m/rho [m^2]
        double meanPressure = 0.0;  //!< sum V p / sum V [Pa]
        Vector2 centroid{0.0, 0.0}; //!< sum V r / sum V [m]
        std::size_t nParticles = 0;
    };

    Cavity(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    //- The closed cavities of the last sample, largest volume first (all of
    //  them, not only the maxCavities written)
    const std::vector<Region>& cavities() const { return cavities_; }

    //- The height above which a particle made its cluster open in the last
    //  sample (openAbove, or the default from the topmost air particle;
    //  +infinity when there was no cluster of minParticles particles)
    double openHeight() const { return openHeight_; }

protected:
    void sample(const SolverData& d) override;

private:
    int phase_ = 0;
    bool fixedOpenAbove_ = false;
    double openAbove_ = 0.0;
    std::size_t minParticles_ = 3;
    std::size_t maxCavities_ = 4;
    SampleTable* table_ = nullptr;
    ParticleSubsetSearch search_;
    std::vector<std::uint32_t> parent_, size_;   //!< union-find over the search's members
    std::vector<Region> cavities_;
    double openHeight_ = 0.0;

    //- The sample's row: count, total volume, then volume, pressure and
    //  centroid of the largest maxCavities (nan where fewer)
    void writeRow(double time) const;
};

} // namespace sph
