/*---------------------------------------------------------------------------*\
Application
    twoPhaseSph

Description
    Weakly compressible SPH solver for single- and two-phase (water-air)
    free-surface flows with fluid-structure interaction, after Gong, Shao,
    Liu, Wang & Tan (2016), J. Fluids Struct. 65, 155-179: Colagrossi-
    Landrini (2003) formulation, Tait EOS with background pressure,
    artificial viscosity with switch, XSPH, MLS density re-initialisation,
    leapfrog with a CFL time step, and either the dynamic boundary or the
    paper's pressure-interpolation boundary (eq. 15).

Usage
    twoPhaseSph [-case DIR] [-threads N] [-parallel]

    -parallel  one process of a parallel run (mpirun -np N twoPhaseSph
               -parallel, OpenFOAM's way): reads and writes processor<r>/
               of the case (decomposeParticles makes them from a serial
               case, reconstructParticles puts them together); rank 0 writes
               the log, the VTK files and postProcessing/ as a serial run
               does (README, "Running in parallel")

    Reads   system/controlDict, system/sphSchemes, system/functions (optional),
            constant/phaseProperties, constant/g, constant/motionProperties
            (optional: a moving tank, rigid bodies),
            <startTime>/particles.h5 (made by seedParticles and
            makeBoundaryParticles; or a written time with startFrom latestTime)
    Writes  <time>/particles.h5 every write interval (restartable, bitwise),
            VTK/fluid.vtu.series and VTK/walls.vtu.series (open in ParaView),
            postProcessing/<function>/<startTime>/... (system/functions),
            the log on stdout, errors on stderr (runApplication puts both in
            log.twoPhaseSph; twoPhaseSph > log | tee log work as in OpenFOAM);
            a successful run's log ends with "End".

    A progress line (time, step, dt, particle-steps/s, estimated time left)
    is printed every few seconds. A diverging run stops with a message
    naming the step, time and particle; the last written time is kept.

Examples
    twoPhaseSph -case tutorials/hydrostatic/tank
    OMP_NUM_THREADS=2 twoPhaseSph > /dev/null 2> log.twoPhaseSph
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "CaseRunner.H"
#include "twoPhaseSphUsage.H"

int main(int argc, char** argv)
{
    return sph::runApplication(argc, argv, applicationUsage,
        {{"threads", "N", "Number of OpenMP threads (default: OMP_NUM_THREADS or all cores)"},
         {"parallel", "", "Run in parallel: mpirun -np N twoPhaseSph -parallel on the processor directories of "
                          "decomposeParticles"}},
        [](const sph::ArgList& args) { return sph::runCase(args); });
}
