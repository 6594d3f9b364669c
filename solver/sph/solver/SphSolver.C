#include "SphSolver.H"

#include "CellSort.H"
#include "Log.H"
#include "Kernels.H"
#include "WallPhaseStates.H"
#include "PairRates.H"
#include "ParticleExchange.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph
{

SphSolver::SphSolver(ParticleSet particles, StateInfo info, SphSchemes schemes,
                     PhaseProperties phases, Vector2 g, const SphParallel* parallel)
{
    if (parallel)
    {
        d_.comm = parallel->comm;
        d_.nGlobal = parallel->nGlobal;
        d_.canonicalOrder = true;   // the same sums in the same order on any decomposition
        decomposition_ = parallel->decomposition;
        decomposeDict_ = parallel->decomposeDict;
        rebalanceInterval_ = parallel->rebalanceInterval;
        maxImbalance_ = parallel->maxImbalance;
    }
    d_.p = std::move(particles);
    d_.info = std::move(info);
    d_.schemes = schemes;
    d_.phases = std::move(phases);
    d_.g = g;
    if (!d_.phases.resolved())   // a fromDepth sound speed is NaN until then (fromCase resolves it)
        throw FatalError("constant/phaseProperties: a phase's soundSpeed fromDepth was not resolved for the "
                         "liquid's depth before the solver started");
    if (d_.info.dx > 0 && !sameParticleSpacing(d_.info.dx, schemes.dx))
    {
        std::ostringstream os;
        os << "the particles were made with particleSpacing " << d_.info.dx
           << " but system/sphSchemes has particleSpacing " << schemes.dx
           << "; re-run seedParticles and makeBoundaryParticles";
        throw FatalError(os.str());
    }
    if (!(d_.info.dx > 0))
        warning("the start state does not record its particle spacing (dx 0): using system/sphSchemes' "
                "particleSpacing " + std::to_string(schemes.dx) + " without a check against the seeding");
    d_.info.dx = schemes.dx;
    d_.info.h = schemes.h;

    auto& P = d_.p;
    d_.nFluid = 0;
    d_.nWall = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.phase[i] < 0 || static_cast<std::size_t>(P.phase[i]) >= d_.phases.size())
            throw StateError("particle id " + std::to_string(P.id[i]) + " has phase index "
                             + std::to_string(P.phase[i]) + " but constant/phaseProperties lists "
                             + std::to_string(d_.phases.size()) + " phase(s)");
        const std::size_t nIds = d_.comm ? d_.nGlobal : P.size();
        if (P.id[i] < 0 || static_cast<std::size_t>(P.id[i]) >= nIds)
            throw StateError("particle ids must be 0..N-1 (found id " + std::to_string(P.id[i]) + ")");
        if (P.isFluid(i)) ++d_.nFluid; else ++d_.nWall;
    }
    d_.resizeScratch();
    setDomain();
    updateParticleIndex(d_);

    models_ = SphModels::read(d_.schemes.dict);
    models_.xsph.u.assign(P.size(), 0.0);
    models_.xsph.v.assign(P.size(), 0.0);
    kNext_.assign(P.size(), 1.0);
    d_.multiPhaseRun = d_.comm ? d_.comm->anyAll(d_.multiPhase()) : d_.multiPhase();
    models_.boundary->init(d_);
    models_.guard.init(d_);

    for (const auto& ph : d_.phases.phases()) laminar_ = laminar_ || ph.nu > 0.0;
    // The sane density range of each phase: where its EOS term (rho/rho0)^gamma stays within
    // [2^-7, 2^7], i.e. [0.5, 2] x rho0 for the water's gamma 7 (pressures from -B to 127 B:
    // nothing a weakly compressible run reaches unless it diverged). For an air of gamma 1.4
    // that is [0.031, 32] x rho0: a soft air (B = 14000 Pa) holds 35 kPa at 2.4 x rho0 (computed),
    // which a fixed [0.5, 2] would call divergence; 35-47 kPa is what the water around the air
    // trapped in the dam break's corner reads at t* 3.1 (measured, c_air 140 m/s, dx 0.04).
    densityMin_.clear(); densityMax_.clear();
    for (const auto& ph : d_.phases.phases())
    {
        densityMin_.push_back(std::pow(2.0, -7.0 / ph.gamma));
        densityMax_.push_back(std::pow(2.0, 7.0 / ph.gamma));
    }
    // the paper's interface terms couple a light particle to the stiff
    // phase's EOS; the Riemann interface does not
    models_.timeStep->init(d_, models_.boundary->wallsIntegrateDensity(), !models_.interface);

    if (d_.comm) startParallel();
}

