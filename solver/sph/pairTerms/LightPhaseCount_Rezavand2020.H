/*---------------------------------------------------------------------------*\
  twoPhaseSph: LightPhaseCount_Rezavand2020

  The kernel count of the light phase's summation density
  (LightPhaseSummation_Rezavand2020.H) summed inside the step's pair loop:

      sigma_a = sum_b W_ab   (every neighbour: both phases and the walls, a included)

  for the fluid particles of the summed phases, on the positions of the
  step (level n). Selected with `densityReinitialisation { type
  lightPhaseSummation; fused yes; }`; the method then sets rho_a^n =
  rho0 sigma_a / sigma_0 after the loop, before the update of eq. (11).
  Why in the loop: the separate pass after the step costs a second cell
  build and neighbour search (+29 % per step, measured in the benchmark's
  dam break); here the pair geometry is already computed and W shares the
  kernel's q with grad W.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

#include <cstdint>
#include <vector>

namespace sph
{

//- What the loop fills: per phase index whether it is counted, per particle its count
struct LightPhaseCounts
{
    std::vector<std::uint8_t> onPhase;
    std::vector<double> sigma;
};

template<class Kernel>
struct LightPhaseCount
{
    static constexpr bool onWalls = false;
    struct Local { bool on = false; double s = 0.0; };

    Kernel K;
    const std::uint8_t* onPhase;
    double* sigma;

    LightPhaseCount(const Kernel& k, LightPhaseCounts& c) : K(k), onPhase(c.onPhase.data()), sigma(c.sigma.data()) {}

    SPH_PAIR_INLINE Local start(const PairParticle& a) const
    {
        return Local{onPhase[static_cast<std::size_t>(a.phase)] != 0, 0.0};
    }
    SPH_PAIR_INLINE void pair(const PairParticle&, const Pair& q, Local& l, SharedSums&) const
    {
        if (l.on) l.s += K.W(q.r);
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const
    {
        if (l.on) sigma[a.i] = l.s + K.W(0.0);   // the loop skips b = a
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
