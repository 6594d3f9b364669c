#include "CaseRunner.H"

#include "ControlDict.H"
#include "FunctionObject.H"
#include "Log.H"
#include "SphSolver.H"
#include "StateFile.H"
#include "TimeDirs.H"
#include "VtkWriter.H"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace sph
{

namespace
{

using Clock = std::chrono::steady_clock;

std::string formatDuration(double s)
{
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = static_cast<long>(s + 0.5);
    std::ostringstream os;
    if (t >= 3600) os << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
    else if (t >= 60) os << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
    else os << t << "s";
    return os.str();
}

class Writer
{
    std::filesystem::path case_;
    const ControlDict& ctrl_;
    VtkSeriesWriter fluidVtk_, wallVtk_;
    std::vector<std::size_t> fluidIdx_, wallIdx_;
    std::vector<std::string> written_;

public:
    Writer(const std::filesystem::path& caseDir, const ControlDict& c)
    :   case_(caseDir), ctrl_(c),
        fluidVtk_(caseDir / "VTK", "fluid"), wallVtk_(caseDir / "VTK", "walls")
    {}

    void writeVtk(const SphSolver& s)
    {
        const auto& P = s.particles();
        fluidIdx_.clear(); wallIdx_.clear();
        for (std::size_t i = 0; i < P.size(); ++i) (P.kind[i] == 0 ? fluidIdx_ : wallIdx_).push_back(i);
        fluidVtk_.write(s.time(), s.timeIndex(), P, fluidIdx_);
        if (!wallIdx_.empty()) wallVtk_.write(s.time(), s.timeIndex(), P, wallIdx_);
    }

    void write(const SphSolver& s, bool isStart)
    {
        const std::string tn = timeName(s.time());
        if (!isStart)
        {
            std::filesystem::create_directories(case_ / tn);
            writeState(case_ / tn / "particles.h5", s.particles(), s.info());
            written_.push_back(tn);
            if (ctrl_.purgeWrite > 0 && static_cast<int>(written_.size()) > ctrl_.purgeWrite)
            {
                std::filesystem::remove_all(case_ / written_.front());
                written_.erase(written_.begin());
            }
        }
        if (ctrl_.writeVTK) writeVtk(s);
    }
};

} // namespace

int runCase(const ArgList& args)
{
    const auto& caseDir = args.caseDir();
    if (args.found("threads")) omp_set_num_threads(std::max(1, args.getOrDefault<int>("threads", 1)));
    printBanner(args.executable(), args);

    const ControlDict ctrl = ControlDict::read(caseDir);

    // start time directory
    std::filesystem::path startDir;
    if (ctrl.startFromLatest)
    {
        const auto times = listTimeDirs(caseDir);
        for (auto it = times.rbegin(); it != times.rend(); ++it)
            if (std::filesystem::exists(it->path / "particles.h5")) { startDir = it->path; break; }
        if (startDir.empty())
            throw FatalError((caseDir / "system/controlDict").string()
                             + ": startFrom latestTime: no time directory with particles.h5 in " + caseDir.string()
                             + "; run seedParticles and makeBoundaryParticles first");
    }
    else
    {
        startDir = caseDir / timeName(ctrl.startTime);
        if (!std::filesystem::exists(startDir / "particles.h5"))
            throw FatalError("cannot find " + (startDir / "particles.h5").string()
                             + " (startTime " + timeName(ctrl.startTime) + " in system/controlDict);"
                               " run seedParticles and makeBoundaryParticles first");
    }

    ParticleSet particles;
    StateInfo info;
    readState(startDir / "particles.h5", particles, info);
    Info << "Reading " << (startDir / "particles.h5").string() << ": " << particles.size()
         << " particles, time " << info.time << ", step " << info.step << "\n";

    SphSolver solver = SphSolver::fromCase(caseDir, std::move(particles), std::move(info));
    {
        const auto& d = solver.data();
        Info << "Particles: " << d.nFluid << " fluid, " << d.nWall << " wall/body\n"
             << "Schemes:   kernel " << kernelNames()[static_cast<int>(d.schemes.kernel)]
             << ", dx " << d.schemes.dx << ", h " << d.schemes.h
             << ", boundary " << solver.boundary().name()
             << ", alpha " << solver.models().viscosity.alpha << (solver.models().viscosity.useSwitch ? " (switch)" : " (constant)")
             << ", XSPH " << solver.models().xsphEpsilon
             << ", density diffusion " << (solver.models().diffusion ? DensityDiffusion::Coefficients::typeName : "none")
             << ", reinit " << solver.models().reinit->describe()
             << "\nPhases:   ";
        for (const auto& ph : d.phases.phases())
            Info << " " << ph.name << " (rho0 " << ph.rho0 << ", gamma " << ph.gamma << ", B " << ph.B
                 << ", c0 " << ph.c0 << ")";
        Info << ", background pressure " << d.phases.backgroundPressure() << "\n"
             << "Motion:    " << (solver.motion().active() ? "prescribed (constant/motionProperties)" : "none") << "\n";
        for (std::size_t j = 0; j < solver.bodies().size(); ++j)
        {
            const auto& b = solver.bodies().body(j);
            Info << "Body:      " << b.name;
            if (b.prescribed) Info << " (prescribed motion)";
            else
            {
                Info << " (free:" << (b.freeX ? " x" : "") << (b.freeY ? " y" : "") << (b.freeRotation ? " rotation" : "")
                     << (b.freeX || b.freeY || b.freeRotation ? "" : " none, held") << "; mass " << b.mass
                     << " kg/m, moment of inertia " << b.inertia << " kg m)";
            }
            Info << "\n";
        }
        Info
             << "Threads:   " << omp_get_max_threads() << "\n\n";
    }

    FunctionObjectList functions = FunctionObjectList::read(caseDir, solver.data(), solver.time());
    Writer writer(caseDir, ctrl);
    writer.write(solver, true);
    solver.prepareSampling();    // wall pressures of the start time for wall probes
    functions.execute(solver.data(), false);

    const double t0 = solver.time();
    const std::int64_t step0 = solver.timeIndex();
    const double n = static_cast<double>(solver.particles().size());
    const bool tty = isatty(fileno(stderr));
    const auto wall0 = Clock::now();
    auto lastReport = wall0;
    auto lastWriteWall = wall0;
    std::int64_t lastWriteStep = step0;

    // write times are startTime + k writeInterval (OpenFOAM), also after a
    // restart from a time off that grid, and the extra writeTimes
    double tWrite = ctrl.nextWriteTime(t0);
    const double eps = 1e-9 * std::max(1.0, ctrl.endTime);

    Info << "Starting time loop\n";
    while (solver.time() < ctrl.endTime - eps)
    {
        double dt = ctrl.adjustTimeStep
                  ? std::min(solver.maxDeltaT(ctrl.maxCo), ctrl.maxDeltaT)
                  : ctrl.deltaT;
        if (solver.timeIndex() == 0 && ctrl.adjustTimeStep) dt = std::min(dt, ctrl.deltaT);
        // hit write times and the end time exactly (spread the remainder over steps)
        double target = ctrl.endTime;
        if (ctrl.writeControl == WriteControl::adjustableRunTime) target = std::min(target, tWrite);
        if (ctrl.adjustTimeStep || ctrl.writeControl == WriteControl::adjustableRunTime || target == ctrl.endTime)
        {
            const double remaining = target - solver.time();
            if (remaining < dt * (1.0 + 1e-9)) dt = remaining;
            else if (ctrl.adjustTimeStep && remaining < 2.0 * dt) dt = 0.5 * remaining;
        }

        solver.preSolve();
        solver.boundaryPressure();
        solver.forces();
        solver.integrate(dt);
        solver.postSolve();
        functions.execute(solver.data(), false);

        bool doWrite = false;
        if (ctrl.writeControl == WriteControl::timeStep)
            doWrite = (solver.timeIndex() - step0) % static_cast<std::int64_t>(ctrl.writeInterval) == 0;
        else if (solver.time() >= tWrite - eps)
        {
            doWrite = true;
            tWrite = ctrl.nextWriteTime(solver.time());
        }
        const bool last = solver.time() >= ctrl.endTime - eps;
        if (doWrite || last)
        {
            writer.write(solver, false);
            functions.write();
            const auto now = Clock::now();
            const double w = std::chrono::duration<double>(now - lastWriteWall).count();
            const double pss = w > 0 ? n * static_cast<double>(solver.timeIndex() - lastWriteStep) / w : 0.0;
            if (tty) Info << "\r\033[K";
            Info << "Write time " << timeName(solver.time()) << ": step " << solver.timeIndex()
                 << ", dt " << std::setprecision(4) << solver.info().dt << std::setprecision(6)
                 << ", " << std::scientific << std::setprecision(3) << pss << std::defaultfloat
                 << std::setprecision(6) << " particle-steps/s\n";
            lastWriteWall = now;
            lastWriteStep = solver.timeIndex();
        }

        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - lastReport).count() > (tty ? 1.0 : 10.0))
        {
            lastReport = now;
            const double w = std::chrono::duration<double>(now - wall0).count();
            const double steps = static_cast<double>(solver.timeIndex() - step0);
            const double simRate = (solver.time() - t0) / w;
            const double eta = simRate > 0 ? (ctrl.endTime - solver.time()) / simRate : -1;
            std::ostringstream os;
            const double frac = (solver.time() - t0) / std::max(ctrl.endTime - t0, 1e-300);
            const int bars = static_cast<int>(20 * std::clamp(frac, 0.0, 1.0));
            os << "[" << std::string(bars, '#') << std::string(20 - bars, '.') << "] "
               << "t = " << std::setprecision(5) << solver.time() << " s, step " << solver.timeIndex()
               << ", dt " << std::setprecision(3) << solver.info().dt
               << ", " << std::scientific << std::setprecision(3) << n * steps / w << std::defaultfloat
               << " particle-steps/s, ETA " << formatDuration(eta);
            if (tty) Info << "\r\033[K" << os.str() << std::flush;
            else Info << os.str() << "\n";
        }
    }
    functions.write();

    const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    const double steps = static_cast<double>(solver.timeIndex() - step0);
    if (tty) Info << "\r\033[K";
    Info << "\nRun summary: " << static_cast<long>(n) << " particles, " << static_cast<long>(steps)
         << " steps, " << std::setprecision(4) << wall << " s wall, " << std::scientific << std::setprecision(3)
         << (wall > 0 ? n * steps / wall : 0.0) << std::defaultfloat << " particle-steps/s, "
         << std::setprecision(4) << (solver.time() > t0 ? wall / (solver.time() - t0) : 0.0)
         << " wall s per simulated s, " << omp_get_max_threads() << " thread(s)\n";
    if (solver.wallGuard().active())
        Info << "Wall penetration guard: " << solver.wallGuard().corrections()
             << " particle corrections (minWallDistance " << solver.wallGuard().minWallDistance() << " dx)\n";
    Info << "End\n";
    return 0;
}

} // namespace sph
