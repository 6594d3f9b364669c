#include "Probes.H"

#include "Error.H"
#include "Log.H"
#include "NumberFormat.H"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{
namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string pointText(const Vector2& r)
{
    std::string s = "(";
    s += formatNumber(r[0]);
    s += ' ';
    s += formatNumber(r[1]);
    s += ')';
    return s;
}


bool isSurfaceParticle(const ParticleSet& p, std::size_t i)
{
    return !p.isFluid(i) && p.layer[i] == 0 && p.nx[i] * p.nx[i] + p.ny[i] * p.ny[i] > 0.25;
}

//- First-order moving-least-squares values at (xa, ya) from the fluid (interpolationScheme MLS):
//  f = beta . sum_b f_b V_b W_ab (1, x_ab, y_ab), beta = A^-1 (1, 0, 0), A = sum_b V_b W_ab e e^T
//  (the re-initialisation's MLS, MlsReinit_ColagrossiLandrini2003.H): exact for a linear field,
//  also where the support is cut by a wall or the free surface. The Shepard sums are rescaled
//  to the MLS values (sp = p_MLS sw, ...) where A is well conditioned (the re-initialisation's
//  test: det of A with its moments scaled by h above 1e-3 A00^3); else they stay Shepard's.
template<class Kernel>
void mlsValues(const ParticleSet& p, const ParticleSubsetSearch& fluid, const Kernel& K, double xa, double ya,
               double& sp, double& srho, double& su, double& sv, double sw)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 4> S = Eigen::Matrix<double, 3, 4>::Zero();   // columns p rho u v
    fluid.forEachWithin(xa, ya, [&](std::size_t k, double r) {
        const std::size_t i = fluid.index()[k];
        const double w = K.W(r) * fluid.volume()[k];
        const Eigen::Vector3d e(1.0, (xa - p.x[i]) / K.h, (ya - p.y[i]) / K.h);   // moments scaled by h
        A.noalias() += w * e * e.transpose();
        S.noalias() += w * e * Eigen::RowVector4d(p.p[i], p.rho[i], p.u[i], p.v[i]);
    });
    const double det = A.determinant();
    if (!(det > 1e-3 * A(0, 0) * A(0, 0) * A(0, 0))) return;
    const Eigen::RowVector3d beta = A.inverse().col(0).transpose();   // A symmetric
    const Eigen::RowVector4d f = beta * S;
    sp = f(0) * sw; srho = f(1) * sw; su = f(2) * sw; sv = f(3) * sw;
}

} // namespace


const std::vector<std::string>& Probes::fieldNames()
{
    static const std::vector<std::string> n = {"p", "rho", "U", "u", "phase"};
    return n;
}


namespace
{

//- A point beyond every particle (fluid, walls, bodies) by more than the kernel support reads
//  nan for ever: a typo or a unit slip, not a dry spot (before 2026-12-17 silently)
void warnOutsideParticles(const SolverData& d, const Dictionary& dict, const std::string& name,
                          const std::vector<Vector2>& lab, const std::vector<Vector2>& given)
{
    if (d.p.size() == 0) return;
    const auto& P = d.p;
    const auto [x0, x1] = std::minmax_element(P.x.begin(), P.x.end());
    const auto [y0, y1] = std::minmax_element(P.y.begin(), P.y.end());
    const double m = SamplingScales::of(d).support;
    for (std::size_t i = 0; i < lab.size(); ++i)
    {
        const Vector2 r = lab[i];
        if (r[0] < *x0 - m || r[0] > *x1 + m || r[1] < *y0 - m || r[1] > *y1 + m)
            warning(dict.file() + ":" + std::to_string(dict.line()) + ": " + name + "/probeLocations: probe "
                    + std::to_string(i) + " " + pointText(given[i]) + " lies outside every particle (x "
                    + formatNumber(*x0) + " .. " + formatNumber(*x1) + ", y " + formatNumber(*y0) + " .. "
                    + formatNumber(*y1) + " m): it will read nan");
    }
}

} // namespace

