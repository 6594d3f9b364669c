/*---------------------------------------------------------------------------*\
  twoPhaseSph: ArgList

  OpenFOAM-style command line: single-dash options ("-case DIR", "-latestTime",
  "-time 0.1,0.5:1"), then positional arguments. Standard options, present in
  every executable: -case DIR (default "."), -help.

  Every main() is short:

    #include "ArgList.H"
    #include "myAppUsage.H"     // generated from the header comment of main.C
    int main(int argc, char** argv)
    {
        return sph::runApplication(argc, argv, applicationUsage,
            {{"latestTime", "", "Only the latest time"}},
            [](const sph::ArgList& args) { ...; return 0; });
    }

  runApplication: -help prints the usage text (the header comment of main.C)
  and a generated options table to stdout, exit 0; UsageError -> message and
  options on stderr, exit 2; FatalError (or any other exception) ->
  "--> FATAL ERROR: <message>" on stderr, exit 1.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Error.H"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace sph
{

struct OptionSpec
{
    std::string name;      //!< without the dash: "time"
    std::string argName;   //!< "" for a flag, else shown as <argName>
    std::string help;
};

class ArgList
{
public:
    //- Parse the command line. UsageError on unknown options, a missing
    //  option argument or a wrong number of positional arguments (not
    //  checked when -help is given); FatalError if -case names no directory.
    //  nPositional: the exact number of positional arguments.
    ArgList(int argc, char** argv, const std::string& usage, std::vector<OptionSpec> options,
            int nPositional = 0);

    //- Option given? (name without the dash)
    bool found(const std::string& opt) const;

    //- Argument of an option; UsageError if absent
    std::string get(const std::string& opt) const;

    //- Option argument converted to T (double, int, std::int64_t,
    //  std::string);
    //  UsageError if it does not convert
    template<class T> T getOrDefault(const std::string& opt, const T& deflt) const
    {
        static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>
                      || std::is_same_v<T, std::string>,
                      "ArgList::getOrDefault<T>: T must be double, int, std::int64_t or std::string");
        return optionValue<T>(opt, deflt);
    }
    std::string getOrDefault(const std::string& opt, const char* deflt) const
    {
        return getOrDefault<std::string>(opt, std::string(deflt));
    }

    //- Case directory (-case, default "."), lexically normalised
    const std::filesystem::path& caseDir() const { return caseDir_; }

    const std::vector<std::string>& positional() const { return positional_; }

    //- Executable name (no directory)
    const std::string& executable() const { return executable_; }

    //- The whole command line as typed (for the banner and logs)
    std::string commandLine() const;

    //- Usage text + options table (what -help prints)
    std::string helpText() const;

    //- Options table only
    std::string optionsTable() const;

private:
    std::string executable_;
    std::string usage_;
    std::vector<OptionSpec> specs_;
    std::vector<std::pair<std::string, std::string>> given_;   // name, argument
    std::vector<std::string> positional_;
    std::vector<std::string> argv_;
    std::filesystem::path caseDir_ = ".";

    const OptionSpec* spec(const std::string& name) const;
    template<class T> T optionValue(const std::string& opt, const T& deflt) const;   // ArgList.C
};

//- Run body with the parsed arguments; see the header comment for the
//  handling of -help and errors. Returns the exit status.
int runApplication(int argc, char** argv, const std::string& usage, std::vector<OptionSpec> options,
                   const std::function<int(const ArgList&)>& body, int nPositional = 0);

//- Banner (executable, version, command, date, time, host, PID, case,
//  threads) on stderr
void printBanner(const std::string& executable, const ArgList& args);

} // namespace sph
