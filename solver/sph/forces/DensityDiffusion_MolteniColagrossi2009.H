/*---------------------------------------------------------------------------*\
  twoPhaseSph: DensityDiffusion_MolteniColagrossi2009

  Density diffusion in the continuity equation (delta-SPH), an option beyond
  Gong et al. (2016), who name it as the better substitute for XSPH, MLS
  re-initialisation and artificial viscosity (their discussion of Fig. 11,
  citing Marrone et al. 2011):

      drho_a/dt += delta h c0_a sum_b V_b psi_ba . grad_a W_ab
      psi_ba     = 2 [ (rho_b - rho_a) - rho^H_ba ] (r_b - r_a) / |r_ab|^2

  which with grad_a W_ab = F r_ab is  -2 delta h c0 sum_b V_b F (rho_b - rho_a - rho^H_ba).

  rho^H_ba = rho0 g.(r_b - r_a) / c0^2 is the hydrostatic density difference
  (linearised EOS; Fourtakas et al. 2019): without it the diffusion drives a
  still column towards uniform density and lets it sink. Sums run over
  fluid neighbours of the same phase only: diffusing across a water-air
  interface would smear the 1000:1 density jump; walls are excluded.

  It damps the high-frequency pressure noise of the weakly compressible
  model (the checkerboard pressures in violent flows) at the cost of one
  more term in the pair loop.

  References: D. Molteni, A. Colagrossi (2009), A simple procedure to improve
  the pressure evaluation in hydrodynamic context using the SPH, Comput.
  Phys. Commun. 180, 861-872; M. Antuono, A. Colagrossi, S. Marrone, D.
  Molteni (2010), Comput. Phys. Commun. 181, 532-549; G. Fourtakas, R.
  Vacondio, J. Dominguez, B. Rogers (2019), Comput. Fluids 190, 346-361.
\*---------------------------------------------------------------------------*/
#pragma once

namespace sph
{

//- The pair term sum_b V_b F (rho_b - rho_a - rho^H_ba) is accumulated in
//  the pair loop (WcsphForces_ColagrossiLandrini2003.H); this turns it into
//  the density rate.
inline double densityDiffusionRate(double sum, double delta, double h, double c0)
{
    return -2.0 * delta * h * c0 * sum;
}

} // namespace sph
