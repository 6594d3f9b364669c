/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParallelRun

  What `mpirun -np N twoPhaseSph -parallel` adds to the driver loop
  (CaseRunner.C; the solver's side is SphSolver's SphParallel and
  ParticleExchange.H):

  - the start: rank r reads processor<r>/<time>/particles.h5 (decomposeParticles
    or a parallel run's write; startFrom latestTime takes the newest time of
    processor0 on every rank), its fluid particles and, from every rank, the
    wall and body particles (replicated);
  - what a rank writes: its own particles, i.e. its fluid and the walls in
    its box, to processor<r>/<time>/particles.h5 (reconstructParticles puts
    them together);
  - the whole state on rank 0 (StateGather): every rank's own particles in id
    order with the totals summed (wall work and impulses, the guard's
    corrections and impulse, the wall force and power), for the function
    objects and the VTK files, which rank 0 alone writes, as a serial run
    does (the same postProcessing and VTK files).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Communicator.H"
#include "ControlDict.H"
#include "SphSolver.H"

#include <filesystem>

namespace sph
{

//- This rank's solver at the start of a parallel run
SphSolver startParallelSolver(const std::filesystem::path& caseDir, const ControlDict& ctrl, const Communicator& comm);

//- The indices of this rank's own particles: its fluid (no halos) and the
//  walls in its box
std::vector<std::size_t> ownParticles(const SphSolver& s);

//- This rank's state file of the current time: processor<r>/<time>/particles.h5
void writeProcessorState(const std::filesystem::path& file, const SphSolver& s);

class StateGather
{
    const Communicator& comm_;
    SolverData whole_;

public:
    explicit StateGather(const Communicator& comm) : comm_(comm) {}
    //- Serial: s.data(). Parallel (collective): on rank 0 every rank's own
    //  particles in id order with the summed totals; on the others an empty state
    const SolverData& gather(const SphSolver& s);
};

} // namespace sph
