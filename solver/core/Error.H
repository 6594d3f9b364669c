/*---------------------------------------------------------------------------*\
  twoPhaseSph: Error

  The two exception types of the toolkit. Library code throws them; the
  application wrapper runApplication() (ArgList.H) turns them into exit codes:
    FatalError -> "--> FATAL ERROR: <message>" on stderr, exit status 1
                  (bad input files, missing data, diverging runs);
    UsageError -> message and options on stderr, exit status 2
                  (bad command line).
  Messages name the file, the line and the key wherever there is one, in the
  form "<file>:<line>: <key>: <what was expected>".
\*---------------------------------------------------------------------------*/
#pragma once

#include <stdexcept>

namespace sph
{

struct FatalError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

struct UsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

} // namespace sph
