/*---------------------------------------------------------------------------*\
  twoPhaseSph: MlsReinit_ColagrossiLandrini2003

  First-order moving-least-squares density re-initialisation, applied every
  `interval` steps (the paper: 20) to the fluid particles:

      rho_a = sum_b m_b W^MLS_ab,   W^MLS_ab = beta_a . (1, x_ab, y_ab) W_ab
      beta_a = A_a^{-1} (1, 0, 0),  A_a = sum_b W_ab V_b (1,x_ab,y_ab)(1,x_ab,y_ab)^T

  with V_b = m_b / rho_b and x_ab = x_a - x_b. It reproduces a linear density
  field exactly. Done strictly per phase: only fluid neighbours of the same
  phase enter the sums (mixing water and air in one MLS fit would smear the
  1000:1 density jump across the interface). Walls are excluded.
  Where A_a is (near) singular — a particle with too few same-phase
  neighbours, at a splash tip — the zeroth-order Shepard filter is used
  instead, and a particle with only itself keeps its density.

  Reference: A. Colagrossi, M. Landrini (2003), Numerical simulation of
  interfacial flows by smoothed particle hydrodynamics, J. Comput. Phys.
  191, 448-475, section 2.3; Gong et al. (2016) use it every 20 steps.
\*---------------------------------------------------------------------------*/
#pragma once

#include "DensityReinitialisation.H"
#include "SolverData.H"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace sph
{

template<class Kernel>
void mlsReinitialise(SolverData& d, const Kernel& K, std::vector<double>& newRho)
{
    auto& P = d.p;
    const std::size_t n = P.size();
    const double sup = Kernel::supportFactor * K.h, sup2 = sup * sup;
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* rho = P.rho.data(); const double* m = P.m.data();
    const std::uint8_t* kind = P.kind.data();
    const std::int32_t* phase = P.phase.data();
    newRho.resize(n);
    const double detTol = 1e-3;   // det of A (moments scaled by h) relative to A00^3

    #pragma omp parallel for schedule(dynamic, 256)   // walls and fluid cost differently: balance
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluidKind(kind[a])) { newRho[a] = rho[a]; continue; }
        const double xa = x[a], ya = y[a];
        const std::int32_t pha = phase[a];
        // f(b, rx, ry, W_ab) for the same-phase fluid neighbours b within the support
        auto forEachNeighbour = [&](auto&& f) {
            d.cells.forEachNeighbourRange(xa, ya, [&](std::size_t b0, std::size_t b1) {
                for (std::size_t b = b0; b < b1; ++b)
                {
                    if (!isFluidKind(kind[b]) || phase[b] != pha) continue;
                    const double rx = xa - x[b], ry = ya - y[b];
                    const double r2 = rx * rx + ry * ry;
                    if (r2 >= sup2) continue;
                    f(b, rx, ry, K.W(std::sqrt(r2)));
                }
            });
        };
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        forEachNeighbour([&](std::size_t b, double rx, double ry, double w) {
            const Eigen::Vector3d e(1.0, rx, ry);
            A.noalias() += (w * m[b] / rho[b]) * e * e.transpose();
        });
        // Scale-free conditioning test: A with the moments divided by h.
        const double hh = K.h;
        Eigen::Matrix3d As = A;
        As.row(1) /= hh; As.row(2) /= hh; As.col(1) /= hh; As.col(2) /= hh;
        const double det = As.determinant();
        double num = 0.0;
        if (det > detTol * As(0, 0) * As(0, 0) * As(0, 0))
        {
            const Eigen::Vector3d beta = A.inverse().col(0);
            forEachNeighbour([&](std::size_t b, double rx, double ry, double w) {
                num += m[b] * w * (beta[0] + beta[1] * rx + beta[2] * ry);
            });
            newRho[a] = num;
        }
        else if (A(0, 0) > 0.0)
        {
            // Shepard: sum m_b W_ab / sum V_b W_ab
            forEachNeighbour([&](std::size_t b, double, double, double w) { num += m[b] * w; });
            newRho[a] = num / A(0, 0);
        }
        else
        {
            newRho[a] = rho[a];
        }
    }
    P.rho.swap(newRho);
}

//- The method as the solver selects it: every `interval` steps
class MlsReinit_ColagrossiLandrini2003 : public DensityReinitialisation
{
    int interval_ = 20;   //!< [steps]: the paper's
    std::vector<double> buf_;

public:
    static constexpr const char* typeName = "MLS";
    static std::vector<std::string> coefficientKeys() { return {"interval"}; }
    //- Reads interval (default 20, 1..1e6)
    explicit MlsReinit_ColagrossiLandrini2003(const Dictionary& coeffs);

    std::string name() const override { return typeName; }
    int interval() const { return interval_; }
    bool due(std::int64_t step) const override { return step % interval_ == 0; }
    void apply(SolverData& d) override;
    std::string describe() const override { return "MLS every " + std::to_string(interval_) + " steps"; }
};

} // namespace sph
