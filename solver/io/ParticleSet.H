/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParticleSet

  Structure-of-arrays storage of every particle of a case: fluid particles of
  every phase, wall particles and body particles. This is the state that is
  saved to <time>/particles.h5 and restarted from, so it holds everything that
  evolves in time (leapfrog half-step values included).

  Conventions
  - x, y: position at time level n (double precision).
  - u, v: velocity at the half step n-1/2 (the leapfrog's stored velocity).
  - rho:  density at the half step n-1/2; p: pressure from the last force
          evaluation (for output and for the boundary treatments).
  - ax, ay, drho: accelerations and density rate of the last force evaluation
          (needed to continue a leapfrog run bitwise after a restart).
  - k: the artificial-viscosity switch of eq. (9) from the last force
          evaluation (used, one step lagged, by the next one; 1 for walls).
          Optional in a state file: missing means 1 (files made by the
          pre-processing utilities or by users' scripts).
  - nx, ny: wall/body particles only: unit normal of the wall surface at the
          particle's foot point, pointing out of the solid into the fluid
          ("outward" from the solid); zero for fluid particles.
  - wx, wy: wall/body particles only: the foot point on the wall surface
          (the gmsh curve) closest to the particle.
  - m: mass; phase: index into the case's phase list; kind: ParticleKind;
    id: unique, stable through reordering; layer: wall layer index (0 next to
    the fluid), -1 for fluid; group: index of the wall patch or body the
    particle belongs to, -1 for fluid.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace sph
{

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1, body = 2 };

//- Whether a kind (ParticleSet::kind) is fluid: for the hot loops that read
//  the kind array through a pointer
constexpr bool isFluidKind(std::uint8_t k) { return k == static_cast<std::uint8_t>(ParticleKind::fluid); }

struct ParticleSet
{
    std::vector<double> x, y, u, v, rho, p, ax, ay, drho, k, m, nx, ny, wx, wy;
    std::vector<std::int32_t> phase, layer, group;
    std::vector<std::uint8_t> kind;
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }

    //- Visit every real field with its name (used by I/O and reordering)
    template<class F> void forEachReal(F&& f)
    {
        f("x", x); f("y", y); f("u", u); f("v", v); f("rho", rho); f("p", p);
        f("ax", ax); f("ay", ay); f("drho", drho); f("k", k); f("m", m);
        f("nx", nx); f("ny", ny); f("wx", wx); f("wy", wy);
    }
    template<class F> void forEachReal(F&& f) const
    {
        const_cast<ParticleSet&>(*this).forEachReal(
            [&](const char* n, std::vector<double>& a) { f(n, static_cast<const std::vector<double>&>(a)); });
    }
    //- Visit every integer field with its name
    template<class F> void forEachInt(F&& f)
    {
        f("phase", phase); f("layer", layer); f("group", group); f("kind", kind); f("id", id);
    }
    template<class F> void forEachInt(F&& f) const
    {
        const_cast<ParticleSet&>(*this).forEachInt(
            [&](const char* n, auto& a) { f(n, static_cast<const std::remove_reference_t<decltype(a)>&>(a)); });
    }

    void resize(std::size_t n)
    {
        forEachReal([n](const char*, auto& a) { a.resize(n, 0.0); });
        forEachInt([n](const char*, auto& a) { a.resize(n, 0); });
    }

    //- Append one particle with the given core values; others zero
    //  (layer and group -1 for fluid).
    std::size_t push(double px, double py, double mass, double density,
                     ParticleKind kd, std::int32_t ph)
    {
        const std::size_t i = size();
        resize(i + 1);
        x[i] = px; y[i] = py; m[i] = mass; rho[i] = density;
        kind[i] = static_cast<std::uint8_t>(kd); phase[i] = ph; k[i] = 1.0;
        layer[i] = -1; group[i] = -1;
        id[i] = static_cast<std::int64_t>(i);
        return i;
    }

    void append(const ParticleSet& o)
    {
        forEachReal([&o](const char* n, auto& a) {
            o.forEachReal([&](const char* on, const auto& b) {
                if (std::string(n) == on) a.insert(a.end(), b.begin(), b.end()); });
        });
        forEachInt([&o](const char* n, auto& a) {
            o.forEachInt([&](const char* on, const auto& b) {
                if (std::string(n) == on) for (auto val : b) a.push_back(static_cast<std::remove_reference_t<decltype(a[0])>>(val)); });
        });
    }

    bool isFluid(std::size_t i) const { return isFluidKind(kind[i]); }
};

//- What a restart needs of a rigid body driven by the fluid (RigidBodies.H):
//  centre of mass and angle at level n, velocities at n - 1/2, the last
//  step's accelerations
struct BodyRestart
{
    std::string name;
    double x = 0, y = 0, theta = 0;   //!< [m], [rad]
    double u = 0, v = 0, omega = 0;   //!< [m/s], [rad/s]
    double ax = 0, ay = 0, alpha = 0; //!< [m/s^2], [rad/s^2]
};

//- Scalar state that goes with the particles in a state file
//- Whether a state's particle spacing is the case's: the one check of the
//  solver (a mismatch is an error: the masses and the walls' layers were made
//  for the other spacing), probeParticles and the seeding utilities (a
//  warning: they sample or rebuild with the case's). Relative tolerance 1e-9:
//  a spacing written and read back as text.
inline bool sameParticleSpacing(double stateDx, double caseDx)
{
    return !(std::abs(stateDx - caseDx) > 1e-9 * caseDx);
}

struct StateInfo
{
    double time = 0.0;        //!< simulated time of level n [s]
    std::int64_t step = 0;    //!< time step index n
    double dt = 0.0;          //!< last time step dt^{n-1} [s]
    double dx = 0.0;          //!< particle spacing [m]
    double h = 0.0;           //!< smoothing length [m]
    std::vector<std::string> phaseNames;   //!< phase index -> name
    std::vector<std::string> groupNames;   //!< wall/body group index -> name
    //- What the walls and bodies gave the fluid since t = 0 (pressure and
    //  viscous forces of wall particles on fluid particles), per unit depth:
    double wallWork = 0.0;                  //!< work [J/m]
    double wallImpulse[2] = {0.0, 0.0};     //!< impulse (momentum) [N s/m]
    //- What the wall-penetration guard gave the fluid since t = 0 (its put-backs'
    //  velocity changes, sum m du: not in wallImpulse, which is the pair forces')
    double guardImpulse[2] = {0.0, 0.0};    //!< impulse [N s/m]
    std::int64_t guardCorrections = 0;      //!< particle corrections since t = 0
    std::vector<BodyRestart> bodies;        //!< rigid bodies of constant/motionProperties
    //- The liquid's depth as seeded [m] (0: unknown): seedParticles records it for
    //  soundSpeed { type fromDepth; } (PhaseProperties.H), so that every later
    //  run of the case, restarts included, uses the same c0
    double liquidDepth = 0.0;
    //- A processor's part of a decomposed case (processorN/<time>/particles.h5,
    //  decomposeParticles, solver/parallel/Decomposition.H): its index (-1: not
    //  decomposed) and every processor's subdomain, four numbers each (xmin ymin
    //  xmax ymax; the outer ones +-inf), in processor order
    int processor = -1;
    std::vector<double> subdomains;
};

} // namespace sph
