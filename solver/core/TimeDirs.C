/*---------------------------------------------------------------------------*\
  twoPhaseSph: TimeDirs (see TimeDirs.H)
\*---------------------------------------------------------------------------*/
#include "TimeDirs.H"
#include "Log.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{

namespace
{

//- Whole name is a decimal number ([+-]digits[.digits][e[+-]digits])
bool parseTime(const std::string& s, double& v)
{
    if (s.empty() || s.find_first_not_of("0123456789.eE+-") != std::string::npos) return false;
    if (s.find_first_of("0123456789") == std::string::npos) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && std::isfinite(v);
}

bool sameTime(double t, double v)
{
    return t == v || std::abs(t - v) <= 1e-6 * std::max(std::abs(t), std::abs(v));
}

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string available(const std::vector<TimeDir>& all)
{
    if (all.empty()) return "none";
    std::string s;
    for (const auto& t : all) s += (s.empty() ? "" : " ") + t.name;
    return s;
}

std::string shownCase(const fs::path& p)
{
    const std::string s = p.lexically_normal().generic_string();
    return s.empty() ? "." : s;
}

} // namespace

std::string timeName(double t, int precision)
{
    if (t == 0.0) return "0";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", std::clamp(precision, 1, 17), t);
    return buf;
}

std::vector<TimeDir> listTimeDirs(const fs::path& caseDir)
{
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        throw FatalError("case directory '" + shownCase(caseDir) + "' does not exist");
    std::vector<TimeDir> times;
    for (const auto& d : fs::directory_iterator(caseDir, ec))
    {
        std::error_code ec2;
        if (!d.is_directory(ec2)) continue;
        const std::string name = d.path().filename().string();
        double v = 0;
        if (parseTime(name, v)) times.push_back({v, name, d.path()});
    }
    if (ec) throw FatalError("cannot read case directory '" + shownCase(caseDir) + "': " + ec.message());
    std::sort(times.begin(), times.end(), [](const TimeDir& a, const TimeDir& b) {
        return a.value < b.value || (a.value == b.value && a.name < b.name); });
    return times;
}

std::vector<TimeDir> selectTimes(const fs::path& caseDir, const ArgList& args)
{
    const std::vector<TimeDir> all = listTimeDirs(caseDir);
    std::vector<char> pick(all.size(), 0);
    bool selecting = false;
    std::string what;

    if (args.found("time"))
    {
        selecting = true;
        const std::string list = args.get("time");
        what = "-time '" + list + "'";
        std::istringstream s(list);
        std::string item;
        while (std::getline(s, item, ','))
        {
            item = trim(item);
            if (item.empty()) continue;
            const auto colon = item.find(':');
            if (colon == std::string::npos)
            {
                double v = 0;
                if (!parseTime(item, v))
                    throw UsageError("option '-time': cannot read '" + item
                                     + "' as a time (expected e.g. -time '0.1,0.5:1.5')");
                bool any = false;
                for (std::size_t i = 0; i < all.size(); ++i)
                    if (sameTime(all[i].value, v)) { pick[i] = 1; any = true; }
                if (!any) warning("-time: no time directory " + item + " in case '" + shownCase(caseDir) + "'");
            }
            else
            {
                const std::string a = trim(item.substr(0, colon)), b = trim(item.substr(colon + 1));
                double lo = -std::numeric_limits<double>::infinity();
                double hi = std::numeric_limits<double>::infinity();
                if ((!a.empty() && !parseTime(a, lo)) || (!b.empty() && !parseTime(b, hi))
                    || b.find(':') != std::string::npos)
                    throw UsageError("option '-time': cannot read '" + item
                                     + "' as a time range a:b (expected e.g. -time '0.5:1.5')");
                for (std::size_t i = 0; i < all.size(); ++i)
                {
                    const double t = all[i].value;
                    if ((t >= lo || sameTime(t, lo)) && (t <= hi || sameTime(t, hi))) pick[i] = 1;
                }
            }
        }
    }
    if (args.found("latestTime"))
    {
        selecting = true;
        what += std::string(what.empty() ? "" : " ") + "-latestTime";
        if (!all.empty()) pick.back() = 1;
    }
    if (!selecting) std::fill(pick.begin(), pick.end(), 1);
    if (args.found("noZero"))
        for (std::size_t i = 0; i < all.size(); ++i) if (all[i].value == 0.0) pick[i] = 0;

    std::vector<TimeDir> chosen;
    for (std::size_t i = 0; i < all.size(); ++i) if (pick[i]) chosen.push_back(all[i]);
    if (selecting && chosen.empty())
        throw FatalError("case '" + shownCase(caseDir) + "': no time directory matches " + what
                         + "; available times: " + available(all));
    return chosen;
}

std::vector<OptionSpec> timeSelectionOptions()
{
    return {
        {"time", "list", "Times to process: comma list of times and ranges a:b, e.g. '0.1,0.5:1'"},
        {"latestTime", "", "Only the latest time"},
        {"noZero", "", "Leave out time 0"}
    };
}

} // namespace sph
