/*---------------------------------------------------------------------------*\
  twoPhaseSph: ArgList (see ArgList.H)
\*---------------------------------------------------------------------------*/
#include "ArgList.H"
#include "Log.H"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <type_traits>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <thread>

#include <unistd.h>

namespace fs = std::filesystem;

namespace sph
{

namespace
{

std::vector<OptionSpec> withStandard(std::vector<OptionSpec> options)
{
    std::vector<OptionSpec> s{{"case", "dir", "Case directory (default: the current directory)"}};
    for (auto& o : options)
        if (o.name != "case" && o.name != "help") s.push_back(std::move(o));
    s.push_back({"help", "", "Print the usage and exit"});
    return s;
}

std::string table(const std::vector<OptionSpec>& specs)
{
    std::vector<std::string> left;
    std::size_t w = 0;
    for (const auto& s : specs)
    {
        left.push_back("  -" + s.name + (s.argName.empty() ? "" : " <" + s.argName + ">"));
        w = std::max(w, left.back().size());
    }
    std::string out;
    for (std::size_t i = 0; i < specs.size(); ++i)
        out += left[i] + std::string(w + 3 - left[i].size(), ' ') + specs[i].help + "\n";
    return out;
}

std::string validList(const std::vector<OptionSpec>& specs)
{
    std::string s;
    for (const auto& o : specs) s += (s.empty() ? "-" : ", -") + o.name;
    return s;
}

bool looksNumeric(const std::string& a)
{
    return a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.');
}

std::string trimRight(std::string s)
{
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s;
}

std::string shellQuote(const std::string& a)
{
    if (!a.empty() && a.find_first_of(" \t\n'\"$\\*?;&|<>()[]{}") == std::string::npos) return a;
    std::string r = "'";
    for (char c : a) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return r + "'";
}

} // namespace

ArgList::ArgList(int argc, char** argv, const std::string& usage, std::vector<OptionSpec> options,
                 int nPositional)
:
    usage_(usage),
    specs_(withStandard(std::move(options)))
{
    executable_ = argc > 0 && argv[0] ? fs::path(argv[0]).filename().string() : std::string("application");
    for (int i = 0; i < argc; ++i) argv_.emplace_back(argv[i]);

    bool help = false;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "-help" || std::string(argv[i]) == "--help") help = true;

    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a.size() < 2 || a[0] != '-' || looksNumeric(a))
        {
            positional_.push_back(a);
            continue;
        }
        const std::string name = a.substr(a[1] == '-' ? 2 : 1);
        const OptionSpec* s = spec(name);
        if (!s)
        {
            if (help) continue;
            throw UsageError("unknown option '" + a + "'; valid options: " + validList(specs_));
        }
        std::string value;
        if (!s->argName.empty())
        {
            if (i + 1 >= argc)
            {
                if (help) break;
                throw UsageError("option '-" + name + "' needs an argument <" + s->argName + ">");
            }
            value = argv[++i];
        }
        auto it = std::find_if(given_.begin(), given_.end(), [&](const auto& g) { return g.first == name; });
        if (it != given_.end()) it->second = value;   // the last one counts
        else given_.emplace_back(name, value);
    }
    if (help) return;

    if (nPositional >= 0 && positional_.size() != static_cast<std::size_t>(nPositional))
    {
        std::string msg = "expected " + std::to_string(nPositional) + " argument"
                        + (nPositional == 1 ? "" : "s") + ", found " + std::to_string(positional_.size());
        for (std::size_t i = 0; i < positional_.size(); ++i) msg += (i ? " '" : ": '") + positional_[i] + "'";
        throw UsageError(msg);
    }

    if (found("case"))
    {
        const std::string c = get("case");
        fs::path p = fs::path(c).lexically_normal();
        if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
        if (p.empty()) p = ".";
        std::error_code ec;
        if (!fs::is_directory(p, ec))
            throw FatalError("case directory '" + c + "' does not exist");
        caseDir_ = p;
    }
}

const OptionSpec* ArgList::spec(const std::string& name) const
{
    for (const auto& s : specs_) if (s.name == name) return &s;
    return nullptr;
}

bool ArgList::found(const std::string& opt) const
{
    return std::any_of(given_.begin(), given_.end(), [&](const auto& g) { return g.first == opt; });
}

std::string ArgList::get(const std::string& opt) const
{
    for (const auto& g : given_) if (g.first == opt) return g.second;
    throw UsageError("option '-" + opt + "' is required");
}

namespace
{

std::int64_t toInteger(const std::string& opt, const std::string& v)
{
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno == ERANGE)
        throw UsageError("option '-" + opt + "': expected an integer, found '" + v + "'");
    return i;
}

} // namespace

