/*---------------------------------------------------------------------------*\
  twoPhaseSph: ParticleBuffer

  Particles as bytes for the messages of a parallel run (halos, migration,
  the gather for output and function objects): every field of the
  ParticleSet, so a particle arrives as it left (bitwise).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Communicator.H"
#include "ParticleSet.H"

namespace sph
{

//- A copy of the particles idx of `from` (in that order)
ParticleSet selectParticles(const ParticleSet& from, const std::vector<std::size_t>& idx);

//- Append the particles idx of p (in that order) to b: a count, then field by field
void packParticles(ByteBuffer& b, const ParticleSet& p, const std::vector<std::size_t>& idx);

//- Append the particles packed in b at offset `at` to p; returns how many
std::size_t unpackParticles(const ByteBuffer& b, std::size_t& at, ParticleSet& p);

} // namespace sph
