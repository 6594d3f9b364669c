/*---------------------------------------------------------------------------*\
  twoPhaseSph: Log (see Log.H)
\*---------------------------------------------------------------------------*/
#include "Log.H"

#ifndef SPH_VERSION
#define SPH_VERSION "0.1.0"
#endif

namespace sph
{

void logToStdout(bool on)
{
    Info.flush();
    Info.rdbuf(on ? std::cout.rdbuf() : std::cerr.rdbuf());
    // flushed at each output, as stderr was: `tail -f log.twoPhaseSph` follows the run live
    // and the log and a fatal error (stderr) stay in order in a file of both
    Info.setf(std::ios::unitbuf);
}

void warning(const std::string& message)
{
    Info << "--> WARNING: " << message << '\n';
}

const char* version()
{
    return SPH_VERSION;
}

} // namespace sph
