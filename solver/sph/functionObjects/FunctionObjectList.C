#include "FunctionObject.H"

#include "Cavity.H"
#include "Energy.H"
#include "Error.H"
#include "Extremes.H"
#include "Forces.H"
#include "Interface.H"
#include "Log.H"
#include "PostProcessingFile.H"
#include "Probes.H"
#include "WaveGauges.H"

#include <algorithm>

namespace sph
{
namespace
{

using Constructor = std::unique_ptr<FunctionObject> (*)(const std::string&, const Dictionary&, const SolverData&,
                                                        const SampleOutput&);

template<class T>
std::unique_ptr<FunctionObject> construct(const std::string& name, const Dictionary& dict, const SolverData& d,
                                          const SampleOutput& out)
{
    return std::make_unique<T>(name, dict, d, out);
}

struct TypeEntry
{
    std::string name;
    Constructor make;
};

//- The registration table: every function object type, explicitly
const std::vector<TypeEntry>& typeTable()
{
    static const std::vector<TypeEntry> t = {
        {Probes::typeName, &construct<Probes>},
        {WaveGauges::typeName, &construct<WaveGauges>},
        {Energy::typeName, &construct<Energy>},
        {Extremes::typeName, &construct<Extremes>},
        {Interface::typeName, &construct<Interface>},
        {Cavity::typeName, &construct<Cavity>},
        {Forces::typeName, &construct<Forces>},
    };
    return t;
}

} // namespace


const std::vector<std::string>& FunctionObjectList::typeNames()
{
    static const std::vector<std::string> n = [] {
        std::vector<std::string> v;
        for (const auto& e : typeTable()) v.push_back(e.name);
        return v;
    }();
    return n;
}


FunctionObjectList FunctionObjectList::read(const std::filesystem::path& caseDir, const SolverData& d,
                                            double startTime, const FunctionObjectOptions& opts)
{
    const auto file = caseDir / "system" / "functions";
    if (!std::filesystem::exists(file))
    {
        if (!opts.only.empty())
            throw FatalError(file.string() + ": no such file, so there is no function '" + opts.only + "'");
        return {};
    }
    return fromDictionary(Dictionary::read(file), caseDir, d, startTime, opts);
}


FunctionObjectList FunctionObjectList::fromDictionary(const Dictionary& functions, const std::filesystem::path& caseDir,
                                                      const SolverData& d, double startTime,
                                                      const FunctionObjectOptions& opts)
{
    const SampleOutput out{caseDir, startTime, opts.toStdout, opts.writer, opts.overwrite};
    FunctionObjectList list;
    const auto keys = functions.keys();
    for (const auto& key : keys)
    {
        // the name is a directory under postProcessing/: one safe path component
        if (!isPathWord(key))
            functions.fatal(key, "a function object's name names its directory postProcessing/<name>: letters, "
                                 "digits, _ - + . only, not starting with '.' (no '/', no '..')");
        if (!functions.isDict(key))
            functions.fatal(key, "expected a function object sub-dictionary, e.g. '" + key
                                 + " { type probes; fields (p); probeLocations ((0 0)); }'");
        if (!opts.only.empty() && key != opts.only) continue;
        const Dictionary& dict = functions.subDict(key);
        const std::string type = dict.getChoice("type", typeNames());
        if (opts.only.empty() && !dict.getOrDefault<bool>("enabled", true))
        {
            Info << "Function object " << key << " (" << type << "): disabled\n";
            continue;
        }
        const auto it = std::find_if(typeTable().begin(), typeTable().end(),
                                     [&](const TypeEntry& e) { return e.name == type; });
        list.add(it->make(key, dict, d, out));
        Info << "Function object " << key << " (" << type << ")\n";
    }
    if (!opts.only.empty() && list.empty())
    {
        std::string names;
        for (const auto& k : keys) names += " " + k;
        throw FatalError(functions.file() + ": no function object '" + opts.only + "'; "
                         + (keys.empty() ? std::string("the file defines none") : "defined:" + names));
    }
    return list;
}

} // namespace sph