template<class T> T ArgList::optionValue(const std::string& opt, const T& deflt) const
{
    if (!found(opt)) return deflt;
    const std::string v = get(opt);
    if constexpr (std::is_same_v<T, std::string>)
    {
        return v;
    }
    else if constexpr (std::is_same_v<T, double>)
    {
        char* end = nullptr;
        errno = 0;
        const double d = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || errno == ERANGE)
            throw UsageError("option '-" + opt + "': expected a number, found '" + v + "'");
        return d;
    }
    else if constexpr (std::is_same_v<T, std::int64_t>)
    {
        return toInteger(opt, v);
    }
    else
    {
        static_assert(std::is_same_v<T, int>, "ArgList::getOrDefault: double, int, std::int64_t or std::string");
        const std::int64_t i = toInteger(opt, v);
        if (i < INT32_MIN || i > INT32_MAX)
            throw UsageError("option '-" + opt + "': integer out of range: " + v);
        return static_cast<int>(i);
    }
}

template std::string ArgList::optionValue<std::string>(const std::string&, const std::string&) const;
template double ArgList::optionValue<double>(const std::string&, const double&) const;
template int ArgList::optionValue<int>(const std::string&, const int&) const;
template std::int64_t ArgList::optionValue<std::int64_t>(const std::string&, const std::int64_t&) const;

std::string ArgList::commandLine() const
{
    std::string s;
    for (std::size_t i = 0; i < argv_.size(); ++i)
        s += (i ? " " : "") + (i ? shellQuote(argv_[i]) : executable_);
    return s;
}

std::string ArgList::optionsTable() const
{
    return table(specs_);
}

std::string ArgList::helpText() const
{
    std::string u = trimRight(usage_);
    if (u.empty()) u = "Usage: " + executable_ + " [OPTIONS]";
    return u + "\n\nOptions:\n" + optionsTable();
}

int runApplication(int argc, char** argv, const std::string& usage, std::vector<OptionSpec> options,
                   const std::function<int(const ArgList&)>& body, int nPositional)
{
    const std::string exe = argc > 0 && argv[0] ? fs::path(argv[0]).filename().string() : std::string("application");
    const std::vector<OptionSpec> specs = withStandard(options);
    try
    {
        ArgList args(argc, argv, usage, std::move(options), nPositional);
        if (args.found("help"))
        {
            std::cout << args.helpText() << std::flush;
            return 0;
        }
        return body(args);
    }
    catch (const UsageError& e)
    {
        Info.flush();
        std::cout.flush();
        std::cerr << exe << ": " << printableMessage(e.what()) << "\n\nOptions:\n" << table(specs)
                  << "\nRun '" << exe << " -help' for the full usage.\n";
        return 2;
    }
    catch (const FatalError& e)
    {
        Info.flush();   // the log (stdout) before the error (stderr): in order in a log file of both
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: " << printableMessage(e.what()) << "\n" << std::flush;
        return 1;
    }
    catch (const std::exception& e)
    {
        Info.flush();
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: " << printableMessage(e.what()) << "\n" << std::flush;
        return 1;
    }
}

void printBanner(const std::string& executable, const ArgList& args)
{
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char date[64], clock[64];
    std::strftime(date, sizeof(date), "%b %d %Y", &tm);
    std::strftime(clock, sizeof(clock), "%H:%M:%S", &tm);
    char host[256] = "unknown";
    if (gethostname(host, sizeof(host) - 1) != 0) std::snprintf(host, sizeof(host), "unknown");

    std::string threads;
    if (const char* omp = std::getenv("OMP_NUM_THREADS"); omp && *omp)
        threads = std::string(omp) + " (OMP_NUM_THREADS)";
    else
        threads = std::to_string(std::max(1u, std::thread::hardware_concurrency())) + " (hardware)";

    std::error_code ec;
    fs::path caseAbs = fs::absolute(args.caseDir(), ec).lexically_normal();
    if (!caseAbs.has_filename() && caseAbs.has_parent_path()) caseAbs = caseAbs.parent_path();

    const std::string rule(77, '-');
    std::string title = "twoPhaseSph " + std::string(version()) + " : two-phase weakly compressible SPH (2D)";
    Info << "/*" << rule << "*\\\n"
         << "| " << title << std::string(title.size() < 76 ? 76 - title.size() : 0, ' ') << "|\n"
         << "\\*" << rule << "*/\n"
         << "Build    : " << version() << '\n'
         << "Exec     : " << (executable.empty() ? args.executable() : executable)
         << args.commandLine().substr(args.executable().size()) << '\n'
         << "Date     : " << date << '\n'
         << "Time     : " << clock << '\n'
         << "Host     : " << host << '\n'
         << "PID      : " << getpid() << '\n'
         << "Case     : " << caseAbs.generic_string() << '\n'
         << "nThreads : " << threads << '\n'
         << "\n// " << std::string(73, '*') << " //\n" << std::flush;
}

} // namespace sph