void SphSolver::startParallel()
{
    haloDepth_ = d_.schemes.support() + models_.boundary->fluidReach(d_);
    exchange();
}

void SphSolver::syncWallDensities()
{
    // walls that integrate their own density (dynamic): every process has them all, but only
    // the walls in its box see all their fluid neighbours; their densities and rates go to the
    // other processes (the other treatments recompute the walls from the fluid every step)
    const auto& P = d_.p;
    const Subdomain& box = (*decomposition_)[static_cast<std::size_t>(d_.comm->rank())];
    ByteBuffer mine;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i) && box.contains(P.x[i], P.y[i]))
        {
            pack(mine, P.id[i]); pack(mine, P.rho[i]); pack(mine, P.drho[i]);
        }
    for (const auto& b : d_.comm->allGather(mine))
        for (std::size_t at = 0; at < b.size();)
        {
            const auto id = static_cast<std::size_t>(unpack<std::int64_t>(b, at));
            const auto i = static_cast<std::size_t>(d_.indexOfId[id]);
            d_.p.rho[i] = unpack<double>(b, at);
            d_.p.drho[i] = unpack<double>(b, at);
        }
}

double SphSolver::imbalance() const
{
    if (!d_.comm) return 1.0;
    const double own = static_cast<double>(d_.nFluid);
    const double mean = d_.comm->sumAll(own) / d_.comm->size();
    return mean > 0 ? d_.comm->maxAll(own) / mean : 1.0;
}

void SphSolver::rebalance()
{
    if (!d_.comm || rebalanceInterval_ <= 0 || d_.info.step % rebalanceInterval_ != 0) return;
    const double before = imbalance();
    if (!(before > maxImbalance_)) return;
    ByteBuffer mine;
    for (std::size_t i = 0; i < d_.p.size(); ++i)
        if (d_.p.isFluid(i) && !d_.isHalo(i)) { pack(mine, d_.p.x[i]); pack(mine, d_.p.y[i]); }
    std::vector<double> x, y;
    for (const auto& b : d_.comm->allGather(mine))
        for (std::size_t at = 0; at < b.size();)
        {
            x.push_back(unpack<double>(b, at));
            y.push_back(unpack<double>(b, at));
        }
    decomposition_ = Decomposition::fromDict(decomposeDict_, x, y);
    exchange();
    Info << "Rebalanced at step " << d_.info.step << ": the most fluid particles of a process "
         << before << " x the mean, now " << imbalance() << "\n";
}

void SphSolver::exchange()
{
    if (!d_.comm) return;
    // the ids leaving: indexOfId spans every rank's particles, so only this rank's are reset
    // (not the whole of it, every step)
    for (const auto id : d_.p.id) d_.indexOfId[static_cast<std::size_t>(id)] = -1;
    exchangeParticles(d_, *decomposition_, haloDepth_);
    const std::size_t n = d_.p.size();
    for (auto* a : d_.scratchFields()) a->resize(n);
    models_.xsph.u.assign(n, 0.0);
    models_.xsph.v.assign(n, 0.0);
    kNext_.assign(n, 1.0);
    d_.loadShare.assign(n * d_.nLoadSlots * bodyLoad::size, 0.0);
    updateParticleIndex(d_);
    if (models_.boundary->wallsIntegrateDensity()) syncWallDensities();
}

