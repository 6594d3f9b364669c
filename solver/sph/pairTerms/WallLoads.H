/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallLoads

  Each fluid particle's share of the load on each load slot (SolverData:
  the rigid bodies of RigidBodies.H, then the patches of `forces` function
  objects, Forces.H): the part of its acceleration due to the slot's wall
  particles, split into the pressure term of eq. (4) and the viscous rest
  (artificial and laminar), with their moments (r_b - X_j) x a_ab about the
  slot's centre X_j (a body's centre of mass; the origin for a patch).
  RigidBodies::collectLoads and SphSolver::collectPatchLoads sum m_a times it;
  the wall's load is minus that (the pair forces are antisymmetric). It runs
  after the pressure gradient, whose q.f and q.pTerm it splits, and after
  the laminar viscosity (q.lam). A case without bodies and without patch
  forces does not select it (as a run-time branch it cost 6.5 %
  instructions: callgrind, Zhou dx 0.02). The load does not include the
  wall-penetration guard's corrections (WallPenetrationGuard.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

#include <stdexcept>
#include <vector>

namespace sph
{

struct WallLoads
{
    static constexpr bool onWalls = false;
    static constexpr std::size_t maxLoads = bodyLoad::size * maxLoadSlots;
    struct Local { double s[maxLoads]; };   //!< the first bodyLoad::size * ns used

    std::size_t ns;
    double cx[maxLoadSlots] = {}, cy[maxLoadSlots] = {};
    const int* slotOfGroup;
    const std::int32_t* group;
    const double* x;
    const double* y;
    double* share;

    //- Writes into d.loadShare
    explicit WallLoads(SolverData& d)
    :   ns(d.nLoadSlots), slotOfGroup(d.loadSlotOfGroup.data()), group(d.p.group.data()),
        x(d.p.x.data()), y(d.p.y.data()), share(d.loadShare.data())
    {
        // SphSolver refuses more, naming the dictionary
        if (ns > maxLoadSlots) throw std::logic_error("WallLoads: more load slots than maxLoadSlots");
        if (d.loadShare.size() != d.p.size() * ns * bodyLoad::size)
            throw std::logic_error("WallLoads: loadShare not sized for the particles and slots");
        for (std::size_t j = 0; j < d.bodies.size() && j < ns; ++j)
        {
            cx[j] = d.bodies[j].X[0];
            cy[j] = d.bodies[j].X[1];
        }
    }

    //- Zero only the slots' entries (per fluid particle per step)
    SPH_PAIR_INLINE Local start(const PairParticle&) const
    {
        Local l;
        for (std::size_t k = 0; k < bodyLoad::size * ns; ++k) l.s[k] = 0.0;
        return l;
    }

    SPH_PAIR_INLINE void pair(const PairParticle&, const Pair& q, Local& l, SharedSums&) const
    {
        if (!q.wall) return;
        const int j = slotOfGroup[group[q.b]];
        if (j < 0) return;
        using namespace bodyLoad;
        double* s = l.s + size * static_cast<std::size_t>(j);
        const double dxb = x[q.b] - cx[j], dyb = y[q.b] - cy[j];
        // laminar part a_ab = lam u_ab (0 without laminar viscosity)
        s[viscousX] += q.lam * q.uabx;
        s[viscousY] += q.lam * q.uaby;
        s[momentViscous] += q.lam * (dxb * q.uaby - dyb * q.uabx);
        // a_ab = -f r_ab: the pressure term and the artificial viscosity
        const double fp = q.mb * q.pTerm * q.F, fv = q.f - fp;
        const double arm = dxb * q.ry - dyb * q.rx;
        s[pressureX] -= fp * q.rx; s[pressureY] -= fp * q.ry;
        s[viscousX] -= fv * q.rx; s[viscousY] -= fv * q.ry;
        s[momentPressure] -= fp * arm; s[momentViscous] -= fv * arm;
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const
    {
        const std::size_t nq = bodyLoad::size * ns;
        for (std::size_t k = 0; k < nq; ++k) share[a.i * nq + k] = l.s[k];
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
