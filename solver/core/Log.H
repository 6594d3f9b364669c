/*---------------------------------------------------------------------------*\
  twoPhaseSph: Log

  OpenFOAM-style log helpers. The log (banner, progress, warnings) goes to
  stdout, as OpenFOAM's does (`twoPhaseSph > log`, `| tee log`), except in an
  executable whose stdout carries data (probeParticles -stdout, chebyshevFilter,
  sphDictionary): there it goes to stderr, so that the data can be piped.
  Fatal and usage errors always go to stderr. DESIGN.md section 7 put every
  log on stderr; changed 2026-12-17 (issue 15): a solver has no data on
  stdout, and users redirect its stdout.

    sph::Info << "Time = " << t << '\n';
    sph::warning("system/controlDict:12: writeInterval: smaller than deltaT");

\*---------------------------------------------------------------------------*/
#pragma once

#include <iostream>
#include <string>

namespace sph
{

//- Log stream: stderr until logToStdout(true)
inline std::ostream Info(std::cerr.rdbuf());

//- The log to stdout (on) or stderr (off; the default): an executable
//  without data on stdout calls it at its start
void logToStdout(bool on);

//- Print "--> WARNING: <message>" to the log (as printableMessage)
void warning(const std::string& message);

//- A message fit for a terminal: control characters other than newline and
//  tab as '?', and at most about 2,000 characters (the start and the end
//  kept): messages quote what they read, which may be binary garbage or a
//  100,000-character key
std::string printableMessage(const std::string& message);

//- The toolkit version, "0.1.0"
const char* version();

} // namespace sph
