/*---------------------------------------------------------------------------*\
  twoPhaseSph: PairLoop

  The one pass over all particle pairs that gives every rate of a step:
  pairLoop<Kernel>(data, terms...) walks, for each particle a, its
  neighbours b within the kernel support (gather: a writes only its own
  rates) and calls each selected term on each pair, in the order given; a
  parallel run's halo copies (layer SolverData::haloLayer) are neighbours
  only, their rates are their own processes'. The terms are the model: one
  struct per equation, in the file named after its paper (the terms of a
  run are chosen in PairRates.H):

      WallPhaseStatesTerm            two-phase walls seen in a's phase
      Continuity(WithWalls)          eq. (3); with walls: the dynamic boundary
      ArtificialViscosity            eqs. (7)-(8)
      LaminarViscosity               Morris et al. (1997)
      PressureGradient               eqs. (4), (10)
      RiemannInterface               water-air pairs, Rezavand et al. (2020)
      WallLoads                      each body's and loaded patch's share of the load
      ViscositySwitch                eq. (9), velocity gradient
      DensityDiffusion               delta-SPH
      Xsph                           Monaghan (1994)
      LightPhaseCount                the air's summation density, fused

  A term is a struct with
      static constexpr bool onWalls;   summed for a wall particle a too
                                       (only the dynamic boundary's continuity)
      struct Local { ... };            what it sums for one particle a
      Local start(const PairParticle&) const;                   (optional)
      void pair(const PairParticle& a, Pair& q, Local&, SharedSums&) const;
      void fluid(const PairParticle& a, const Local&) const;    write a's rates
      void wall(const PairParticle& a, const Local&) const;     a wall's
  A term may read what an earlier one left in the Pair (q.mb of the
  two-phase walls, q.pi of the viscosity, q.f of the pressure gradient) and
  adds its part of a's acceleration to the SharedSums, which the loop writes:
      a_a = sum_b (pair accelerations of the terms) + g,
  with the part due to wall and body neighbours kept apart (what the walls
  give the fluid: SolverData::wax, way, wpw).

  Why this shape: a separate pass per term costs a neighbour search and the
  pair geometry each (a separate gradient pass for the switch was 27 % of a
  step's instructions: callgrind, Zhou case at dx = 0.004). The terms are
  template arguments and every member is forced inline, so the compiled
  loop is the hand-fused one: no call, no branch on a model choice inside
  it (GCC 12 outlines the neighbour lambda once the body grows, and every
  captured variable is then reloaded per pair: +30 % instructions).
  Wall particles a run a second instantiation of the neighbour sum with
  only the onWalls terms, so a fluid pair never tests whether a is fluid.

  Order matters only where two terms add to the same sum: the laminar
  viscosity is added to a_a before the pressure gradient, as in the
  hand-fused loop before it, so results are bitwise those of that loop.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

//- Every member a pair term calls in the loop: inlined, whatever GCC's heuristics say
#define SPH_PAIR_INLINE inline __attribute__((always_inline))

namespace sph
{

//- Particle a of the loop: its fields at level n
struct PairParticle
{
    std::size_t i;          //!< index
    double x, y, u, v;      //!< position, predicted velocity at n
    double rho, p, c, k;    //!< predicted density, pressure, sound speed, switch k
    std::int32_t phase;
};

//- One pair (a, b) inside the support: the geometry the loop computes once,
//  and what a term leaves for the terms after it
struct Pair
{
    std::size_t b;
    double rx, ry;          //!< r_ab = r_a - r_b
    double r2, r;
    double F;               //!< grad_a W_ab = F r_ab
    double uabx, uaby;      //!< u_ab = u_a - u_b
    double urdot;           //!< u_ab . r_ab
    double mb, rb, cb, pb;  //!< b's mass, density, sound speed, pressure as a sees them
    bool wall;              //!< b is a wall or body particle
    double pi = 0.0;        //!< Pi_ab of eq. (7) (ArtificialViscosity)
    double lam = 0.0;       //!< laminar: a_a += lam u_ab (LaminarViscosity)
    double pTerm = 0.0;     //!< (P_a + P_b) / (rho_a rho_b) (PressureGradient)
    double f = 0.0;         //!< a_a += -f r_ab: pressure and Pi_ab (PressureGradient)
};

//- Sums that several terms add to: fluid particle a's acceleration without
//  gravity, and its part due to wall and body neighbours with that part's
//  power at the walls' velocity, sum_b a_ab . u_b
struct SharedSums
{
    double ax = 0.0, ay = 0.0;
    double wx = 0.0, wy = 0.0, wp = 0.0;
};

namespace pairLoopDetail
{

//- A plain aggregate of values (std::tuple's base-class layout keeps GCC 12
//  from scalarising it: the sums then live in memory, +7 % instructions)
template<class... Ts> struct Pack;
template<> struct Pack<>
{
};
template<class T, class... Ts> struct Pack<T, Ts...>
{
    T head;
    Pack<Ts...> tail;
    explicit Pack(const T& h, const Ts&... t) : head(h), tail(t...) {}
};

template<std::size_t I, class P>
SPH_PAIR_INLINE auto& at(P& p)
{
    if constexpr (I == 0) return p.head;
    else return at<I - 1>(p.tail);
}

template<class T>
SPH_PAIR_INLINE typename T::Local start(const T& t, const PairParticle& a)
{
    if constexpr (requires { t.start(a); }) return t.start(a);
    else return typename T::Local{};
}

//- The pair calls of every term (Wall: a is a wall particle, only the onWalls terms)
template<bool Wall, class TermPack, class LocalPack, std::size_t... I>
SPH_PAIR_INLINE void onPair(const TermPack& terms, LocalPack& locals, const PairParticle& a, Pair& q,
                            SharedSums& s, std::index_sequence<I...>)
{
    auto one = [&](const auto& t, auto& l) __attribute__((always_inline)) {
        if constexpr (!Wall || std::decay_t<decltype(t)>::onWalls) t.pair(a, q, l, s);
    };
    (one(at<I>(terms), at<I>(locals)), ...);
}

//- Each term writes particle a's results
template<bool Wall, class TermPack, class LocalPack, std::size_t... I>
SPH_PAIR_INLINE void finish(const TermPack& terms, const LocalPack& locals, const PairParticle& a,
                            std::index_sequence<I...>)
{
    if constexpr (Wall) (at<I>(terms).wall(a, at<I>(locals)), ...);
    else (at<I>(terms).fluid(a, at<I>(locals)), ...);
}

} // namespace pairLoopDetail

//- Sum the terms over the neighbours of every particle (see the header)
template<class Kernel, class... Terms>
void pairLoop(SolverData& d, const Kernel& K, const Terms&... terms)
{
    using Seq = std::index_sequence_for<Terms...>;
    constexpr bool anyOnWalls = (Terms::onWalls || ...);

    auto& P = d.p;
    const std::size_t n = P.size();
    const SolverData& cd = d;

    #pragma omp parallel
    {
        // each thread's own copies of everything the pairs read: kept in
        // registers (shared variables are reloaded after every store)
        const Kernel Kt = K;
        const pairLoopDetail::Pack<Terms...> tt(terms...);
        const double sup = Kernel::supportFactor * Kt.h;
        const double sup2 = sup * sup;
        const double gx = cd.g[0], gy = cd.g[1];
        const double* x = cd.p.x.data(); const double* y = cd.p.y.data();
        const double* u = cd.un.data(); const double* v = cd.vn.data();
        const double* rho = cd.rhon.data(); const double* p = cd.p.p.data();
        const double* m = cd.p.m.data(); const double* c = cd.c.data(); const double* kk = cd.p.k.data();
        const std::int32_t* phase = cd.p.phase.data();
        const std::uint8_t* kind = cd.p.kind.data(); const std::int32_t* layer = cd.p.layer.data();
        double* ax = P.ax.data(); double* ay = P.ay.data();
        double* wax = d.wax.data(); double* way = d.way.data(); double* wpw = d.wpw.data();
        const CellList& cells = cd.cells;

        // the neighbour sum of particle a; Wall: only the onWalls terms
        auto sum = [&]<bool Wall>(const PairParticle& A, std::bool_constant<Wall>) __attribute__((always_inline)) {
            auto locals = [&]<std::size_t... I>(std::index_sequence<I...>) __attribute__((always_inline)) {
                return pairLoopDetail::Pack<typename Terms::Local...>(pairLoopDetail::start(pairLoopDetail::at<I>(tt), A)...);
            }(Seq{});
            SharedSums s;
            const std::size_t a = A.i;
            cells.forEachNeighbourRange(A.x, A.y, [&](std::size_t b0, std::size_t b1) __attribute__((always_inline)) {
                for (std::size_t b = b0; b < b1; ++b)
                {
                    const double rx = A.x - x[b], ry = A.y - y[b];
                    const double r2 = rx * rx + ry * ry;
                    if (r2 >= sup2 || b == a) continue;
                    Pair q;
                    q.b = b;
                    q.rx = rx; q.ry = ry; q.r2 = r2;
                    q.r = std::sqrt(r2);
                    q.F = Kt.F(q.r);
                    q.uabx = A.u - u[b]; q.uaby = A.v - v[b];
                    q.urdot = q.uabx * rx + q.uaby * ry;
                    q.mb = m[b]; q.rb = rho[b]; q.cb = c[b]; q.pb = p[b];
                    q.wall = !isFluidKind(kind[b]);
                    pairLoopDetail::onPair<Wall>(tt, locals, A, q, s, Seq{});
                }
            });
            if constexpr (!Wall)
            {
                ax[a] = s.ax + gx; ay[a] = s.ay + gy;
                wax[a] = s.wx; way[a] = s.wy; wpw[a] = s.wp;
            }
            pairLoopDetail::finish<Wall>(tt, locals, A, Seq{});
        };

        #pragma omp for schedule(dynamic, 256)   // walls and fluid cost differently: balance
        for (std::size_t a = 0; a < n; ++a)
        {
            const PairParticle A{a, x[a], y[a], u[a], v[a], rho[a], p[a], c[a], kk[a], phase[a]};
            if (isFluidKind(kind[a]))
            {
                if (layer[a] != SolverData::haloLayer) sum(A, std::false_type{});   // a halo's are its process's
            }
            else if constexpr (anyOnWalls)
                sum(A, std::true_type{});
            else   // wall particles keep ax, ay: their prescribed acceleration (PrescribedMotion)
                [&]<std::size_t... I>(std::index_sequence<I...>) {
                    (pairLoopDetail::at<I>(tt).wall(A, typename Terms::Local{}), ...);
                }(Seq{});
        }
    }
}

} // namespace sph
