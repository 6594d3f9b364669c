/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallPhaseStatesTerm

  With fluid of more than one phase, a wall or body particle b appears to a
  fluid particle a in a's phase: its density, sound speed and mass in the
  pair are those of phase k = phase(a) at the wall's pressure for phase k
  (WallPhaseStates.H, filled by the solver after the boundary treatment).
  It runs first and changes the pair's m_b, rho_b, c_b, P_b for every term after
  it (continuity, pressure gradient, viscosities). A single-phase case does
  not select it: no look-up, bitwise unchanged.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

namespace sph
{

struct WallPhaseStatesTerm
{
    static constexpr bool onWalls = false;   // a wall particle's own sums use its own state
    struct Local {};

    std::size_t nPhases;
    const double* rho;
    const double* c;
    const double* m;
    const double* p;

    explicit WallPhaseStatesTerm(const SolverData& d)
    :   nPhases(d.wallPhases), rho(d.wallRho.data()), c(d.wallC.data()), m(d.wallM.data()),
        p(d.wallP.data())
    {}

    SPH_PAIR_INLINE void pair(const PairParticle& a, Pair& q, Local&, SharedSums&) const
    {
        if (q.wall)
        {
            const std::size_t i = wallPhaseIndex(q.b, static_cast<std::size_t>(a.phase), nPhases);
            q.mb = m[i]; q.rb = rho[i]; q.cb = c[i]; q.pb = p[i];
        }
    }
    SPH_PAIR_INLINE void fluid(const PairParticle&, const Local&) const {}
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
