/*---------------------------------------------------------------------------*\
  twoPhaseSph: DecomposedState

  A case's state split over processors and put back together: what
  decomposeParticles and reconstructParticles do to each time directory,
  as functions (the unit tests call them without files).

      <case>/processorN/<time>/particles.h5   processor N's particles (every
                                              particle whose position lies in
                                              its box), the StateFile layout
                                              plus processor, nProcessors and
                                              subdomains (StateFile.H)

  Split: each particle goes to the processor whose box holds it, in its
  order in the serial state. The bodies' states are every processor's (each
  integrates them from the reduced loads); the accumulated wall work and
  impulses and the guard's corrections, which are sums over particles, go to
  processor 0 and start at 0 on the others: reconstruction adds them up, so
  a split state put back together gives the serial one exactly (bitwise,
  with the particles in id order).

  Put back: the processors' particles in id order (the solver writes a state
  in its cell order; id order is the order seeding writes, and the one a
  reconstruction of any run can give); the scalar state must agree (time,
  step, dt, dx, h, phase and group names, bodies, the subdomains), and each
  file must be the processor it is named for.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Decomposition.H"
#include "ParticleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

struct ProcessorState
{
    ParticleSet particles;
    StateInfo info;
};

//- processorN directory of a case
std::filesystem::path processorDir(const std::filesystem::path& caseDir, std::size_t n);

//- The case's processor directories processor0 .. processorN-1 (empty if
//  none); FatalError naming the case when the numbering has a gap
std::vector<std::filesystem::path> processorDirs(const std::filesystem::path& caseDir);

//- The serial state split over dec's boxes (one ProcessorState per processor)
std::vector<ProcessorState> decomposeState(const ParticleSet& all, const StateInfo& info, const Decomposition& dec);

//- The processors' states put back together (particles in id order);
//  FatalError naming files[i] when processor i's state does not fit the others
ProcessorState reconstructState(const std::vector<ProcessorState>& parts, const std::vector<std::string>& files);

//- Reorder every field of p by ascending id
void sortById(ParticleSet& p);

} // namespace sph