Probes::Probes(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out)
:   FunctionObjectBase(name, dict, out, {"fields", "probeLocations", "wallProbes", "interpolationScheme",
                                     SamplingFrame::key}),
    frame_(SamplingFrame::read(dict, d, out))
{
    locations_ = dict.get<std::vector<Vector2>>("probeLocations");
    if (locations_.empty()) dict.fatal("probeLocations", "give at least one location, e.g. ((0.5 0.1))");
    for (const auto& r : locations_)
        if (!std::isfinite(r[0]) || !std::isfinite(r[1])) dict.fatal("probeLocations", "locations must be finite");

    const auto names = dict.get<std::vector<std::string>>("fields");
    if (names.empty()) dict.fatal("fields", "give at least one field, e.g. (p)");
    for (const auto& f : names)
    {
        Field fld{f, Kind::p, -1, nullptr};
        if (f == "p") fld.kind = Kind::p;
        else if (f == "rho") fld.kind = Kind::rho;
        else if (f == "U" || f == "u") fld.kind = Kind::U;
        else if (f == "phase") { fld.kind = Kind::alpha; fld.phase = std::max(d.phases.liquid(), 0); }
        else if (f.rfind("alpha.", 0) == 0 && d.phases.size() > 0)
        {
            fld.kind = Kind::alpha;
            const std::string ph = f.substr(6);
            const auto pn = d.phases.names();
            const auto it = std::find(pn.begin(), pn.end(), ph);
            if (it == pn.end())
            {
                std::string list;
                for (const auto& n : pn) list += " alpha." + n;
                dict.fatal("fields", "unknown field '" + f + "'; phase fractions of this case:" + list);
            }
            fld.phase = static_cast<int>(it - pn.begin());
        }
        else
        {
            std::string valid;
            for (const auto& n : fieldNames()) valid += " " + n;
            for (const auto& n : d.phases.names()) valid += " alpha." + n;
            dict.fatal("fields", "unknown field '" + f + "'; valid fields:" + valid);
        }
        for (const auto& other : fields_)
            if (other.name == f) dict.fatal("fields", "field '" + f + "' given twice");
        fields_.push_back(fld);
    }

    // tank frame: where the points are now (the walls have moved since t = 0
    // when probeParticles starts at a later time)
    mls_ = dict.getChoiceOrDefault("interpolationScheme", {"shepard", "MLS"}, "shepard") == "MLS";
    given_ = locations_;
    for (auto& r : locations_) r = frame_.toLab(r, d.info.time);
    anchors_.assign(locations_.size(), Anchor{});
    if (dict.getOrDefault<bool>("wallProbes", false)) attachToWalls(d, dict);

    warnOutsideParticles(d, dict, name, locations_, given_);

    addTables();
}


void Probes::addTables()
{
    std::vector<std::string> header;
    for (std::size_t i = 0; i < locations_.size(); ++i)
    {
        std::string l = "Probe " + std::to_string(i) + " " + pointText(given_[i]) + frame_.headerNote();
        if (isWallProbe(i))
            l += mls_ ? " wall probe (first-order MLS of the fluid alone; moves with the wall)"
                      : " wall probe (p includes wall particles of layer 0; moves with the wall)";
        else if (mls_) l += " (first-order MLS)";
        header.push_back(l);
    }
    for (auto& f : fields_)
    {
        std::vector<std::string> cols;
        for (std::size_t i = 0; i < locations_.size(); ++i)
        {
            if (f.kind == Kind::U)
            {
                cols.push_back(std::to_string(i) + "_x");
                cols.push_back(std::to_string(i) + "_y");
            }
            else
                cols.push_back(std::to_string(i));
        }
        f.table = &addTable(f.name, header, cols);
        values_.emplace_back(cols.size(), nan);
    }
}


void Probes::attachToWalls(const SolverData& d, const Dictionary& dict)
{
    const ParticleSet& p = d.p;
    const double dx = SamplingScales::of(d).dx;
    std::size_t nSurface = 0;
    for (std::size_t i = 0; i < p.size(); ++i) nSurface += isSurfaceParticle(p, i) ? 1 : 0;
    if (nSurface == 0)
    {
        warning(dict.file() + ":" + std::to_string(dict.lineOf("wallProbes")) + ": " + dict.path()
                + "/wallProbes: the case has no wall particles of layer 0 with normals; all probes are "
                  "fluid probes");
        return;
    }
    for (std::size_t a = 0; a < locations_.size(); ++a)
    {
        const Vector2 r = locations_[a];
        double best = std::numeric_limits<double>::max();
        std::size_t ib = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!isSurfaceParticle(p, i)) continue;
            const double ddx = r[0] - p.wx[i], ddy = r[1] - p.wy[i];
            const double d2 = ddx * ddx + ddy * ddy;
            if (d2 < best) { best = d2; ib = i; }
        }
        const double nl = std::hypot(p.nx[ib], p.ny[ib]);
        const double nx = p.nx[ib] / nl, ny = p.ny[ib] / nl;
        const double ddx = r[0] - p.wx[ib], ddy = r[1] - p.wy[ib];
        const double normal = ddx * nx + ddy * ny, along = -ddx * ny + ddy * nx;
        if (std::abs(normal) > 0.5 * dx || std::abs(along) > dx) continue;

        // attach to particle ib: offsets from its position in its (t, n) frame
        const double rx = r[0] - p.x[ib], ry = r[1] - p.y[ib];
        anchors_[a] = Anchor{p.id[ib], -rx * ny + ry * nx, rx * nx + ry * ny};
        const std::string group = p.group[ib] >= 0 && static_cast<std::size_t>(p.group[ib]) < d.info.groupNames.size()
                                ? " '" + d.info.groupNames[static_cast<std::size_t>(p.group[ib])] + "'" : "";
        Info << "probes " << name() << ": probe " << a << " " << pointText(given_[a]) << " is a wall probe"
             << (group.empty() ? "" : " on" + group) << " (" << formatNumber(std::abs(normal) / dx) << " dx from the surface)\n";
    }
}


