/*---------------------------------------------------------------------------*\
  twoPhaseSph: CaseRunner

  The driver loop of the twoPhaseSph application: read the case, pick the
  start time, loop maxDeltaT -> preSolve -> boundary pressure -> forces ->
  integrate -> postSolve -> function objects -> write, report progress and
  throughput (particle-steps per second = particles x steps / wall s).
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArgList.H"

namespace sph
{

int runCase(const ArgList& args);

} // namespace sph
