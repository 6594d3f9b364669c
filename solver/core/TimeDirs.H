/*---------------------------------------------------------------------------*\
  twoPhaseSph: TimeDirs

  Time directories of a case, as in OpenFOAM: a directory whose whole name is
  a number ("0", "0.1", "1e-05") holds the state at that time.

  timeName(t): the directory name for time t, general format with 6
  significant digits by default (0 -> "0", 0.1 -> "0.1", 1e-05 -> "1e-05").
  listTimeDirs(case): every time directory, sorted by value.
  selectTimes(case, args): honours the options
      -time LIST      comma list of times and closed ranges a:b (also a: and
                      :b): "0.1,0.5:1.5,2"; times match with a relative
                      tolerance of 1e-6
      -latestTime     only the newest time
      -noZero         leave out time 0 (where the application declares it)
  (the application declares the options it supports in its OptionSpec list);
  without them all times. FatalError (listing the available times) when a
  -time / -latestTime selection matches nothing.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArgList.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

struct TimeDir
{
    double value;
    std::string name;
    std::filesystem::path path;
};

//- Directory name of time t ("%.*g", precision significant digits)
std::string timeName(double t, int precision = 6);

//- Numeric-named subdirectories of caseDir, sorted ascending;
//  FatalError if caseDir is not a directory
std::vector<TimeDir> listTimeDirs(const std::filesystem::path& caseDir);

//- The times chosen by -time / -latestTime / -noZero (default: all)
std::vector<TimeDir> selectTimes(const std::filesystem::path& caseDir, const ArgList& args);

//- Standard option specs for time selection: -time LIST, -latestTime, -noZero
std::vector<OptionSpec> timeSelectionOptions();

} // namespace sph
