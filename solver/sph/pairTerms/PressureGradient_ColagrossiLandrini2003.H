/*---------------------------------------------------------------------------*\
  twoPhaseSph: PressureGradient_ColagrossiLandrini2003

  The momentum equation of Gong et al. (2016), eq. (10), with the pressure
  gradient of Colagrossi & Landrini (2003), eq. (4):

      du_a/dt = - sum_b m_b [ (P_a + P_b)/(rho_a rho_b) + Pi_ab ] grad_a W_ab + g

  over all neighbours whatever their phase (Pi_ab from ArtificialViscosity,
  which runs before it; the loop adds g). The pair force m_a m_b [...] grad W
  is antisymmetric, so fluid-fluid pairs cancel and the fluid's momentum
  changes only by gravity and by what the wall and body particles give it:
  that share (and its power at the walls' velocity) is added to
  SharedSums::wx, wy, wp, the Energy function object's walls.dat.

  With a background pressure chi in every phase's EOS (eq. 6) the pressures
  stay positive, which removes the tensile instability at the interface;
  the form (P_a + P_b)/(rho_a rho_b) keeps the force on a light particle
  next to a heavy one bounded (Colagrossi & Landrini 2003, section 3).

  Reference: A. Colagrossi, M. Landrini (2003), J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eqs. (4), (10).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

namespace sph
{

struct PressureGradient
{
    static constexpr bool onWalls = false;
    struct Local {};

    const double* u;
    const double* v;

    explicit PressureGradient(const SolverData& d) : u(d.un.data()), v(d.vn.data()) {}

    SPH_PAIR_INLINE void pair(const PairParticle& a, Pair& q, Local&, SharedSums& s) const
    {
        q.pTerm = (a.p + q.pb) / (a.rho * q.rb);
        q.f = q.mb * (q.pTerm + q.pi) * q.F;
        s.ax -= q.f * q.rx;
        s.ay -= q.f * q.ry;
        if (q.wall)
        {
            s.wx -= q.f * q.rx;
            s.wy -= q.f * q.ry;
            s.wp -= q.f * (q.rx * u[q.b] + q.ry * v[q.b]);
        }
    }
    SPH_PAIR_INLINE void fluid(const PairParticle&, const Local&) const {}
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
