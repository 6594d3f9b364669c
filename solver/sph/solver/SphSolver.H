/*---------------------------------------------------------------------------*\
  twoPhaseSph: SphSolver

  The weakly compressible SPH solver of Gong et al. (2016) as a set of
  stages that the application's driver loop calls in order, as OpenFOAM's
  foamRun calls a solver module:

      dt = maxDeltaT(...)   CFL eq. (14) + body-force limit, from the state
      preSolve()            sort by cell, predict u^n, rho^n, EOS eq. (6)
      boundaryPressure()    wall p and rho (dynamic or eq. 15)
      forces()              switch eq. (9), rates eqs. (3), (10), XSPH
      integrate(dt)         leapfrog eqs. (11)-(13), divergence checks
      postSolve()           MLS density re-initialisation every N steps

  The time step's limits are the time-step law's (timeStep/StableTimeStep.H).

  State between steps (what a restart needs, all in the ParticleSet):
  r^n, u^{n-1/2}, rho^{n-1/2}, a^{n-1}, drho^{n-1}, and dt^{n-1} in StateInfo.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Decomposition.H"
#include "Error.H"
#include "PrescribedMotion.H"
#include "RigidBodies.H"
#include "SolverData.H"
#include "SphModels.H"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace sph
{

//- A run that diverged (NaN, escaped particle, density out of range)
struct DivergenceError : FatalError
{
    using FatalError::FatalError;
};

//- The start state does not fit the case (phases, ids, extent): the caller
//  names the state file
struct StateError : FatalError
{
    using FatalError::FatalError;
};

//- What makes a solver one rank of a parallel run (issue 16; ParticleExchange.H):
//  the ranks, the boxes they own, and the particles of all ranks together
struct SphParallel
{
    const Communicator* comm = nullptr;
    Decomposition decomposition;
    std::size_t nGlobal = 0;
    //- system/decomposeParDict: cut again (Decomposition::fromDict) every
    //  rebalanceInterval steps when the imbalance exceeds maxImbalance (0: never)
    Dictionary decomposeDict;
    int rebalanceInterval = 0;
    double maxImbalance = 1.2;
};

class SphSolver
{
    SolverData d_;
    std::optional<Decomposition> decomposition_;   //!< a parallel run's boxes
    Dictionary decomposeDict_;                     //!< the method to cut them again with
    int rebalanceInterval_ = 0;
    double maxImbalance_ = 1.2;
    double haloDepth_ = 0.0;                       //!< support + the boundary's fluid reach
    SphModels models_;   //!< the models of system/sphSchemes
    std::vector<double> kNext_;   //!< the switch's k^{n+1}, swapped with the particles' k
    // motion of walls and bodies (constant/motionProperties)
    PrescribedMotion motion_;
    RigidBodies bodies_;
    std::vector<double> densityMin_, densityMax_;   //!< sane range of rho/rho0 per phase (constructor)
    bool laminar_ = false;   //!< a phase has nu > 0 (laminar viscosity in the pair loop)

    std::vector<std::string> loadedPatches_;   //!< requestPatchLoads
    void setDomain();
    //- Slots of WallLoads (SolverData): the bodies, then loadedPatches_
    void setLoadSlots();
    //- d_.patchLoads from d_.loadShare (serial)
    void collectPatchLoads();
    //- DivergenceError naming the first fluid particle that is not finite,
    //  left the domain or has an insane density after the step of size dt
    void checkDivergence(double dt) const;
    //- A parallel run: migrate, renew the halos, resize the per-particle scratch
    void exchange();
    //- A parallel run's first exchange (end of the constructor)
    void startParallel();
    //- A parallel run with walls that follow their own continuity (dynamic): each wall's
    //  density and rate from the process whose box holds it
    void syncWallDensities();
    //- Every rebalanceInterval steps: the boxes cut again at the fluid's positions
    //  (every process the same cut from every process's positions) when the most
    //  fluid particles of a process exceed maxImbalance x the mean
    void rebalance();

public:
    //- parallel: this rank's fluid particles and every wall and body particle
    //  (SphParallel; nullptr: a serial run)
    SphSolver(ParticleSet particles, StateInfo info, SphSchemes schemes,
              PhaseProperties phases, Vector2 g, const SphParallel* parallel = nullptr);

    //- Prescribed wall motion (sets the walls' velocities and accelerations now)
    void setMotion(PrescribedMotion m);
    const PrescribedMotion& motion() const { return motion_; }

    //- Rigid bodies (after setMotion: the tank motion's default patches then
    //  exclude the bodies'); sets the bodies' state and particle kinematics
    void setBodies(RigidBodies b);
    const RigidBodies& bodies() const { return bodies_; }

    //- Compute the fluid's load on these wall patches (group names) at every
    //  step, into data().patchLoads (forces function objects on `patches`).
    //  FatalError naming `where` for an unknown patch, a body's patch (its
    //  load is the body's) or more than maxLoadSlots bodies and patches.
    void requestPatchLoads(const std::vector<std::string>& patches, const std::string& where);

    //- Construct by reading system/sphSchemes, constant/phaseProperties, constant/g
    //  and constant/motionProperties (optional: motion, bodies)
    static SphSolver fromCase(const std::filesystem::path& caseDir, ParticleSet p, StateInfo info,
                              const SphParallel* parallel = nullptr);

    //- The largest stable step at this level (the time-step law, timeStep/StableTimeStep.H;
    //  the smallest of all ranks')
    double maxDeltaT(double maxCo) const
    {
        const double dt = models_.timeStep->maxDeltaT(d_, maxCo);
        return d_.comm ? d_.comm->minAll(dt) : dt;
    }
    //- A parallel run's boxes (nullptr: serial)
    const Decomposition* decomposition() const { return decomposition_ ? &*decomposition_ : nullptr; }
    double haloDepth() const { return haloDepth_; }
    //- The most fluid particles of a process over the mean (1 when serial; collective)
    double imbalance() const;
    void preSolve();
    void boundaryPressure();
    void forces();
    void integrate(double dt);
    void postSolve();

    //- The wall pressures (and the fluid's p) of the current level without
    //  stepping, for the function objects' sample at the start time (a wall
    //  probe would otherwise read the walls as read from the state file).
    //  Idempotent: the next step's preSolve and boundaryPressure recompute
    //  the same values, so a run with this call is bitwise the same.
    void prepareSampling() { preSolve(); boundaryPressure(); }

    //- One whole step with the given dt (tests and simple drivers)
    void step(double dt)
    {
        preSolve(); boundaryPressure(); forces(); integrate(dt); postSolve();
    }

    const SolverData& data() const { return d_; }
    SolverData& data() { return d_; }
    const ParticleSet& particles() const { return d_.p; }
    const StateInfo& info() const { return d_.info; }
    double time() const { return d_.info.time; }
    std::int64_t timeIndex() const { return d_.info.step; }
    const SphModels& models() const { return models_; }
    const BoundaryTreatment& boundary() const { return *models_.boundary; }
    const WallPenetrationGuard& wallGuard() const { return models_.guard; }
    std::size_t nFluid() const { return d_.nFluid; }
};

} // namespace sph
