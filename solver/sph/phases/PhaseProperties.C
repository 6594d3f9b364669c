#include "PhaseProperties.H"

#include "Error.H"

namespace sph
{

PhaseProperties PhaseProperties::read(const std::filesystem::path& caseDir)
{
    return fromDictionary(Dictionary::read(caseDir / "constant" / "phaseProperties"));
}

PhaseProperties PhaseProperties::fromDictionary(const Dictionary& dict)
{
    PhaseProperties pp;
    const auto names = dict.get<std::vector<std::string>>("phases");
    if (names.empty()) dict.fatal("phases", "at least one phase is needed, e.g. 'phases (water);'");
    std::vector<std::string> allowed = {"phases", "backgroundPressure"};
    allowed.insert(allowed.end(), names.begin(), names.end());
    dict.checkKeys(allowed);
    pp.chi_ = dict.getOrDefault<double>("backgroundPressure", 0.0);

    for (const auto& n : names)
    {
        const Dictionary& d = dict.subDict(n);
        d.checkKeys({"rho0", "gamma", "B", "c0", "nu"});
        Phase ph;
        ph.name = n;
        ph.rho0 = d.getInRange<double>("rho0", 1e-6, 1e6);
        ph.gamma = d.getOrDefaultInRange<double>("gamma", n == "air" ? 1.4 : 7.0, 1.0, 20.0);
        if (d.found("B") == d.found("c0"))
            d.fatal(d.found("B") ? "B" : "c0", "give exactly one of 'B' [Pa] or 'c0' [m/s]");
        if (d.found("B"))
        {
            ph.B = d.getInRange<double>("B", 1e-12, 1e15);
            ph.c0 = std::sqrt(ph.gamma * ph.B / ph.rho0);
        }
        else
        {
            ph.c0 = d.getInRange<double>("c0", 1e-9, 1e6);
            ph.B = ph.rho0 * ph.c0 * ph.c0 / ph.gamma;
        }
        ph.chi = pp.chi_;
        ph.nu = d.getOrDefaultInRange<double>("nu", 0.0, 0.0, 1e3);
        pp.phases_.push_back(ph);
    }
    return pp;
}

int PhaseProperties::index(const std::string& name) const
{
    for (std::size_t i = 0; i < phases_.size(); ++i)
        if (phases_[i].name == name) return static_cast<int>(i);
    std::string list;
    for (const auto& p : phases_) list += " " + p.name;
    throw FatalError("unknown phase '" + name + "'; phases in constant/phaseProperties:" + list);
}

int PhaseProperties::liquid() const
{
    if (phases_.empty()) return -1;
    std::size_t best = 0;
    for (std::size_t i = 1; i < phases_.size(); ++i)
        if (phases_[i].rho0 > phases_[best].rho0) best = i;
    return static_cast<int>(best);
}

std::vector<std::string> PhaseProperties::names() const
{
    std::vector<std::string> n;
    for (const auto& p : phases_) n.push_back(p.name);
    return n;
}

Vector2 readGravity(const std::filesystem::path& caseDir)
{
    const Dictionary d = Dictionary::read(caseDir / "constant" / "g");
    d.checkKeys({"value", "dimensions"});
    return d.get<Vector2>("value");
}

} // namespace sph
