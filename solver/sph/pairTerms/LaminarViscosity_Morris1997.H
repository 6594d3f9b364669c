/*---------------------------------------------------------------------------*\
  twoPhaseSph: LaminarViscosity_Morris1997

  Laminar viscosity for phases with nu > 0 (constant/phaseProperties), the
  SPH Laplacian of Morris, Fox & Zhu (1997):

      du_a/dt += sum_b m_b (mu_a + mu_b)/(rho_a rho_b) r_ab . grad_a W_ab
                 / (r_ab^2 + eta^2) u_ab

  with mu = rho nu of each particle's phase and eta^2 = eta h^2 (eta = 0.01,
  as the artificial viscosity's: it only keeps r = 0 finite); selected by
  `laminarViscosity { type Morris1997; eta 0.01; }` of system/sphSchemes
  (the default; summed only when a phase has nu > 0). (mu_a + mu_b)/(rho_a rho_b) =
  nu_a / rho_b + nu_b / rho_a. A wall or body particle takes the fluid
  particle's nu: no slip at the wall's velocity. Symmetric in a and b, so
  momentum is conserved; it gives nu grad^2 u on a regular lattice
  (tests/unit/SolverTest.C). It leaves its coefficient in the pair (q.lam)
  for the bodies' share and runs before the pressure gradient: the sums of
  a_a take the laminar part first (the order of the fused loop it replaced).

  Reference: J.P. Morris, P.J. Fox, Y. Zhu (1997), Modeling low Reynolds
  number incompressible flows using SPH, J. Comput. Phys. 136, 214-226.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"
#include "SelectionTable.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct LaminarViscosity
{
    //- `laminarViscosity { type Morris1997; ... }` (its defaults here only)
    struct Coefficients
    {
        static constexpr const char* typeName = "Morris1997";
        static std::vector<std::string> coefficientKeys() { return {"eta"}; }

        double eta = 0.01;          //!< eta^2 = eta h^2

        Coefficients() = default;
        explicit Coefficients(const Dictionary& coeffs);
    };
    //- The laminar-viscosity family, one line per type (LaminarViscosity_Morris1997.C)
    using Table = SelectionTable<Coefficients, const Dictionary&>;
    static const Table& table();
    //- The model of system/sphSchemes (Morris1997 if it has no laminarViscosity)
    static std::unique_ptr<Coefficients> New(const Dictionary& sphSchemes);

    static constexpr bool onWalls = false;
    struct Local { double nua = 0.0; };

    double eta2;
    const std::vector<Phase>* phases;
    const std::int32_t* phase;
    const std::uint8_t* kind;
    const double* u;
    const double* v;
    double wallFactor;   //!< 2: boundary { noSlip on; } (u_ab = 2 (u_a - u_w) for wall pairs), 1: off

    LaminarViscosity(const SolverData& d, double h, const Coefficients& c, bool noSlipWalls = false)
    :   eta2(c.eta * h * h), phases(&d.phases.phases()), phase(d.p.phase.data()),
        kind(d.p.kind.data()), u(d.un.data()), v(d.vn.data()), wallFactor(noSlipWalls ? 2.0 : 1.0)
    {}

    SPH_PAIR_INLINE Local start(const PairParticle& a) const { return {(*phases)[a.phase].nu}; }

    SPH_PAIR_INLINE void pair(const PairParticle& a, Pair& q, Local& l, SharedSums& s) const
    {
        const double nub = isFluidKind(kind[q.b]) ? (*phases)[phase[q.b]].nu : l.nua;
        q.lam = q.mb * (l.nua / q.rb + nub / a.rho) * q.F * q.r2 / (q.r2 + eta2);
        if (q.wall) q.lam *= wallFactor;   // the mirrored wall velocity (noSlip on)
        s.ax += q.lam * q.uabx;
        s.ay += q.lam * q.uaby;
        if (q.wall)
        {
            s.wx += q.lam * q.uabx;
            s.wy += q.lam * q.uaby;
            s.wp += q.lam * (q.uabx * u[q.b] + q.uaby * v[q.b]);
        }
    }
    SPH_PAIR_INLINE void fluid(const PairParticle&, const Local&) const {}
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