SphSolver SphSolver::fromCase(const std::filesystem::path& caseDir, ParticleSet p, StateInfo info,
                              const SphParallel* parallel)
{
    const std::vector<std::string> groups = info.groupNames;
    PhaseProperties phases = PhaseProperties::read(caseDir);
    const Vector2 g = readGravity(caseDir);
    phases.resolveSoundSpeeds(info.liquidDepth, g, "the state file");
    SphSolver s(std::move(p), std::move(info), SphSchemes::read(caseDir), std::move(phases), g, parallel);
    s.setMotion(PrescribedMotion::read(caseDir, groups));
    s.setBodies(RigidBodies::read(caseDir, groups));
    return s;
}

void SphSolver::setBodies(RigidBodies b)
{
    bodies_ = std::move(b);
    if (!bodies_.active() && !d_.info.bodies.empty())
        throw FatalError("the state file has rigid body '" + d_.info.bodies.front().name + "' but "
                         "constant/motionProperties has no 'bodies': add it back, or restart from a state "
                         "file of makeBoundaryParticles");
    if (!bodies_.active()) return;
    motion_.exclude(bodies_.bodyGroups(d_.info.groupNames.size()), d_.info.groupNames);
    motion_.setKinematics(d_, d_.info.time);
    bodies_.init(d_);
    setLoadSlots();
}

void SphSolver::requestPatchLoads(const std::vector<std::string>& patches, const std::string& where)
{
    for (const auto& name : patches)
    {
        const std::string problem = d_.patchLoadProblem(name);
        if (!problem.empty()) throw FatalError(where + ": " + problem);
        if (std::find(loadedPatches_.begin(), loadedPatches_.end(), name) == loadedPatches_.end())
            loadedPatches_.push_back(name);
    }
    if (d_.bodies.size() + loadedPatches_.size() > maxLoadSlots)
        throw FatalError(where + ": loads on " + std::to_string(d_.bodies.size()) + " rigid bodies and "
                         + std::to_string(loadedPatches_.size()) + " patches: at most "
                         + std::to_string(maxLoadSlots) + " together");
    setLoadSlots();
}

void SphSolver::setLoadSlots()
{
    const auto& groups = d_.info.groupNames;
    const std::size_t nb = d_.bodies.size();
    d_.loadSlotOfGroup.assign(groups.size(), -1);
    for (std::size_t g = 0; g < groups.size() && g < d_.bodyOfGroup.size(); ++g)
        d_.loadSlotOfGroup[g] = d_.bodyOfGroup[g];
    d_.patchLoads.clear();
    for (const auto& name : loadedPatches_)
    {
        const auto g = static_cast<std::size_t>(std::find(groups.begin(), groups.end(), name) - groups.begin());
        d_.loadSlotOfGroup[g] = static_cast<int>(nb + d_.patchLoads.size());
        d_.patchLoads.push_back(PatchLoad{name, {0, 0}, {0, 0}, 0, 0});
    }
    d_.havePatchLoads = false;
    d_.nLoadSlots = nb + d_.patchLoads.size();
    d_.loadShare.assign(d_.p.size() * d_.nLoadSlots * bodyLoad::size, 0.0);
}

void SphSolver::collectPatchLoads()
{
    if (d_.patchLoads.empty()) return;
    const std::vector<double> sum = d_.sumLoadShares(d_.bodies.size(), d_.patchLoads.size());
    for (std::size_t j = 0; j < d_.patchLoads.size(); ++j) setReactionLoad(d_.patchLoads[j], sum.data() + bodyLoad::size * j);
    d_.havePatchLoads = true;
}

void SphSolver::setMotion(PrescribedMotion m)
{
    motion_ = std::move(m);
    motion_.setKinematics(d_, d_.info.time);
}

