#include "ModifiedDynamicBoundary_English2022.H"

#include "Kernels.H"
#include "Log.H"

#include <Eigen/Dense>
#include <algorithm>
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
}

void ModifiedDynamicBoundary_English2022::init(SolverData& d)
{
    // measured 2026-12-24: damBreak/zhou1999TwoPhase (dx 0.04, Riemann interface, physical
    // air) diverged at the impact with mDBC, with and without mirrorVelocity (an air particle
    // driven to negative density; a water particle at 0.49 rho0), where pressureInterpolation runs
    if (d.phases.size() > 1)
        warning("boundary type mDBC is not validated with more than one phase: on the two-phase dam "
                "break (damBreak/zhou1999TwoPhase) it diverged at the impact; pressureInterpolation "
                "(perPhase on) is the tested two-phase wall");
    wallIds_ = wallParticleIds(d.p);
}

template<class Kernel>
ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::ghost(const SolverData& d, const Kernel& K, std::size_t b) const
{
    const auto& P = d.p;
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* rho = d.rhon.data(); const double* m = P.m.data();
    const std::uint8_t* kind = P.kind.data();
    const double sup = Kernel::supportFactor * K.h, sup2 = sup * sup;
    const double xg = 2.0 * P.wx[b] - x[b], yg = 2.0 * P.wy[b] - y[b];
    const double dbx = x[b] - xg, dby = y[b] - yg;   // r_b - r_g
    const Phase& ph = d.phases.phases()[P.phase[b]];

    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    double srho = 0.0;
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
            A(0, 0) += vw;  A(0, 1) -= rx * vw;  A(0, 2) -= ry * vw;
            A(1, 0) += vfx; A(1, 1) -= rx * vfx; A(1, 2) -= ry * vfx;
            A(2, 0) += vfy; A(2, 1) -= rx * vfy; A(2, 2) -= ry * vfy;
            const double pa = P.p[a];
            rhs(0) += pa * vw; rhs(1) += pa * vfx; rhs(2) += pa * vfy;
            srho += rho[a] * vw;
        }
    });

    Ghost g;
    g.volumeSum = A(0, 0);
    if (!(g.volumeSum > 0.0)) { g.p = ph.chi; return g; }   // not submerged: switched off
    const double gx = d.g[0] - P.ax[b], gy = d.g[1] - P.ay[b];
    const double rhoG = srho / g.volumeSum;
    const double hydro = rhoG * (gx * dbx + gy * dby);
    const double shepard = rhs(0) / g.volumeSum;
    if (g.volumeSum < thinVolumeSum)
    {
        g.mode = Ghost::thin;
        g.p = std::max(ph.chi, shepard + hydro);
        return g;
    }
    // dimensionless: position columns / h, gradient rows * h
    Eigen::Matrix3d S = A;
    S.col(1) /= K.h; S.col(2) /= K.h; S.row(1) *= K.h; S.row(2) *= K.h;
    const double det = S.determinant();
    if (std::abs(det) >= minDeterminant)
    {
        const Eigen::Matrix3d Si = S.inverse();
        if (infNorm(S) * infNorm(Si) <= maxCondition)
        {
            const Eigen::Vector3d sol = A.inverse() * rhs;   // p_g, dp/dx, dp/dy
            g.mode = Ghost::corrected;
            g.p = extrapolation_ == Extrapolation::gradient ? sol(0) + sol(1) * dbx + sol(2) * dby
                                                            : sol(0) + hydro;
            return g;
        }
    }
    g.mode = Ghost::shepard;
    g.p = shepard + hydro;
    return g;
}

void ModifiedDynamicBoundary_English2022::updateWalls(SolverData& d)
{
    auto& P = d.p;
    const auto& idx = d.indexOfId;
    const auto& phases = d.phases.phases();
    const std::size_t nw = wallIds_.size();
    withKernel(d.schemes.kernel, d.schemes.h, [&](const auto& K) {
        #pragma omp parallel for schedule(static)
        for (std::size_t w = 0; w < nw; ++w)
        {
            const std::size_t b = static_cast<std::size_t>(idx[wallIds_[w]]);
            const Ghost g = ghost(d, K, b);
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
ModifiedDynamicBoundary_English2022::ghost(const SolverData&, const CubicSpline&, std::size_t) const;
template ModifiedDynamicBoundary_English2022::Ghost
ModifiedDynamicBoundary_English2022::ghost(const SolverData&, const WendlandC2&, std::size_t) const;

} // namespace sph
