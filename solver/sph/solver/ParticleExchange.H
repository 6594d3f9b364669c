/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParticleExchange

  The particles a rank of a parallel run holds (issue 16), renewed after
  every step (SphSolver::postSolve) and at the start:

  1. Migration: every fluid particle of this rank whose position now lies in
     another rank's box (Decomposition) moves to that rank.
  2. Halos: every fluid particle of this rank within `depth` of another
     rank's box is copied to it (layer SolverData::haloLayer); the copies of
     the previous step are dropped first.

  Wall and body particles are on every rank (replicated): they are few, they
  move by prescribed laws or with the bodies, whose loads are summed over the
  ranks, and the treatments' set-up (the guard's segment reaches, the
  pressure-interpolation sensors, a body's inertia) needs the whole wall.

  The depth is the kernel support plus the boundary treatment's fluid reach
  (BoundaryTreatment::fluidReach): the pair sums of a rank's own particles
  then see every neighbour, and the walls next to them every fluid particle
  that sets their pressure. With the cells' particles in id order
  (SolverData::canonicalOrder) every sum over a particle's neighbours runs in
  the same order on every decomposition: a run's particles then evolve
  bitwise alike on any number of ranks, except through the sums over all
  particles (loads on bodies: their order of addition changes).

  Messages: two all-to-all exchanges of packed particles (ParticleBuffer.H),
  received in rank order (deterministic).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Decomposition.H"
#include "SolverData.H"

namespace sph
{

//- Migrate and renew the halos (the particle arrays change; the caller
//  resizes its per-particle scratch)
void exchangeParticles(SolverData& d, const Decomposition& dec, double depth);

//- The distance from (x, y) to box b (0 inside)
double distanceToBox(const Subdomain& b, double x, double y);

} // namespace sph
