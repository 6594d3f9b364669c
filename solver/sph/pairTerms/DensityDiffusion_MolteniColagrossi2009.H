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

#include "PairLoop.H"
#include "SelectionTable.H"

#include <memory>
#include <vector>

namespace sph
{

struct DensityDiffusion
{
    //- `densityDiffusion { type MolteniColagrossi2009; ... }` (its defaults here only)
    struct Coefficients
    {
        static constexpr const char* typeName = "MolteniColagrossi2009";
        static std::vector<std::string> coefficientKeys() { return {"delta", "hydrostaticCorrection"}; }

        double delta = 0.1;         //!< Antuono et al. (2010)'s value, [0, 1]
        bool hydrostatic = true;    //!< subtract rho^H_ba (Fourtakas et al. 2019)

        Coefficients() = default;
        explicit Coefficients(const Dictionary& coeffs);
    };
    //- The density-diffusion family: none | MolteniColagrossi2009 (a null
    //  model is none), one line per type (DensityDiffusion_MolteniColagrossi2009.C)
    using Table = SelectionTable<Coefficients, const Dictionary&>;
    static const Table& table();
    //- The model of system/sphSchemes (none if no densityDiffusion)
    static std::unique_ptr<Coefficients> New(const Dictionary& sphSchemes);

    static constexpr bool onWalls = false;
    //- rhoH: hydrostatic density difference per unit g.(r_b - r_a), rho0 / c0^2
    struct Local { double sum = 0.0, rhoH = 0.0; };

    double h, delta, gx, gy;
    bool hydrostatic;
    const std::vector<Phase>* phases;
    const std::int32_t* phase;
    const std::uint8_t* kind;
    double* drho;

    DensityDiffusion(SolverData& d, double hh, const Coefficients& c)
    :   h(hh), delta(c.delta), gx(d.g[0]), gy(d.g[1]),
        hydrostatic(c.hydrostatic), phases(&d.phases.phases()),
        phase(d.p.phase.data()), kind(d.p.kind.data()), drho(d.p.drho.data())
    {}

    SPH_PAIR_INLINE Local start(const PairParticle& a) const
    {
        const Phase& ph = (*phases)[a.phase];
        return {0.0, hydrostatic ? ph.rho0 / (ph.c0 * ph.c0) : 0.0};
    }
    SPH_PAIR_INLINE void pair(const PairParticle& a, const Pair& q, Local& l, SharedSums&) const
    {
        if (isFluidKind(kind[q.b]) && phase[q.b] == a.phase)
        {
            const double rH = l.rhoH * (gx * (-q.rx) + gy * (-q.ry));   // g.(r_b - r_a)
            l.sum += q.mb / q.rb * q.F * (q.rb - a.rho - rH);
        }
    }
    //- after Continuity's: adds to the density rate
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const
    {
        drho[a.i] += -2.0 * delta * h * (*phases)[a.phase].c0 * l.sum;
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
