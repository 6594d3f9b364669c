/*---------------------------------------------------------------------------*\
  twoPhaseSph: ExtrapolationBoundary_Adami2012

  The generalized wall boundary condition of Adami, Hu & Adams (2012), its
  eq. (27): every wall particle w (all layers, bodies included) takes the
  pressure of the fluid in its kernel support, Shepard-averaged and carried
  hydrostatically to the wall particle with the wall's own acceleration,

      p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,

  r_wf = r_w - r_f, over the fluid particles f within 2h of w (every phase:
  pressure is continuous across a water-air interface), and its density
  from the equation of state of its own phase, rho_w = rho(p_w) (in a
  two-phase case each phase then sees the wall in its own state,
  WallPhaseStates.H). No segments or normals are needed. A wall particle
  with no fluid in its support gets p = chi and rho = rho0.

  Why beside the paper's eq. (15): the paper's wall hands back only the
  pressure the fluid already has at up to 3h from the wall, averaged over a
  sensor 4h long; here each wall particle sees the fluid within its own
  kernel support, so a local rise of pressure at the wall (an impact)
  reaches the wall particles where it happens (issue 13).

  Resolved ambiguities:
  - The fluid's level-n density rho_f (SolverData::rhon) and pressure are
    used, as the pair loop uses them.
  - a_w is the wall particle's prescribed acceleration (P.ax, P.ay: zero
    for fixed walls; the tank's for a moving tank; a body's for bodies).
  - Adami et al. also extrapolate the wall velocity for the viscous terms
    (no-slip); that is not done here (the wall moves with its prescribed
    velocity as in the other treatments; issue 13 item 3 is separate).

  Reference: S. Adami, X.Y. Hu, N.A. Adams (2012), A generalized wall
  boundary condition for smoothed particle hydrodynamics, J. Comput. Phys.
  231, 7057-7075, eq. (27).
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryTreatment.H"

#include <cstdint>
#include <vector>

namespace sph
{

class ExtrapolationBoundary_Adami2012 : public BoundaryTreatment
{
    std::vector<std::int64_t> wallIds_;   //!< ids of all wall and body particles

public:
    static constexpr const char* typeName = "Adami2012";
    static std::vector<std::string> coefficientKeys() { return {}; }
    explicit ExtrapolationBoundary_Adami2012(const Dictionary&) {}

    std::string name() const override { return typeName; }
    void init(SolverData& d) override;
    void updateWalls(SolverData& d) override;
    bool wallsIntegrateDensity() const override { return false; }
};

} // namespace sph
