/*---------------------------------------------------------------------------*\
  twoPhaseSph: RigidBodyLoads

  Each fluid particle's share of the load on each rigid body (RigidBodies.H):
  the part of its acceleration due to the body's particles, split into the
  pressure term of eq. (4) and the viscous rest (artificial and laminar),
  with their moments (r_b - X_j) x a_ab about the body's centre of mass X_j.
  RigidBodies::collectLoads sums m_a times it; the body's load is minus that
  (the pair forces are antisymmetric). It runs after the pressure gradient,
  whose q.f and q.pTerm it splits, and after the laminar viscosity (q.lam).
  A case without bodies does not select it (as a run-time branch it cost
  6.5 % instructions: callgrind, Zhou dx 0.02).
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"

#include <stdexcept>
#include <vector>

namespace sph
{

struct RigidBodyLoads
{
    static constexpr bool onWalls = false;
    static constexpr std::size_t maxLoads = bodyLoad::size * maxRigidBodies;
    struct Local { double s[maxLoads]; };   //!< the first bodyLoad::size * nb used

    std::size_t nb;
    double cx[maxRigidBodies] = {}, cy[maxRigidBodies] = {};
    const int* bodyOfGroup;
    const std::int32_t* group;
    const double* x;
    const double* y;
    double* share;

    //- Writes into loadShare (RigidBodies::loadShare: bodyLoad::size per
    //  body per particle)
    RigidBodyLoads(const SolverData& d, std::vector<double>& loadShare)
    :   nb(d.bodies.size()), bodyOfGroup(d.bodyOfGroup.data()), group(d.p.group.data()),
        x(d.p.x.data()), y(d.p.y.data()), share(loadShare.data())
    {
        // RigidBodies::fromDictionary refuses more, naming the dictionary
        if (nb > maxRigidBodies) throw std::logic_error("RigidBodyLoads: more rigid bodies than maxRigidBodies");
        for (std::size_t j = 0; j < nb; ++j) { cx[j] = d.bodies[j].X[0]; cy[j] = d.bodies[j].X[1]; }
    }

    //- Zero only the bodies' entries (per fluid particle per step)
    SPH_PAIR_INLINE Local start(const PairParticle&) const
    {
        Local l;
        for (std::size_t k = 0; k < bodyLoad::size * nb; ++k) l.s[k] = 0.0;
        return l;
    }

    SPH_PAIR_INLINE void pair(const PairParticle&, const Pair& q, Local& l, SharedSums&) const
    {
        if (!q.wall) return;
        const int j = bodyOfGroup[group[q.b]];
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
        const std::size_t nq = bodyLoad::size * nb;
        for (std::size_t k = 0; k < nq; ++k) share[a.i * nq + k] = l.s[k];
    }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
