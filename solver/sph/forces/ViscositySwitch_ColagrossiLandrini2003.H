/*---------------------------------------------------------------------------*\
  twoPhaseSph: ViscositySwitch_ColagrossiLandrini2003

  The artificial-viscosity switch k of eq. (9) of Gong et al. (2016):

      k_a = |div u_a| / ( |div u_a| + sqrt(S_a : S_a) + 1e-4 c_a / h )

  with the velocity gradient L_a = sum_b V_b (u_b - u_a) (x) grad_a W_ab over
  all neighbours (fluid of every phase and walls, which carry their wall
  velocity), S = (L + L^T)/2 and S:S = S_ij S_ij. k -> 1 in compression or
  expansion, k -> 0 in shear, so the viscosity acts on shocks and splashes
  but not on the sloshing shear layers.

  Resolved ambiguity: the paper (and Colagrossi & Landrini 2003) do not say
  which k a wall particle has; walls get k = 1 (full viscosity in the pair
  with a fluid particle approaching the wall), which is what the constant-
  coefficient option gives everywhere.

  Reference: A. Colagrossi, M. Landrini (2003), J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eq. (9).
\*---------------------------------------------------------------------------*/
#pragma once


#include <cmath>

namespace sph
{

//- k from the velocity gradient L (components xx, xy, yx, yy) and the floor
//  1e-4 c_a / h. The gradient itself is accumulated in the pair loop of
//  WcsphForces_ColagrossiLandrini2003.H (one pass for rates and switch).
inline double viscositySwitch(double Lxx, double Lxy, double Lyx, double Lyy, double floor)
{
    const double div = std::abs(Lxx + Lyy);
    const double Sxy = 0.5 * (Lxy + Lyx);
    const double SS = Lxx * Lxx + Lyy * Lyy + 2.0 * Sxy * Sxy;
    return div / (div + std::sqrt(SS) + floor);
}

} // namespace sph
