#include "PhaseProperties.H"

#include "Error.H"

#include <sstream>

namespace sph
{

PhaseProperties PhaseProperties::read(const std::filesystem::path& caseDir)
{
    return fromDictionary(Dictionary::read(caseDir / "constant" / "phaseProperties"));
}

namespace
{

SoundSpeedRule readRule(const Dictionary& d)
{
    SoundSpeedRule r;
    const std::string type = d.getChoice("type", {"fromDepth", "fromSpeed"});
    r.dict = std::make_shared<const Dictionary>(d);
    if (type == "fromDepth")
    {
        d.checkKeys({"type", "coefficient", "depth"});
        r.type = SoundSpeedRule::Type::fromDepth;
        r.coefficient = d.getOrDefaultInRange<double>("coefficient", 20.0, 1.0, 1e4);
        r.depth = d.getOrDefaultInRange<double>("depth", 0.0, 1e-9, 1e6);
    }
    else
    {
        d.checkKeys({"type", "speed", "mach"});
        r.type = SoundSpeedRule::Type::fromSpeed;
        r.speed = d.getInRange<double>("speed", 1e-9, 1e6);
        r.mach = d.getOrDefaultInRange<double>("mach", 0.1, 1e-4, 0.5);
    }
    return r;
}

} // namespace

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
        d.checkKeys({"rho0", "gamma", "B", "c0", "soundSpeed", "nu"});
        Phase ph;
        ph.name = n;
        ph.rho0 = d.getInRange<double>("rho0", 1e-6, 1e6);
        ph.gamma = d.getOrDefaultInRange<double>("gamma", n == "air" ? 1.4 : 7.0, 1.0, 20.0);
        const int given = int(d.found("B")) + int(d.found("c0")) + int(d.found("soundSpeed"));
        if (given != 1)
            d.fatal(d.found("B") ? "B" : d.found("c0") ? "c0" : "soundSpeed",
                    "give exactly one of 'B' [Pa], 'c0' [m/s] or 'soundSpeed { type fromDepth; }'");
        std::optional<SoundSpeedRule> rule;
        if (d.found("soundSpeed"))
        {
            rule = readRule(d.subDict("soundSpeed"));
            if (rule->type == SoundSpeedRule::Type::fromSpeed) ph.c0 = rule->speed / rule->mach;
            else { ph.c0 = std::nan(""); pp.resolved_ = false; }
            ph.B = ph.rho0 * ph.c0 * ph.c0 / ph.gamma;
        }
        else if (d.found("B"))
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
        pp.rules_.push_back(rule);
    }
    return pp;
}

void PhaseProperties::resolveSoundSpeeds(double depth, const Vector2& g, const std::string& depthSource)
{
    const double gMag = std::hypot(g[0], g[1]);
    for (std::size_t i = 0; i < phases_.size(); ++i)
    {
        auto& r = rules_[i];
        if (!r || r->type != SoundSpeedRule::Type::fromDepth) continue;
        const double H = r->depth > 0.0 ? r->depth : depth;
        if (!(H > 0.0))
            r->dict->fatal("type", "fromDepth needs the liquid's depth, and " + depthSource
                           + " records none (seeded before soundSpeed existed, or no region of the liquid '"
                           + phases_[std::size_t(liquid())].name + "'): re-run seedParticles, or give 'depth' [m]");
        if (!(gMag > 0.0))
            r->dict->fatal("type", "fromDepth needs gravity (constant/g is zero): use 'type fromSpeed' or 'c0'");
        r->usedDepth = H;
        Phase& ph = phases_[i];
        ph.c0 = r->coefficient * std::sqrt(gMag * H);
        ph.B = ph.rho0 * ph.c0 * ph.c0 / ph.gamma;
    }
    resolved_ = true;
}

std::string PhaseProperties::describeSoundSpeeds() const
{
    std::ostringstream os;
    for (std::size_t i = 0; i < phases_.size(); ++i)
    {
        const auto& r = rules_[i];
        if (!r) continue;
        const Phase& ph = phases_[i];
        os << "Sound speed of " << ph.name << ": ";
        if (r->type == SoundSpeedRule::Type::fromSpeed)
            os << "fromSpeed, c0 = " << r->speed << " m/s / Mach " << r->mach;
        else
            os << "fromDepth, c0 = " << r->coefficient << " sqrt(g H), H = " << r->usedDepth << " m ("
               << (r->depth > 0.0 ? "given" : "the seeded depth") << ")";
        os << ": c0 " << ph.c0 << " m/s, B " << ph.B << " Pa\n";
    }
    return os.str();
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
