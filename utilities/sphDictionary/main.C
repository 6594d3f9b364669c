/*---------------------------------------------------------------------------*\
  Application
      sphDictionary

  Description
      Read or set entries of a dictionary file from the command line, for
      scripts (like OpenFOAM's foamDictionary). Setting an entry edits the
      text of its value only: comments and formatting elsewhere are kept.
      Values are printed as written (with $macros substituted), one a line,
      to stdout.

  Usage
      sphDictionary [OPTIONS] <file>

      <file> is relative to the case directory (-case, default: .).
      With no option: print the top-level keywords of the dictionary.

      -entry <name>        print the value of the entry; <name> is scoped
                           with '/' (boundary/type)
      -entry <name> -set <value>
                           set the value (the entry, and missing
                           sub-dictionaries, are added if missing)
      -keywords            print the keywords of the -entry dictionary (or of
                           the file)
      -value               print only the value (the default with -entry)

  Examples
      sphDictionary system/controlDict
      sphDictionary -entry endTime system/controlDict
      sphDictionary -entry boundary/type system/sphSchemes
      sphDictionary -entry boundary -keywords system/sphSchemes
      sphDictionary -entry endTime -set 2.5 system/controlDict
      sphDictionary -case tutorials/damBreak/zhou1999 -entry value \
          -set '(0 -9.81)' constant/g

  Exit status
      0 success, 1 error in the file (the message names file, line and key),
      2 bad command line.
\*---------------------------------------------------------------------------*/
#include "ArgList.H"
#include "Dictionary.H"
#include "sphDictionaryUsage.H"

#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{

std::vector<std::string> splitScoped(const std::string& name)
{
    std::vector<std::string> parts;
    std::istringstream s(name);
    std::string p;
    while (std::getline(s, p, '/')) if (!p.empty()) parts.push_back(p);
    if (parts.empty()) throw sph::UsageError("option '-entry': empty entry name");
    return parts;
}

int run(const sph::ArgList& args)
{
    fs::path file = args.positional()[0];
    if (file.is_relative()) file = args.caseDir() / file;

    if (args.found("keywords") && args.found("value"))
        throw sph::UsageError("use either -keywords or -value, not both");

    if (args.found("set"))
    {
        if (!args.found("entry")) throw sph::UsageError("option '-set' needs '-entry <name>'");
        if (args.found("keywords") || args.found("value"))
            throw sph::UsageError("option '-set' cannot be combined with -keywords or -value");
        sph::setEntryInFile(file, args.get("entry"), args.get("set"));
        return 0;
    }

    const sph::Dictionary dict = sph::Dictionary::read(file);
    const sph::Dictionary* d = &dict;

    if (args.found("entry"))
    {
        const std::vector<std::string> parts = splitScoped(args.get("entry"));
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) d = &d->subDict(parts[i]);
        if (args.found("keywords"))
            d = &d->subDict(parts.back());
        else
        {
            std::cout << d->rawValue(parts.back()) << '\n';
            return 0;
        }
    }
    for (const auto& k : d->keys()) std::cout << k << '\n';
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sph::runApplication(argc, argv, applicationUsage,
        {
            {"entry", "name", "Entry to select, scoped with '/': boundary/type"},
            {"set", "value", "Set the value of the -entry (added if missing); keeps comments"},
            {"keywords", "", "Print the keywords of the -entry dictionary (or of the file)"},
            {"value", "", "Print only the value of the -entry (the default)"}
        },
        run, 1);
}
