#include "MotionLaws.H"

#include "Error.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace sph
{

const MotionLaw::Table& MotionLaw::table()
{
    static const Table t("motion", {
        Table::model<OscillatingLinear>(),
        Table::model<OscillatingRotating>(),
        Table::model<TableMotion>(),
        Table::model<ConstantVelocity>(),
    });
    return t;
}

namespace
{

//- A line of the user's file for a message: trimmed, at most 60 characters
std::string truncatedForMessage(const std::string& text)
{
    const auto b = text.find_first_not_of(" \t\r"), e = text.find_last_not_of(" \t\r");
    const std::string t = b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
    return t.size() <= 60 ? t : t.substr(0, 57) + "...";
}

//- A law's keys: its own, `type` and `patches`
std::vector<std::string> lawKeys(std::vector<std::string> own)
{
    own.insert(own.begin(), {"type", "patches"});
    return own;
}

} // namespace

// * * * * * * * * * * * * * * * * Oscillations * * * * * * * * * * * * * * //

Oscillation::Oscillation(const Dictionary& d)
{
    amplitude_ = d.get<double>("amplitude");
    if (d.found("omega") == d.found("period")) d.fatal("omega", "give exactly one of 'omega' [rad/s] or 'period' [s]");
    omega_ = d.found("omega") ? d.getInRange<double>("omega", 0.0, 1e6)
                              : 2.0 * std::numbers::pi / d.getInRange<double>("period", 1e-9, 1e9);
    rampTime_ = d.getOrDefaultInRange<double>("rampTime", 0.0, 0.0, 1e9);
}

void Oscillation::value(double t, double& q, double& q1, double& q2) const
{
    // the ramp r(t), r', r''
    double r = 1, r1 = 0, r2 = 0;
    if (rampTime_ > 0.0 && t < rampTime_)
    {
        const double k = std::numbers::pi / rampTime_;
        r = 0.5 * (1.0 - std::cos(k * t));
        r1 = 0.5 * k * std::sin(k * t);
        r2 = 0.5 * k * k * std::cos(k * t);
    }
    const double w = omega_, ph = w * t;
    // f, f', f'' of the oscillation A sin or A cos
    const double f = amplitude_ * (cosine_ ? std::cos(ph) : std::sin(ph));
    const double f1 = amplitude_ * w * (cosine_ ? -std::sin(ph) : std::cos(ph));
    const double f2 = -w * w * f;
    q = r * f;
    q1 = r1 * f + r * f1;
    q2 = r2 * f + 2.0 * r1 * f1 + r * f2;
}

OscillatingLinear::OscillatingLinear(const Dictionary& d, const std::filesystem::path&)
:   Oscillation((d.checkKeys(lawKeys(coefficientKeys())), d))
{
    const Vector2 e = d.getOrDefault<Vector2>("direction", Vector2{1, 0});
    const double n = std::hypot(e[0], e[1]);
    if (n <= 0) d.fatal("direction", "must not be (0 0)");
    direction_ = {e[0] / n, e[1] / n};
    cosine_ = d.getChoiceOrDefault("function", {"sin", "cos"}, "sin") == "cos";
}

RigidState OscillatingLinear::state(double t) const
{
    RigidState s;
    double q, q1, q2;
    value(t, q, q1, q2);
    s.X = {q * direction_[0], q * direction_[1]};
    s.V = {q1 * direction_[0], q1 * direction_[1]};
    s.A = {q2 * direction_[0], q2 * direction_[1]};
    return s;
}

OscillatingRotating::OscillatingRotating(const Dictionary& d, const std::filesystem::path&)
:   Oscillation((d.checkKeys(lawKeys(coefficientKeys())), d))
{
    origin_ = d.get<Vector2>("origin");
}

RigidState OscillatingRotating::state(double t) const
{
    RigidState s;
    value(t, s.theta, s.omega, s.alpha);
    return s;
}

// * * * * * * * * * * * * * * * * * Table * * * * * * * * * * * * * * * * //

void TableMotion::Spline::fit(std::vector<double> tt, std::vector<double> ff)
{
    t = std::move(tt);
    f = std::move(ff);
    const std::size_t n = t.size();
    m.assign(n, 0.0);
    if (n < 3) return;
    // tridiagonal system for the second derivatives, natural ends (m = 0)
    std::vector<double> c(n, 0.0), r(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
        const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
        const double rhs = (f[i + 1] - f[i]) / h1 - (f[i] - f[i - 1]) / h0;
        const double den = b - a * c[i - 1];
        c[i] = cc / den;
        r[i] = (rhs - a * r[i - 1]) / den;
    }
    for (std::size_t i = n - 2; i >= 1; --i)
    {
        m[i] = r[i] - c[i] * m[i + 1];
        if (i == 1) break;
    }
}

void TableMotion::Spline::eval(double s, double& v, double& d1, double& d2) const
{
    const std::size_t n = t.size();
    if (s <= t.front()) { v = f.front(); d1 = d2 = 0.0; return; }
    if (s >= t.back()) { v = f.back(); d1 = d2 = 0.0; return; }
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin()) - 1;
    const std::size_t j = std::min(i + 1, n - 1);
    const double h = t[j] - t[i], A = (t[j] - s) / h, B = (s - t[i]) / h;
    v = A * f[i] + B * f[j] + ((A * A * A - A) * m[i] + (B * B * B - B) * m[j]) * h * h / 6.0;
    d1 = (f[j] - f[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m[i] + (3.0 * B * B - 1.0) / 6.0 * h * m[j];
    d2 = A * m[i] + B * m[j];
}

TableMotion::TableMotion(const Dictionary& d, const std::filesystem::path& caseDir)
{
    d.checkKeys(lawKeys(coefficientKeys()));
    origin_ = d.getOrDefault<Vector2>("origin", Vector2{0, 0});
    const std::filesystem::path file = caseDir / d.get<std::string>("file");
    std::ifstream in(file);
    if (!in) d.fatal("file", "cannot open " + file.string());
    std::vector<double> tt, xx, yy, th;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;   // blank or comment
        std::istringstream is(line);
        double a, b, c, e;
        std::string extra;
        const auto where = [&] { return file.string() + ":" + std::to_string(lineNo) + ": "; };
        if (!(is >> a >> b >> c >> e) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c) || !std::isfinite(e))
            throw FatalError(where() + "expected four numbers: t x y theta [s m m rad], got '"
                             + truncatedForMessage(line) + "' (comments start with #)");
        if (is >> extra)
            throw FatalError(where() + "more than four columns ('" + truncatedForMessage(extra)
                             + "' after t x y theta [s m m rad]); a comment starts with #");
        if (!tt.empty() && !(a > tt.back()))
            throw FatalError(file.string() + ":" + std::to_string(lineNo) + ": time " + std::to_string(a)
                             + " is not after the previous row's");
        tt.push_back(a); xx.push_back(b); yy.push_back(c); th.push_back(e);
    }
    if (tt.size() < 2) throw FatalError(file.string() + ": a motion table needs at least two rows (t x y theta)");
    tx_.fit(tt, xx);
    ty_.fit(tt, yy);
    tth_.fit(tt, th);
}

RigidState TableMotion::state(double t) const
{
    RigidState s;
    tx_.eval(t, s.X[0], s.V[0], s.A[0]);
    ty_.eval(t, s.X[1], s.V[1], s.A[1]);
    tth_.eval(t, s.theta, s.omega, s.alpha);
    return s;
}

// * * * * * * * * * * * * * * * Constant velocity * * * * * * * * * * * * * //

ConstantVelocity::ConstantVelocity(const Dictionary& d, const std::filesystem::path&)
{
    d.checkKeys(lawKeys(coefficientKeys()));
    velocity_ = d.get<Vector2>("velocity");
}

RigidState ConstantVelocity::state(double t) const
{
    RigidState s;
    s.X = {velocity_[0] * t, velocity_[1] * t};
    s.V = velocity_;
    return s;
}

} // namespace sph
