#include "ModifiedDynamicBoundary_English2022.H"

#include "Error.H"
#include "Kernels.H"
#include "Log.H"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace sph
{

namespace
{
constexpr double thinVolumeSum = 0.1;   //!< sum V W below which a ghost is thinly wetted (DualSPHysics)
constexpr double minDeterminant = 1e-3; //!< of the dimensionless matrix (DualSPHysics: 1e-3)
constexpr double maxCondition = 50.0;   //!< infinity-norm condition number (DualSPHysics: 50)

double infNorm(const Eigen::Matrix3d& A)
{
    return A.cwiseAbs().rowwise().sum().maxCoeff();
}
} // namespace

ModifiedDynamicBoundary_English2022::ModifiedDynamicBoundary_English2022(const Dictionary& boundary)
{
    const std::string e = boundary.getChoiceOrDefault("extrapolation", {"gradient", "hydrostatic"}, "gradient");
    extrapolation_ = e == "hydrostatic" ? Extrapolation::hydrostatic : Extrapolation::gradient;
    perPhase_ = boundary.getOrDefault<bool>("perPhase", perPhase_);
}

void ModifiedDynamicBoundary_English2022::init(SolverData& d)
{
    nPhases_ = perPhase_ && d.multiPhaseRun ? d.phases.size() : 1;
    if (nPhases_ > maxPhases)
        throw FatalError("mDBC boundary: perPhase handles at most " + std::to_string(maxPhases)
                         + " phases, the case has " + std::to_string(nPhases_));
    // measured 2026-12-24: damBreak/zhou1999TwoPhase (dx 0.04, Riemann interface, physical
    // air) diverged at the impact with one ghost over all phases (perPhase off)
    if (d.multiPhaseRun && !perPhase_)
        warning("boundary type mDBC with perPhase off interpolates one ghost over all phases: on the "
                "two-phase dam break (damBreak/zhou1999TwoPhase) it diverged at the impact; perPhase on "
                "(the default) gives each phase its own ghost");
    wallIds_ = wallParticleIds(d.p);
}

ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::solve(const Moments& M, const GhostFrame& f) const
{
    Ghost g;
    g.volumeSum = M.A(0, 0);
    if (!(g.volumeSum > 0.0)) { g.p = f.chi; return g; }   // not submerged: switched off
    const double rhoG = M.srho / g.volumeSum;
    const double hydro = rhoG * (f.gx * f.dbx + f.gy * f.dby);
    // the Shepard value is the pressure at the particles' weighted centroid r_c (exact for a
    // linear field), r_c = r_g + (A01, A02) / A00: carried from there, not from the ghost
    const double shepard = M.rhs(0) / g.volumeSum
                           + rhoG * (f.gx * (f.dbx - M.A(0, 1) / g.volumeSum) + f.gy * (f.dby - M.A(0, 2) / g.volumeSum));
    if (g.volumeSum < thinVolumeSum)
    {
        g.mode = Ghost::thin;
        g.p = std::max(f.chi, shepard);
        return g;
    }
    // dimensionless: position columns / h, gradient rows * h
    Eigen::Matrix3d S = M.A;
    S.col(1) /= f.h; S.col(2) /= f.h; S.row(1) *= f.h; S.row(2) *= f.h;
    const double det = S.determinant();
    if (std::abs(det) >= minDeterminant)
    {
        const Eigen::Matrix3d Si = S.inverse();
        if (infNorm(S) * infNorm(Si) <= maxCondition)
        {
            const Eigen::Vector3d sol = M.A.inverse() * M.rhs;   // p_g, dp/dx, dp/dy
            g.mode = Ghost::corrected;
            g.p = extrapolation_ == Extrapolation::gradient ? sol(0) + sol(1) * f.dbx + sol(2) * f.dby
                                                            : sol(0) + hydro;
            return g;
        }
    }
    g.mode = Ghost::shepard;
    g.p = shepard;
    return g;
}

template<class Kernel>
ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::ghost(const SolverData& d, const Kernel& K, std::size_t b, std::size_t nPhases,
                                           double* phasePressure) const
{
    const auto& P = d.p;
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* rho = d.rhon.data(); const double* m = P.m.data();
    const std::uint8_t* kind = P.kind.data();
    const std::int32_t* phase = P.phase.data();
    const double sup = Kernel::supportFactor * K.h, sup2 = sup * sup;
    const double xg = 2.0 * P.wx[b] - x[b], yg = 2.0 * P.wy[b] - y[b];
    const std::size_t np = phasePressure ? nPhases : 1;
    const double gx = d.g[0] - P.ax[b], gy = d.g[1] - P.ay[b];   // g - a_w

    // the moments of all fluid, and of each phase's (with phasePressure); the first summed in the
    // same order either way (P.p bitwise alike with and without perPhase)
    Moments all;
    all.reset();
    std::array<Moments, maxPhases> M;
    for (std::size_t k = 0; np > 1 && k < np; ++k) M[k].reset();
    auto add = [](Moments& q, double rx, double ry, double vw, double vfx, double vfy, double pa, double ra) {
        q.A(0, 0) += vw;  q.A(0, 1) -= rx * vw;  q.A(0, 2) -= ry * vw;
        q.A(1, 0) += vfx; q.A(1, 1) -= rx * vfx; q.A(1, 2) -= ry * vfx;
        q.A(2, 0) += vfy; q.A(2, 1) -= rx * vfy; q.A(2, 2) -= ry * vfy;
        q.rhs(0) += pa * vw; q.rhs(1) += pa * vfx; q.rhs(2) += pa * vfy;
        q.srho += ra * vw;
    };
    d.cells.forEachRangeInBox(xg, yg, sup, [&](std::size_t a0, std::size_t a1) {
        for (std::size_t a = a0; a < a1; ++a)
        {
            if (!isFluidKind(kind[a])) continue;
            const double rx = xg - x[a], ry = yg - y[a];
            const double r2 = rx * rx + ry * ry;
            if (r2 >= sup2) continue;
            const double r = std::sqrt(r2);
            const double V = m[a] / rho[a];
            const double vw = V * K.W(r), vF = V * K.F(r);   // grad_g W = F r_gf
            const double vfx = vF * rx, vfy = vF * ry;
            add(all, rx, ry, vw, vfx, vfy, P.p[a], rho[a]);
            if (np > 1)
            {
                Moments& q = M[static_cast<std::size_t>(phase[a])];
                add(q, rx, ry, vw, vfx, vfy, P.p[a], rho[a]);
                const double carried = P.p[a] + rho[a] * (gx * (x[b] - x[a]) + gy * (y[b] - y[a]));
                q.lo = std::min(q.lo, carried);
                q.hi = std::max(q.hi, carried);
            }
        }
    });

    GhostFrame f;
    f.h = K.h;
    f.dbx = x[b] - xg; f.dby = y[b] - yg;   // r_b - r_g
    f.gx = gx; f.gy = gy;
    const auto& phases = d.phases.phases();
    f.chi = phases[P.phase[b]].chi;
    const Ghost g = solve(all, f);
    if (np == 1) return g;
    // each phase its own ghost (perPhase), limited to the range of its particles' pressures
    // carried to the wall particle (a phase's few particles at the ghost fit a gradient that is
    // noise: see the header); a phase with no particle at the ghost sees the one over all
    for (std::size_t k = 0; k < np; ++k)
    {
        if (!(M[k].A(0, 0) > 0.0)) { phasePressure[k] = g.p; continue; }
        f.chi = phases[k].chi;
        const Ghost gk = solve(M[k], f);
        phasePressure[k] = std::clamp(gk.p, M[k].lo, M[k].hi);
        if (gk.mode == Ghost::thin) phasePressure[k] = std::max(f.chi, phasePressure[k]);
    }
    return g;
}

void ModifiedDynamicBoundary_English2022::updateWalls(SolverData& d)
{
    auto& P = d.p;
    const auto& idx = d.indexOfId;
    const auto& phases = d.phases.phases();
    const std::size_t nw = wallIds_.size();
    const std::size_t np = nPhases_;
    if (np > 1) d.wallPhasePressure.resize(P.size() * np);
    withKernel(d.schemes.kernel, d.schemes.h, [&](const auto& K) {
        #pragma omp parallel for schedule(static)
        for (std::size_t w = 0; w < nw; ++w)
        {
            const std::size_t b = static_cast<std::size_t>(idx[wallIds_[w]]);
            const Ghost g = ghost(d, K, b, np, np > 1 ? &d.wallPhasePressure[wallPhaseIndex(b, 0, np)] : nullptr);
            const Phase& ph = phases[P.phase[b]];
            const double r = g.mode == Ghost::dry ? ph.rho0 : ph.density(g.p);
            P.p[b] = g.p;
            d.rhon[b] = r;
            P.rho[b] = r;
            d.c[b] = ph.soundSpeed(r);
        }
    });
}

// the kernels' instantiations (for the unit tests; updateWalls makes its own)
template ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::ghost(const SolverData&, const CubicSpline&, std::size_t, std::size_t, double*) const;
template ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::ghost(const SolverData&, const WendlandC2&, std::size_t, std::size_t, double*) const;

} // namespace sph
