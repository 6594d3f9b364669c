/*---------------------------------------------------------------------------*\
  twoPhaseSph: Log (see Log.H)
\*---------------------------------------------------------------------------*/
#include "Log.H"

#include <algorithm>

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

std::string printableMessage(const std::string& message)
{
    std::string out;
    out.reserve(std::min<std::size_t>(message.size(), 4096));
    for (const char c : message)
    {
        const auto u = static_cast<unsigned char>(c);
        out += (c == '\n' || c == '\t' || (u >= 32 && u != 127)) ? c : '?';
    }
    if (out.size() <= 2000) return out;
    return out.substr(0, 1500) + " ... [" + std::to_string(out.size() - 1800) + " characters left out] ... "
         + out.substr(out.size() - 300);
}

void warning(const std::string& message)
{
    Info << "--> WARNING: " << printableMessage(message) << '\n';
}

const char* version()
{
    return SPH_VERSION;
}

} // namespace sph
