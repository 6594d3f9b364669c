/*---------------------------------------------------------------------------*\
  twoPhaseSph: NumberFormat

  The number formats of the project's text, one function each:

  formatNumber(v)  the shortest text that reads back as the same double
                   ("0.1", "0.30000000000000004"; 0 and -0 as "0"): values a
                   user gave and may copy back (dictionary errors, probe and
                   gauge names, VTK series files).
  columnNumber(v)  "%.10g", any NaN as "nan": columns of postProcessing
                   tables and filtered series (ten digits: more than any
                   sampled quantity has; one spelling of NaN, whatever its
                   sign bit, for the readers of the tables).
  shortNumber(v)   "%.6g": numbers inside messages and header comments
                   ("0.104", not "0.10400000000000001").
  Time directory names are timeName's (TimeDirs.H), as OpenFOAM's.
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>

namespace sph
{

std::string formatNumber(double v);
std::string columnNumber(double v);
std::string shortNumber(double v);

} // namespace sph
