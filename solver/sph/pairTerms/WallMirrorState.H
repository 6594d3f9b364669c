/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallMirrorState

  boundary { mirrorPressure on; } (beyond the paper, issue 13): a fluid
  particle a sees each wall or body neighbour b in a's own state carried to
  b, as the mirror image of a would be:

      P_b = P_a + rho_a (g - a_w) . (r_b - r_a),   rho_b = rho_a,   c_b = c_a

  (m_b stays the wall particle's rest mass, so m_b / rho_b is its volume for
  both continuity and the pressure gradient). The wall's own written and
  probed pressure stays the boundary treatment's (it is the sensor's and the
  guard's); only the pairs change. With several phases it runs after
  WallPhaseStatesTerm, so the mass is the phase's: each phase sees its own
  mirror.

  Why: with mirrorVelocity the wall part of continuity counts u_ab twice,
  2 (u_a - u_w). The wall part of a's internal-energy rate is then
  2 m_a P_a / (rho_a rho_b) (u_a - u_w) . grad W per wall neighbour, the
  pressure force's power -m_a m_b (P_a + P_b) / (rho_a rho_b) (u_a - u_w) .
  grad W: the two cancel only if P_b = P_a (the mirror particle's pressure;
  the carry adds the hydrostatic part a resting fluid needs). With a
  treatment's own P_b (eq. 15, Adami2012, mDBC) the difference pumps energy
  into the fluid next to walls: the still Faltinsen tank (A = 1e-6 m, mDBC +
  mirrorVelocity) read its gauge 19-33 mm high (9 mm without the mirror),
  with mirrorPressure 9.7 mm; the forced surge correlates 0.94 (0.72-0.82).
  Measured 2026-12-25, README "A mirrored pressure".

  Applied by Continuity (the first term after WallPhaseStatesTerm, so every
  later term sees it) as a run-time branch on wall pairs: a pair term of its
  own would double the pair loop's instantiations.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

namespace sph
{

struct WallMirrorState
{
    double gx = 0.0, gy = 0.0;
    const double* ax = nullptr;   //!< the wall particles' prescribed accelerations a_w
    const double* ay = nullptr;

    explicit WallMirrorState(const SolverData& d)
    :   gx(d.g[0]), gy(d.g[1]), ax(d.p.ax.data()), ay(d.p.ay.data())
    {}

    //- wall pair q of fluid particle a
    SPH_PAIR_INLINE void apply(const PairParticle& a, Pair& q) const
    {
        // r_b - r_a = -r_ab
        q.pb = a.p - a.rho * ((gx - ax[q.b]) * q.rx + (gy - ay[q.b]) * q.ry);
        q.rb = a.rho;
        q.cb = a.c;
    }
};

} // namespace sph
