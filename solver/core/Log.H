/*---------------------------------------------------------------------------*\
  twoPhaseSph: Log

  OpenFOAM-style log helpers. Everything here writes to stderr: the banner and
  the log of every executable go to stderr so that data written to stdout can
  be piped (see DESIGN.md section 7).

    sph::Info << "Time = " << t << '\n';
    sph::warning("system/controlDict:12: writeInterval: smaller than deltaT");

\*---------------------------------------------------------------------------*/
#pragma once

#include <iostream>
#include <string>

namespace sph
{

//- Log stream (stderr)
inline std::ostream& Info = std::cerr;

//- Print "--> WARNING: <message>" on stderr
void warning(const std::string& message);

//- The toolkit version, "0.1.0"
const char* version();

} // namespace sph