void SphSolver::setDomain()
{
    const auto& P = d_.p;
    double x0, y0, x1, y1;
    if (d_.schemes.hasDomain)
    {
        x0 = d_.schemes.domainMin[0]; y0 = d_.schemes.domainMin[1];
        x1 = d_.schemes.domainMax[0]; y1 = d_.schemes.domainMax[1];
    }
    else
    {
        x0 = y0 = std::numeric_limits<double>::max();
        x1 = y1 = -x0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            x0 = std::min(x0, P.x[i]); x1 = std::max(x1, P.x[i]);
            y0 = std::min(y0, P.y[i]); y1 = std::max(y1, P.y[i]);
        }
        if (d_.comm)   // the box of every rank's particles: the serial run's
        {
            x0 = d_.comm->minAll(x0); y0 = d_.comm->minAll(y0);
            x1 = d_.comm->maxAll(x1); y1 = d_.comm->maxAll(y1);
        }
        if (P.size() == 0) { x0 = y0 = 0; x1 = y1 = 1; }
        const double m = 0.1 * std::max(x1 - x0, y1 - y0) + 4.0 * d_.schemes.h;
        x0 -= m; y0 -= m; x1 += m; y1 += m;
    }
    // a cell grid that cannot fit (a particle far from the others: before 2026-12-17 the
    // run died in std::bad_alloc naming nothing): 2e8 cells are 1.6 GB of offsets alone
    const double cell = d_.schemes.support();
    const double nCells = ((x1 - x0) / cell + 2.0) * ((y1 - y0) / cell + 2.0);
    if (!(nCells < 2e8))
    {
        std::vector<double> xs(P.x), ys(P.y);
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        const double xm = xs[xs.size() / 2], ym = ys[ys.size() / 2];
        std::size_t far = 0;
        for (std::size_t i = 1; i < P.size(); ++i)
            if (std::hypot(P.x[i] - xm, P.y[i] - ym) > std::hypot(P.x[far] - xm, P.y[far] - ym)) far = i;
        std::ostringstream os;
        os << "the particles span " << (x1 - x0) << " x " << (y1 - y0) << " m, a cell grid of " << nCells
           << " cells of " << cell << " m" << (d_.schemes.hasDomain ? " (system/sphSchemes domain)" : "")
           << ": particle id " << P.id[far] << " is at (" << P.x[far] << ", " << P.y[far]
           << "), far from the others (median (" << xm << ", " << ym << "))"
           << (d_.schemes.hasDomain ? "; shrink the domain" : "; check the state, or give system/sphSchemes "
                                                             "domain { min (x y); max (x y); }");
        throw StateError(os.str());
    }
    d_.cells.setDomain(x0, y0, x1, y1, d_.schemes.support());
}

void SphSolver::preSolve()
{
    auto& P = d_.p;
    sortParticlesByCell(d_);

    // predict level n (kick of the previous step's second half)
    const double hdt = 0.5 * d_.info.dt;
    const auto& phases = d_.phases.phases();
    const std::size_t n = P.size();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (P.isFluid(i))
        {
            d_.un[i] = P.u[i] + hdt * P.ax[i];
            d_.vn[i] = P.v[i] + hdt * P.ay[i];
            d_.rhon[i] = P.rho[i] + hdt * P.drho[i];
            const Phase& ph = phases[P.phase[i]];
            P.p[i] = ph.pressure(d_.rhon[i]);
            d_.c[i] = ph.soundSpeed(d_.rhon[i]);
        }
        else
        {
            d_.un[i] = P.u[i];
            d_.vn[i] = P.v[i];
            d_.rhon[i] = P.rho[i] + hdt * P.drho[i];
        }
    }
}

void SphSolver::boundaryPressure()
{
    models_.boundary->updateWalls(d_);
    if (d_.multiPhaseRun) updateWallPhaseStates(d_);   // fluid of more than one phase
}

