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

  Reference: J.J. Monaghan (1994), Simulating free surface flows with SPH,
  J. Comput. Phys. 110, 399-406.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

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

    bool active() const { return epsilon > 0.0; }
    static XsphCorrection read(const Dictionary& sphSchemes)
    {
        XsphCorrection c;
        if (const Dictionary* x = sphSchemes.findDict("XSPH"))
        {
            x->checkKeys({"epsilon"});
            c.epsilon = x->getInRange<double>("epsilon", 0.0, 1.0);
        }
        return c;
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
    double* xu;
    double* xv;

    //- Writes into c.u, c.v (sized with the particles)
    Xsph(const SolverData& d, const Kernel& k, XsphCorrection& c)
    :   K(k), eps(c.epsilon), phase(d.p.phase.data()), kind(d.p.kind.data()),
        xu(c.u.data()), xv(c.v.data())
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
        xu[a.i] = eps * l.u;
        xv[a.i] = eps * l.v;
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
