/*---------------------------------------------------------------------------*\
  twoPhaseSph: CaseGeometry

  The geometry file of a pre-processing dictionary (system/seedDict,
  system/boundaryDict): key `geometry`, a path relative to the case
  directory (or absolute), loaded by GmshGeometry with a 1D mesh size of
  dx/4. Problems are FatalErrors located at the `geometry` entry.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "GmshGeometry.H"

#include <filesystem>

namespace sph
{

GmshGeometry readCaseGeometry(const Dictionary& dict, const std::filesystem::path& caseDir, double dx,
                              bool verbose = false);

} // namespace sph
