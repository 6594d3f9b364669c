#include "ParallelRun.H"

#include "DecomposedState.H"
#include "Dictionary.H"
#include "Error.H"
#include "Log.H"
#include "ParticleBuffer.H"
#include "PhaseProperties.H"
#include "StateFile.H"
#include "TimeDirs.H"

namespace sph
{

namespace
{
//- The time directory every rank starts from: rank 0's choice (startFrom latestTime: the
//  newest time of processor0 with a state), broadcast
std::string startTimeName(const std::filesystem::path& caseDir, const ControlDict& ctrl, const Communicator& comm)
{
    ByteBuffer b;
    if (comm.master())
    {
        const auto dir = processorDir(caseDir, 0);
        std::string name = timeName(ctrl.startTime);
        if (ctrl.startFromLatest)
        {
            name.clear();
            const auto times = listTimeDirs(dir);
            for (auto it = times.rbegin(); it != times.rend() && name.empty(); ++it)
                if (std::filesystem::exists(it->path / "particles.h5")) name = it->name;
            if (name.empty())
                throw FatalError(dir.string() + ": startFrom latestTime: no time directory with particles.h5 "
                                 "(decomposeParticles writes the start state of every processor)");
        }
        packString(b, name);
    }
    comm.broadcast(b);
    std::size_t at = 0;
    return unpackString(b, at);
}
} // namespace

SphSolver startParallelSolver(const std::filesystem::path& caseDir, const ControlDict& ctrl, const Communicator& comm)
{
    const auto procs = processorDirs(caseDir);
    if (procs.size() != static_cast<std::size_t>(comm.size()))
        throw FatalError(caseDir.string() + ": " + std::to_string(procs.size()) + " processor directories for "
                         + std::to_string(comm.size()) + " processes: decomposeParticles with numberOfSubdomains "
                         + std::to_string(comm.size()) + " (system/decomposeParDict), or mpirun -np "
                         + std::to_string(procs.size()));
    const std::string tn = startTimeName(caseDir, ctrl, comm);
    const auto file = processorDir(caseDir, static_cast<std::size_t>(comm.rank())) / tn / "particles.h5";
    if (!std::filesystem::exists(file))
        throw FatalError("cannot find " + file.string() + " (time " + tn + " of processor0; every processor "
                         "needs it: decomposeParticles -force)");
    ParticleSet mine;
    StateInfo info;
    readState(file, mine, info);
    // a processor may hold no particle (its box emptied in the run that wrote the state);
    // the others' files check the scalar state then
    if (mine.size() > 0) validateState(file, mine, info);
    if (info.processor != comm.rank() || info.subdomains.size() != 4 * static_cast<std::size_t>(comm.size()))
        throw FatalError(file.string() + ": not processor " + std::to_string(comm.rank()) + " of "
                         + std::to_string(comm.size()) + " (attributes 'processor', 'nProcessors')");
    Decomposition dec = Decomposition::fromFlat(info.subdomains, file.string());
    if (!info.phaseNames.empty() && info.phaseNames != PhaseProperties::read(caseDir).names())
        throw FatalError(file.string() + ": attribute 'phaseNames' is not constant/phaseProperties' phases");

    // this rank's fluid and every rank's walls and bodies
    std::vector<std::size_t> fluid, walls;
    for (std::size_t i = 0; i < mine.size(); ++i) (mine.isFluid(i) ? fluid : walls).push_back(i);
    ByteBuffer w;
    packParticles(w, mine, walls);
    ParticleSet p = selectParticles(mine, fluid);
    for (const auto& b : comm.allGather(w))
    {
        std::size_t at = 0;
        unpackParticles(b, at, p);
    }
    const std::size_t nGlobal = static_cast<std::size_t>(comm.sumAll(static_cast<std::int64_t>(mine.size())));
    Info << "Reading " << (caseDir / "processor*" / tn / "particles.h5").string() << ": " << nGlobal
         << " particles on " << comm.size() << " processors, time " << info.time << ", step " << info.step << "\n";
    SphParallel par{&comm, std::move(dec), nGlobal, Dictionary{}, 0, 1.2};
    const auto dictFile = caseDir / "system" / "decomposeParDict";
    if (std::filesystem::exists(dictFile))
    {
        par.decomposeDict = Dictionary::read(dictFile);
        par.rebalanceInterval = par.decomposeDict.getOrDefaultInRange<int>("rebalanceInterval", 0, 0, 1 << 30);
        par.maxImbalance = par.decomposeDict.getOrDefaultInRange<double>("maxImbalance", 1.2, 1.0, 1e6);
        if (par.decomposeDict.getOrDefault<int>("numberOfSubdomains", comm.size()) != comm.size())
            par.decomposeDict.fatal("numberOfSubdomains", "the case is decomposed for " + std::to_string(comm.size())
                                    + " processes: re-balancing cuts for as many (decomposeParticles -force)");
    }
    else if (comm.master())
        warning(dictFile.string() + ": missing, so the run keeps its subdomains (no re-balancing)");
    try
    {
        return SphSolver::fromCase(caseDir, std::move(p), std::move(info), &par);
    }
    catch (const StateError& e)
    {
        throw FatalError(file.string() + ": " + e.what());
    }
}

std::vector<std::size_t> ownParticles(const SphSolver& s)
{
    const auto& d = s.data();
    const auto& P = d.p;
    const Subdomain& box = (*s.decomposition())[static_cast<std::size_t>(d.comm->rank())];
    std::vector<std::size_t> own;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i) ? !d.isHalo(i) : box.contains(P.x[i], P.y[i])) own.push_back(i);
    }
    return own;
}

