/*---------------------------------------------------------------------------*\
  twoPhaseSph: ArtificialViscosity_Monaghan1992

  The artificial viscosity of Gong et al. (2016), eqs. (7)-(8), with the
  switch k of eq. (9) (ViscositySwitch_ColagrossiLandrini2003.H):

      Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab         if u_ab . r_ab < 0
      mu_ab = h (k_a + k_b)/2 u_ab . r_ab / (r_ab^2 + eta^2)

  with the pair means cbar and rhobar (of b as a sees it: a wall in a's phase
  with two phases). It leaves Pi_ab in the pair for the pressure gradient,
  which adds m_b Pi_ab grad_a W_ab to the momentum equation (10).

  Beyond the paper, boundary { noSlip on; }: wall pairs see the wall at the
  mirrored velocity (see pair()); the Morris et al. laminar viscosity
  (LaminarViscosity_Morris1997.H) takes the same option.

  Resolved ambiguity: eta^2 = eta h^2 with eta = 0.01 (Monaghan's usual
  choice; the paper does not give it). alpha = 0 switches the term off.

  Reference: J.J. Monaghan (1992), Annu. Rev. Astron. Astrophys. 30, 543-574;
  K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eqs. (7)-(9).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"
#include "SelectionTable.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct ArtificialViscosity
{
    //- `artificialViscosity { type Monaghan1992; ... }` of system/sphSchemes
    //  (its defaults here only)
    struct Coefficients
    {
        static constexpr const char* typeName = "Monaghan1992";
        static std::vector<std::string> coefficientKeys() { return {"alpha", "switch", "eta"}; }

        double alpha = 0.01;        //!< the paper's sloshing value; 0.03 dam break, 0.1 wedge
        bool useSwitch = true;      //!< k of eq. (9); off: k = 1 (constant coefficient)
        double eta = 0.01;          //!< eta^2 = eta h^2

        Coefficients() = default;
        explicit Coefficients(const Dictionary& coeffs);
        //- Whether the switch's velocity gradient is summed
        bool switched() const { return useSwitch && alpha > 0.0; }
    };
    //- The artificial-viscosity family, one line per type
    //  (ArtificialViscosity_Monaghan1992.C)
    using Table = SelectionTable<Coefficients, const Dictionary&>;
    static const Table& table();
    //- The model of system/sphSchemes (Monaghan1992 if it has no artificialViscosity)
    static std::unique_ptr<Coefficients> New(const Dictionary& sphSchemes);

    static constexpr bool onWalls = false;
    struct Local {};

    double h, eta2, alpha;
    const double* k;
    double wallFactor;   //!< 2: no-slip walls (u_b -> 2 u_w - u_a for wall pairs), 1: the paper's

    ArtificialViscosity(const SolverData& d, double hh, const Coefficients& c, bool noSlipWalls = false)
    :   h(hh), eta2(c.eta * hh * hh), alpha(c.alpha), k(d.p.k.data()), wallFactor(noSlipWalls ? 2.0 : 1.0)
    {}

    SPH_PAIR_INLINE void pair(const PairParticle& a, Pair& q, Local&, SharedSums&) const
    {
        // boundary { noSlip on; } (issue 13): a wall neighbour moves at the velocity mirrored
        // through the wall's, so u_ab = 2 (u_a - u_w) (Adami et al. 2012's no-slip wall velocity,
        // the ghost at the mirror image); off: the wall's own velocity, the paper's
        const double ur = q.wall ? wallFactor * q.urdot : q.urdot;
        if (ur < 0.0)
        {
            const double mu = h * 0.5 * (a.k + k[q.b]) * ur / (q.r2 + eta2);
            q.pi = -alpha * 0.5 * (a.c + q.cb) * mu / (0.5 * (a.rho + q.rb));
        }
    }
    SPH_PAIR_INLINE void fluid(const PairParticle&, const Local&) const {}
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
