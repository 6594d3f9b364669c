/*---------------------------------------------------------------------------*\
  twoPhaseSph: ViscositySwitch_ColagrossiLandrini2003

  The artificial-viscosity switch k of eq. (9) of Gong et al. (2016):

      k_a = |div u_a| / ( |div u_a| + sqrt(S_a : S_a) + 1e-4 c_a / h )

  with the velocity gradient L_a = sum_b V_b (u_b - u_a) (x) grad_a W_ab over
  all neighbours (fluid of every phase and walls, which carry their wall
  velocity), S = (L + L^T)/2 and S:S = S_ij S_ij. k -> 1 in compression or
  expansion, k -> 0 in shear, so the viscosity acts on shocks and splashes
  but not on the sloshing shear layers.

  Resolved ambiguity (lag): k^n comes from the velocity gradient of level
  n-1, summed in the previous step's pair loop. A separate gradient pass
  before the rates cost 27 % of the instructions of a step (callgrind, Zhou
  case at dx = 0.004); in one step (CFL-limited by the sound speed) the
  velocity field changes by a fraction |u| dt / h < 1 % of its variation
  over a kernel, and so does k.

  Resolved ambiguity: the paper (and Colagrossi & Landrini 2003) do not say
  which k a wall particle has; walls get k = 1 (full viscosity in the pair
  with a fluid particle approaching the wall), which is what the constant-
  coefficient option gives everywhere.

  Reference: A. Colagrossi, M. Landrini (2003), J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eq. (9).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

#include <cmath>

namespace sph
{

//- k from the velocity gradient L (components xx, xy, yx, yy) and the floor
//  1e-4 c_a / h
inline double viscositySwitch(double Lxx, double Lxy, double Lyx, double Lyy, double floor)
{
    const double div = std::abs(Lxx + Lyy);
    const double Sxy = 0.5 * (Lxy + Lyx);
    const double SS = Lxx * Lxx + Lyy * Lyy + 2.0 * Sxy * Sxy;
    return div / (div + std::sqrt(SS) + floor);
}

//- The pair term: L_a summed with the rates, k_a^{n+1} written to kNext
//  (the solver's buffer, which becomes the particles' k after the loop)
struct ViscositySwitch
{
    static constexpr bool onWalls = false;
    struct Local { double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0; };

    double floorC;
    double* kNext;

    ViscositySwitch(double h, double* next) : floorC(1e-4 / h), kNext(next) {}

    SPH_PAIR_INLINE void pair(const PairParticle&, const Pair& q, Local& l, SharedSums&) const
    {
        const double vF = q.mb / q.rb * q.F;   // L += V_b (u_b - u_a) (x) F r_ab
        l.xx -= q.uabx * vF * q.rx; l.xy -= q.uabx * vF * q.ry;
        l.yx -= q.uaby * vF * q.rx; l.yy -= q.uaby * vF * q.ry;
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const
    {
        kNext[a.i] = viscositySwitch(l.xx, l.xy, l.yx, l.yy, floorC * a.c);
    }
    SPH_PAIR_INLINE void wall(const PairParticle& a, const Local&) const { kNext[a.i] = 1.0; }
};

} // namespace sph