void Probes::moveWithWalls(const SolverData& d)
{
    const ParticleSet& p = d.p;
    bool any = false;
    for (const auto& a : anchors_) any = any || a.id >= 0;
    if (!any) return;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.isFluid(i)) continue;
        for (std::size_t a = 0; a < anchors_.size(); ++a)
        {
            if (anchors_[a].id != p.id[i]) continue;
            const double nl = std::hypot(p.nx[i], p.ny[i]);
            if (!(nl > 0.5)) continue;
            const double nx = p.nx[i] / nl, ny = p.ny[i] / nl;
            const double s = anchors_[a].s, q = anchors_[a].q;
            locations_[a] = {p.x[i] - s * ny + q * nx, p.y[i] + s * nx + q * ny};
        }
    }
}


void Probes::sample(const SolverData& d)
{
    const ParticleSet& p = d.p;
    const SamplingScales sc = SamplingScales::of(d);
    moveWithWalls(d);
    if (frame_.moves())
        for (std::size_t a = 0; a < locations_.size(); ++a)
            if (!isWallProbe(a)) locations_[a] = frame_.toLab(given_[a], d.info.time);

    bool anyWall = false;
    for (std::size_t a = 0; a < anchors_.size(); ++a) anyWall = anyWall || isWallProbe(a);
    fluid_.build(p, sc.support, sc.dx * sc.dx, [&p](std::size_t i) { return p.isFluid(i); });
    if (anyWall && !mls_)
        wall_.build(p, sc.support, sc.dx * sc.dx,
                    [&p](std::size_t i) { return !p.isFluid(i) && p.layer[i] == 0; });

    const std::size_t nPhases = std::max<std::size_t>(d.phases.size(), 1);
    std::vector<double> alpha(nPhases);

    withKernel(sc.kernel, sc.h, [&](const auto& kernel) {
        for (std::size_t a = 0; a < locations_.size(); ++a)
        {
            const double xa = locations_[a][0], ya = locations_[a][1];
            double sw = 0, sp = 0, srho = 0, su = 0, sv = 0;
            std::fill(alpha.begin(), alpha.end(), 0.0);
            fluid_.forEachWithin(xa, ya, [&](std::size_t k, double r) {
                const double w = kernel.W(r) * fluid_.volume()[k];
                const std::size_t i = fluid_.index()[k];
                sw += w;
                sp += w * p.p[i];
                srho += w * p.rho[i];
                su += w * p.u[i];
                sv += w * p.v[i];
                const auto ph = static_cast<std::size_t>(p.phase[i]);
                if (ph < nPhases) alpha[ph] += w;
            });
            if (mls_ && sw > 0.0) mlsValues(p, fluid_, kernel, xa, ya, sp, srho, su, sv, sw);
            double swp = sw, spw = sp;
            if (!mls_ && isWallProbe(a) && sw > 0.0)   // MLS: the fluid alone
                wall_.forEachWithin(xa, ya, [&](std::size_t k, double r) {
                    const double w = kernel.W(r) * wall_.volume()[k];
                    swp += w;
                    spw += w * p.p[wall_.index()[k]];
                });

            const bool wet = sw > 0.0;
            for (std::size_t f = 0; f < fields_.size(); ++f)
            {
                auto& v = values_[f];
                switch (fields_[f].kind)
                {
                    case Kind::p: v[a] = wet ? spw / swp : nan; break;
                    case Kind::rho: v[a] = wet ? srho / sw : nan; break;
                    case Kind::U:
                        v[2 * a] = wet ? su / sw : nan;
                        v[2 * a + 1] = wet ? sv / sw : nan;
                        break;
                    case Kind::alpha:
                        v[a] = wet ? alpha[static_cast<std::size_t>(fields_[f].phase)] / sw : nan;
                        break;
                }
            }
        }
    });

    for (std::size_t f = 0; f < fields_.size(); ++f) fields_[f].table->writeRow(d.info.time, values_[f]);
}

} // namespace sph
