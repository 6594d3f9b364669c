/*---------------------------------------------------------------------------*\
  twoPhaseSph: Continuity_ColagrossiLandrini2003

  The continuity equation of Gong et al. (2016), eq. (3), in the form of
  Colagrossi & Landrini (2003) that holds across a density jump:

      drho_a/dt = rho_a sum_b (m_b / rho_b) u_ab . grad_a W_ab

  over all neighbours whatever their phase (a wall particle appears in the
  phase of a, WallPhaseStatesTerm, when the fluid has several phases).

  Continuity           fluid particles only; a wall particle's density is
                       set by the boundary treatment (drho = 0).
  ContinuityWithWalls  wall particles follow it too: the dynamic boundary of
                       Gomez-Gesteira & Dalrymple (2004), whose wall particles
                       sum over all their neighbours with their own m and rho.

  Reference: A. Colagrossi, M. Landrini (2003), Numerical simulation of
  interfacial flows by smoothed particle hydrodynamics, J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eq. (3).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

namespace sph
{

struct Continuity
{
    static constexpr bool onWalls = false;
    struct Local { double sum = 0.0; };

    double* drho;

    explicit Continuity(SolverData& d) : drho(d.p.drho.data()) {}

    SPH_PAIR_INLINE void pair(const PairParticle&, const Pair& q, Local& l, SharedSums&) const
    {
        l.sum += q.mb / q.rb * q.F * q.urdot;   // (m_b/rho_b) u_ab . grad W, grad W = F r_ab
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const { drho[a.i] = a.rho * l.sum; }
    SPH_PAIR_INLINE void wall(const PairParticle& a, const Local&) const { drho[a.i] = 0.0; }
};

struct ContinuityWithWalls : Continuity
{
    static constexpr bool onWalls = true;
    using Continuity::Continuity;

    SPH_PAIR_INLINE void wall(const PairParticle& a, const Local& l) const { drho[a.i] = a.rho * l.sum; }
};

} // namespace sph