void SphSolver::forces()
{
    PairTermSelection terms;
    terms.wallPhaseStates = d_.multiPhaseRun;
    terms.wallContinuity = models_.boundary->wallsIntegrateDensity();
    terms.mirrorWallVelocity = models_.boundary->mirrorVelocity();
    terms.noSlipWalls = models_.boundary->noSlip();
    terms.mirrorWallPressure = models_.boundary->mirrorPressure();
    terms.laminar = laminar_ ? models_.laminar.get() : nullptr;
    terms.wallLoads = d_.nLoadSlots > 0;
    terms.viscosity = models_.viscosity.get();
    terms.diffusion = models_.diffusion.get();
    terms.riemannInterface = d_.multiPhaseRun ? models_.interface.get() : nullptr;
    terms.xsph = &models_.xsph;
    terms.kNext = kNext_.data();
    terms.lightCount = d_.multiPhaseRun ? models_.reinit->pairLoopCounts(d_) : nullptr;
    // without the switch every particle has k = 1 (the constant-coefficient viscosity)
    if (!models_.viscosity->switched()) std::fill(kNext_.begin(), kNext_.end(), 1.0);
    withKernel(d_.schemes.kernel, d_.schemes.h, [&](const auto& K) { computePairRates(d_, K, terms); });
    d_.p.k.swap(kNext_);   // k^{n+1} for the next step (lagged switch)
    if (terms.lightCount) models_.reinit->afterPairRates(d_);

    // what the walls give the fluid at level n (serial: the same sum at any
    // thread count, so the state's running totals restart bitwise)
    const auto& P = d_.p;
    double fx = 0, fy = 0, pw = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.isFluid(i) || d_.isHalo(i)) continue;   // a halo's share is its own rank's
        const double wx = P.m[i] * d_.wax[i], wy = P.m[i] * d_.way[i];
        fx += wx;
        fy += wy;
        pw += P.m[i] * d_.wpw[i];
    }
    d_.wallForce = {fx, fy};
    d_.wallPower = pw;
    d_.haveWallForce = true;
    bodies_.collectLoads(d_);
    collectPatchLoads();
}

void SphSolver::checkDivergence(double dt) const
{
    const auto& P = d_.p;
    const std::size_t n = P.size();
    const auto& phases = d_.phases.phases();
    const double xmin = d_.cells.xmin(), xmax = d_.cells.xmax();
    const double ymin = d_.cells.ymin(), ymax = d_.cells.ymax();
    int failed = 0;
    #pragma omp parallel for schedule(static) reduction(max : failed)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!P.isFluid(i) || d_.isHalo(i)) continue;
        const double r = P.rho[i] / phases[P.phase[i]].rho0;
        const std::size_t ph = static_cast<std::size_t>(P.phase[i]);
        const bool ok = std::isfinite(P.x[i]) && std::isfinite(P.y[i]) && std::isfinite(P.u[i])
                     && std::isfinite(P.v[i]) && P.x[i] >= xmin && P.x[i] <= xmax
                     && P.y[i] >= ymin && P.y[i] <= ymax && r >= densityMin_[ph] && r <= densityMax_[ph];
        if (!ok) failed = 1;
    }
    // every rank stops together (one rank alone would leave the others waiting)
    const bool anyFailed = d_.comm ? d_.comm->anyAll(failed != 0) : failed != 0;
    if (!anyFailed) return;
    if (!failed)
        throw DivergenceError("the run diverged at step " + std::to_string(d_.info.step + 1) + " on another "
                              "processor (its message names the particle)");
    {
        // report the first failing particle (serial, deterministic)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!P.isFluid(i) || d_.isHalo(i)) continue;
            const double r = P.rho[i] / phases[P.phase[i]].rho0;
            const bool finite = std::isfinite(P.x[i]) && std::isfinite(P.y[i])
                             && std::isfinite(P.u[i]) && std::isfinite(P.v[i]) && std::isfinite(r);
            const bool inside = P.x[i] >= xmin && P.x[i] <= xmax && P.y[i] >= ymin && P.y[i] <= ymax;
            const std::size_t ph = static_cast<std::size_t>(P.phase[i]);
            const bool sane = r >= densityMin_[ph] && r <= densityMax_[ph];
            if (finite && inside && sane) continue;
            std::ostringstream os;
            os.precision(6);
            os << "the run diverged at step " << d_.info.step + 1 << ", time " << d_.info.time + dt
               << ": particle id " << P.id[i] << " (" << d_.phases[P.phase[i]].name << ") ";
            if (!finite) os << "has a non-finite value (x " << P.x[i] << ", y " << P.y[i]
                            << ", u " << P.u[i] << ", v " << P.v[i] << ", rho " << P.rho[i] << ")";
            else if (!inside) os << "left the domain [" << xmin << ", " << xmax << "] x [" << ymin << ", " << ymax
                                 << "] at (" << P.x[i] << ", " << P.y[i] << ")";
            else os << "has density " << P.rho[i] << ", " << r << " x rho0, outside the sane range ["
                    << densityMin_[ph] << ", " << densityMax_[ph] << "] x rho0 (where (rho/rho0)^gamma leaves "
                    "[1/128, 128], the water's [0.5, 2])";
            os << ". Reduce maxCo/deltaT, raise artificialViscosity alpha, or check the walls. "
                  "The last written time directory is the last good state.";
            throw DivergenceError(os.str());
        }
    }
}

