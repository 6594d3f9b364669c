/*---------------------------------------------------------------------------*\
  twoPhaseSph: Log (see Log.H)
\*---------------------------------------------------------------------------*/
#include "Log.H"

#ifndef SPH_VERSION
#define SPH_VERSION "0.1.0"
#endif

namespace sph
{

void warning(const std::string& message)
{
    std::cerr << "--> WARNING: " << message << '\n';
}

const char* version()
{
    return SPH_VERSION;
}

} // namespace sph
