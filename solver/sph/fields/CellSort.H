/*---------------------------------------------------------------------------*\
  twoPhaseSph: CellSort

  Keeps the particles of a SolverData in cell order: bins them with the cell
  list (counting sort, stable) and, when the order changed, gathers every
  field of the ParticleSet into the new order in parallel (no allocation:
  SolverData holds one scratch buffer per field type). Afterwards the cell
  ranges refer to the particle indices and indexOfId is current. With
  SolverData::canonicalOrder (a parallel run) a cell's particles are in id
  order, whatever order they arrived in.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

namespace sph
{

//- Bin and reorder the particles by cell
void sortParticlesByCell(SolverData& d);

//- indexOfId[id] = current index of the particle with that id
void updateParticleIndex(SolverData& d);

} // namespace sph