void SphSolver::integrate(double dt)
{
    auto& P = d_.p;
    const double dtAvg = 0.5 * (d_.info.dt + dt);
    const bool dyn = models_.boundary->wallsIntegrateDensity();
    const bool xsph = models_.xsph.active();
    const std::size_t n = P.size();
    const SpongeLayers& sponge = models_.sponge;
    const bool damp = sponge.active();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!P.isFluid(i))
        {
            if (dyn) P.rho[i] += dtAvg * P.drho[i];
            continue;
        }
        P.u[i] += dtAvg * P.ax[i];                         // eq. (12)
        P.v[i] += dtAvg * P.ay[i];
        if (damp)
        {
            // sponge layers (SpongeLayers.H): u^{n+1/2} <- u^{n+1/2} exp(-beta(r^n) dtAvg),
            // after the kick and before the drift
            const double f = sponge.factor(P.x[i], P.y[i], dtAvg);
            P.u[i] *= f;
            P.v[i] *= f;
        }
        P.rho[i] += dtAvg * P.drho[i];                     // eq. (11)
        const double cu = xsph ? models_.xsph.u[i] : 0.0, cv = xsph ? models_.xsph.v[i] : 0.0;
        P.x[i] += (P.u[i] + cu) * dt;                      // eq. (13) + XSPH
        P.y[i] += (P.v[i] + cv) * dt;
    }
    motion_.advance(d_, d_.info.time, dt);   // walls to t + dt
    bodies_.advance(d_, d_.info.time, dt, dtAvg);
    models_.guard.apply(d_);

    checkDivergence(dt);
    // the leapfrog kick of this step is dtAvg a^n (eq. 12): so is the walls' share
    d_.info.wallWork += dtAvg * d_.wallPower;
    d_.info.wallImpulse[0] += dtAvg * d_.wallForce[0];
    d_.info.wallImpulse[1] += dtAvg * d_.wallForce[1];
    d_.info.time += dt;
    d_.info.dt = dt;
    ++d_.info.step;
}

void SphSolver::postSolve()
{
    exchange();   // a parallel run's particles of level n + 1: migrated, halos renewed
    rebalance();
    if (!models_.reinit->due(d_.info.step)) return;
    // cell lists refer to the positions of level n; the particles have
    // moved by at most ~0.3 h since, so rebuild for an exact support.
    sortParticlesByCell(d_);
    models_.reinit->apply(d_);
    // the halos' re-initialised densities are wrong at the halo's outer edge (part of their
    // neighbours are missing): their own ranks' values replace them
    exchange();
}

} // namespace sph
