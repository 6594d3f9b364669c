/*---------------------------------------------------------------------------*\
  twoPhaseSph: Xsph_Monaghan1994

  The XSPH velocity correction (Monaghan 1994) that Gong et al. (2016) use
  in the drift of eq. (13):

      du_a^XSPH = eps sum_b (m_b / rhobar_ab) (u_b - u_a) W_ab

  over fluid neighbours of a's own phase (walls excluded: XSPH smooths the
  fluid velocity, it is not a wall friction).

  Resolved ambiguity: XSPH within each phase only. The paper says "the
  standard XSPH"; across the interface its weight m_b / rhobar_ab makes one
  water neighbour pull an air particle as hard as two air neighbours
  (m_w / rhobar = 2 dx^2 vs dx^2), so the air at the interface would be
  carried with the water and the interface smeared, while a water particle
  hardly feels the air (m_a / rhobar = dx^2 / 500). A tangential velocity
  jump across an inviscid interface is physical; XSPH is meant to order
  particles within one continuum, like the per-phase MLS re-initialisation
  of Colagrossi & Landrini (2003). A single-phase case is unchanged.

  `phases (water);` limits the correction to the listed phases (default:
  all). Why: with the Riemann interface (RiemannInterface_Rezavand2020.H)
  and an air as soft as the water (c0 = 140 m/s, B = 14000 Pa) XSPH in the
  air grows a circulation in a still two-layer column (measured at dx 0.05:
  0.18 m/s after 1.5 s, 0.35 after 2 s, with or without MLS, at maxCo 0.1
  too; without XSPH in the air 0.012 m/s). XSPH moves a particle by a
  velocity its density does not see; in the air the background pressure is
  7 % of B (in the water 0.04 %), so the disorder this leaves is pushed on
  by pressures large against the soft air's restoring stiffness. Rezavand
  et al. (2020) order their light phase by a transport velocity, not XSPH.

  Reference: J.J. Monaghan (1994), Simulating free surface flows with SPH,
  J. Comput. Phys. 110, 399-406.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"
#include "DidYouMean.H"
#include "PhaseProperties.H"

#include <algorithm>

#include <vector>

namespace sph
{

//- The model: `XSPH { epsilon ...; }` of system/sphSchemes (absent: off,
//  epsilon 0) and the correction of each fluid particle, which the drift
//  of eq. (13) adds to its velocity
struct XsphCorrection
{
    double epsilon = 0.0;
    std::vector<double> u, v;
    std::vector<std::string> phaseNames;   //!< `phases (...)`; empty: every phase
    std::vector<std::uint8_t> onPhase;     //!< per phase index, after init()

    bool active() const { return epsilon > 0.0; }
    static XsphCorrection read(const Dictionary& sphSchemes)
    {
        XsphCorrection c;
        if (const Dictionary* x = sphSchemes.findDict("XSPH"))
        {
            x->checkKeys({"epsilon", "phases"});
            c.epsilon = x->getInRange<double>("epsilon", 0.0, 1.0);
            if (x->found("phases"))
            {
                c.phaseNames = x->get<std::vector<std::string>>("phases");
                if (c.phaseNames.empty()) x->fatal("phases", "lists no phase (leave it out for every phase)");
            }
        }
        return c;
    }
    //- Size the corrections and resolve `phases` against
    //  constant/phaseProperties (errors name sphSchemes' line)
    void init(const Dictionary& sphSchemes, const PhaseProperties& phases, std::size_t nParticles)
    {
        u.assign(nParticles, 0.0);
        v.assign(nParticles, 0.0);
        onPhase.assign(phases.size(), phaseNames.empty() ? 1 : 0);
        const std::vector<std::string> known = phases.names();
        for (const auto& n : phaseNames)
        {
            if (std::find(known.begin(), known.end(), n) == known.end())
                sphSchemes.subDict("XSPH").fatal("phases", "unknown phase '" + n + "' (constant/phaseProperties: "
                                      + joinWords(known) + ")" + didYouMean(n, known));
            onPhase[static_cast<std::size_t>(phases.index(n))] = 1;
        }
    }
};

template<class Kernel>
struct Xsph
{
    static constexpr bool onWalls = false;
    struct Local { double u = 0.0, v = 0.0; };

    Kernel K;
    double eps;
    const std::int32_t* phase;
    const std::uint8_t* kind;
    const std::uint8_t* on;
    double* xu;
    double* xv;

    //- Writes into c.u, c.v (sized with the particles)
    Xsph(const SolverData& d, const Kernel& k, XsphCorrection& c)
    :   K(k), eps(c.epsilon), phase(d.p.phase.data()), kind(d.p.kind.data()),
        on(c.onPhase.data()), xu(c.u.data()), xv(c.v.data())
    {}

    SPH_PAIR_INLINE void pair(const PairParticle& a, const Pair& q, Local& l, SharedSums&) const
    {
        if (isFluidKind(kind[q.b]) && phase[q.b] == a.phase)
        {
            const double w = q.mb / (0.5 * (a.rho + q.rb)) * K.W(q.r);
            l.u -= w * q.uabx;
            l.v -= w * q.uaby;
        }
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const
    {
        const double e = on[a.phase] ? eps : 0.0;
        xu[a.i] = e * l.u;
        xv[a.i] = e * l.v;
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
