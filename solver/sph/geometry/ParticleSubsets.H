/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParticleSubsets

  Helpers of the pre-processing utilities for combining the particles of
  0/particles.h5: take a subset, split fluid from wall/body particles, put
  fluid and walls together (fluid first, ids renumbered 0..N-1), and find
  fluid particles too close to wall particles.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ParticleSet.H"

#include <cstddef>
#include <vector>

namespace sph
{

//- The particles keep[0], keep[1], ... of p (all fields)
ParticleSet subset(const ParticleSet& p, const std::vector<std::size_t>& keep);

//- Fluid particles of p (fluid = true) or wall and body particles (false)
ParticleSet selectFluid(const ParticleSet& p, bool fluid);

//- fluid then walls, ids renumbered 0..N-1
ParticleSet assemble(const ParticleSet& fluid, const ParticleSet& walls);

//- Indices of the particles of a closer than distance to any particle of b
std::vector<std::size_t> closerThan(const ParticleSet& a, const ParticleSet& b, double distance);

} // namespace sph
