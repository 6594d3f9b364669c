/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParticleSubsets

  Helpers of the pre-processing utilities for combining the particles of
  the initial state file <startTime>/particles.h5 (seedParticles writes its
  fluid, makeBoundaryParticles its walls and bodies, each keeping the
  other's): the file's path, the other utility's particles kept from it,
  the new state's header; take a subset, split fluid from wall/body
  particles, put fluid and walls together (fluid first, ids renumbered
  0..N-1), and find fluid particles too close to wall particles.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArgList.H"
#include "ParticleSet.H"
#include "SphSchemes.H"
#include "StateFile.H"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

//- The particle spacing of the utilities: -dx VALUE where given (a
//  UsageError unless a positive number), else particleSpacing of
//  system/sphSchemes
double particleSpacing(const ArgList& args, const SphSchemes& schemes);

//- <startTime>/particles.h5 of the case (startTime of system/controlDict,
//  default 0: ControlDict::readStartTime)
std::filesystem::path initialStateFile(const std::filesystem::path& caseDir);

//- What an existing initial state file holds of the other utility's part
struct KeptParticles
{
    ParticleSet particles;   //!< empty without a file
    StateInfo info;          //!< the file's header (default without a file)
};

//- The fluid (fluid = true) or the wall and body particles of stateFile if
//  it exists, with a message "Keeping N ..." and a warning when they were
//  made with another spacing than dx (naming the utility to rerun)
KeptParticles keepParticles(const std::filesystem::path& stateFile, bool fluid, double dx);

//- The header of a new initial state: the file's time (from its directory
//  name's startTime), step 0, no step size yet, dx, h and the phases
StateInfo initialStateInfo(const std::filesystem::path& caseDir, double dx, double h,
                           const std::vector<std::string>& phaseNames);

//- The particles keep[0], keep[1], ... of p (all fields)
ParticleSet subset(const ParticleSet& p, const std::vector<std::size_t>& keep);

//- Fluid particles of p (fluid = true) or wall and body particles (false)
ParticleSet selectFluid(const ParticleSet& p, bool fluid);

//- fluid then walls, ids renumbered 0..N-1
ParticleSet assemble(const ParticleSet& fluid, const ParticleSet& walls);

//- Indices of the particles of a closer than distance to any particle of b
std::vector<std::size_t> closerThan(const ParticleSet& a, const ParticleSet& b, double distance);

} // namespace sph
