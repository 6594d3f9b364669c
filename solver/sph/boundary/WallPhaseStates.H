/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallPhaseStates

  Two-phase walls: a wall particle seen by a fluid particle of phase k
  carries phase k's state, derived from the wall pressure P_B (given by the
  boundary treatment: eq. 15, or the wall's own continuity equation and EOS
  for the dynamic boundary) through phase k's equation of state:

      rho_B^k = rho0_k [1 + (P_B - chi)/B_k]^(1/gamma_k),   c_B^k = c_k(rho_B^k),
      m_B^k   = V_B rho0_k,   V_B = m_B / rho0_(B's own phase)  (= dx^2)

  so that in the pair terms of a fluid particle a of phase k (continuity
  m_B/rho_B, pressure gradient (P_a + P_B)/(rho_a rho_B) m_B, artificial
  viscosity with the pair means of c and rho) the wall looks like a particle
  of a's own phase at the wall's pressure: an air particle next to a wall is
  not dragged by a water-density wall (the viscous term's mean density would
  be ~ 500 kg/m^3 instead of ~ 1) and sees the air's sound speed.

  The wall pressure P_B is the wall particle's one pressure, or, where the
  boundary treatment gives each phase its own (pressureInterpolation with
  perPhase on: SolverData::wallPhasePressure), phase k's.

  Only cases with fluid particles of more than one phase fill these
  (SolverData::wallPhases > 1); a single-phase case - also one whose
  phaseProperties lists air without air particles - never looks them up
  (no cost, bitwise unchanged).
  Layout: wallPhaseIndex(b, k, nPhases) (SolverData.H) for wall particle index b (entries of fluid
  particles are unused).
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

namespace sph
{

//- Fill SolverData::wallRho, wallC, wallM, wallP from the wall pressures
//  (P.p, or each phase's SolverData::wallPhasePressure where given)
void updateWallPhaseStates(SolverData& d);

} // namespace sph
