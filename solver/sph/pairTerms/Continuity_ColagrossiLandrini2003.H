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

  Mirrored wall velocity (boundary { mirrorVelocity on; }, beyond the paper,
  issue 13): a fluid particle sees a wall neighbour b at the velocity
  mirrored through the wall's, u_b -> 2 u_w - u_a, so u_ab = 2 (u_a - u_w):
  the wall compresses an approaching particle as a fluid particle moving
  the other way would (Adami et al. 2012 use the same mirror for their
  wall; English et al. 2022's mDBC its normal part). Off (default): the
  wall's own velocity, the paper's eq. (3). Measured 2026-12-24: it raises
  the dam break's wall pressure to the measured one, but in the sloshing
  tank (faltinsen2000's model: alpha 0.01, no density diffusion) the water
  stands high next to the side walls (forced surge gauge RMS 27-49 mm
  against 8.4 mm without it; the normal part alone as bad). Not the wall's
  motion: the same tank at rest (A = 1e-6 m) shows it, the first fluid
  column at a side wall at 1.45-1.6 x its hydrostatic pressure (time mean,
  lower 0.2 m; 0.97-1.1 x without the mirror) with fewer particles, and the
  gauge 0.05 m from the wall 25 mm high (6-7 mm without). Density diffusion
  halves it (13.5 mm); a wall pressure kept >= chi, XSPH off or MLS every
  step do not help. For fixed walls of impact cases until understood
  (README, issue 13).

  Reference: A. Colagrossi, M. Landrini (2003), Numerical simulation of
  interfacial flows by smoothed particle hydrodynamics, J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eq. (3).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"
#include "WallMirrorState.H"

namespace sph
{

struct Continuity
{
    static constexpr bool onWalls = false;
    struct Local { double sum = 0.0; };

    double* drho;
    double wallExtra;   //!< 1: mirrored wall velocity (u_ab doubled for wall neighbours), 0: the paper's
    //- boundary mirrorPressure: wall pairs in a's own state (WallMirrorState.H), else null (one
    //  pointer: the two-phase loop measured 0.9 x with the state held by value)
    const WallMirrorState* mirror = nullptr;

    explicit Continuity(SolverData& d, bool mirrorWallVelocity = false, const WallMirrorState* mirrorState = nullptr)
    :   drho(d.p.drho.data()), wallExtra(mirrorWallVelocity ? 1.0 : 0.0), mirror(mirrorState) {}

    SPH_PAIR_INLINE void pair(const PairParticle& a, Pair& q, Local& l, SharedSums&) const
    {
        // (m_b/rho_b) u_ab . grad W, grad W = F r_ab; a (fluid: onWalls false) particle's
        // wall neighbour mirrored: u_ab = 2 (u_a - u_w)
        if (mirror && q.wall) mirror->apply(a, q);   // before this and every later term reads q
        const double w = q.mb / q.rb * q.F * q.urdot;
        l.sum += w;
        if (q.wall) l.sum += wallExtra * w;   // fluid pairs pay no multiply (benchmark: 5.5 % with one)
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const { drho[a.i] = a.rho * l.sum; }
    SPH_PAIR_INLINE void wall(const PairParticle& a, const Local&) const { drho[a.i] = 0.0; }
};

struct ContinuityWithWalls : Continuity
{
    static constexpr bool onWalls = true;
    //- the dynamic boundary: no mirror (its walls follow their own continuity;
    //  BoundaryTreatment refuses mirrorVelocity with it)
    explicit ContinuityWithWalls(SolverData& d) : Continuity(d, false) {}

    SPH_PAIR_INLINE void wall(const PairParticle& a, const Local& l) const { drho[a.i] = a.rho * l.sum; }
};

} // namespace sph