void writeProcessorState(const std::filesystem::path& file, const SphSolver& s)
{
    StateInfo info = s.info();
    info.processor = s.data().comm->rank();
    info.subdomains = s.decomposition()->flat();
    writeState(file, selectParticles(s.particles(), ownParticles(s)), info);
}

const SolverData& StateGather::gather(const SphSolver& s)
{
    const SolverData& d = s.data();
    if (!d.comm) return d;
    ByteBuffer mine;
    packParticles(mine, d.p, ownParticles(s));
    const auto all = comm_.gather(mine);
    // the totals are sums over the ranks' own particles (every rank takes part)
    StateInfo info = d.info;
    info.wallWork = comm_.sumAll(info.wallWork);
    for (int c = 0; c < 2; ++c)
    {
        info.wallImpulse[c] = comm_.sumAll(info.wallImpulse[c]);
        info.guardImpulse[c] = comm_.sumAll(info.guardImpulse[c]);
    }
    info.guardCorrections = comm_.sumAll(info.guardCorrections);
    const Vector2 wallForce{comm_.sumAll(d.wallForce[0]), comm_.sumAll(d.wallForce[1])};
    const double wallPower = comm_.sumAll(d.wallPower);
    const auto nFluid = static_cast<std::size_t>(comm_.sumAll(static_cast<std::int64_t>(d.nFluid)));
    if (!comm_.master()) return whole_;

    whole_.p = ParticleSet{};
    for (const auto& b : all)
    {
        std::size_t at = 0;
        unpackParticles(b, at, whole_.p);
    }
    sortById(whole_.p);
    whole_.info = std::move(info);
    whole_.schemes = d.schemes;
    whole_.phases = d.phases;
    whole_.g = d.g;
    whole_.bodies = d.bodies;
    whole_.bodyOfGroup = d.bodyOfGroup;
    whole_.patchLoads = d.patchLoads;
    whole_.havePatchLoads = d.havePatchLoads;
    whole_.wallForce = wallForce;
    whole_.wallPower = wallPower;
    whole_.haveWallForce = d.haveWallForce;
    whole_.nFluid = nFluid;
    whole_.nWall = whole_.p.size() - nFluid;
    whole_.nLoadSlots = d.nLoadSlots;
    whole_.loadSlotOfGroup = d.loadSlotOfGroup;
    return whole_;
}

} // namespace sph
