#include "ExtrapolationBoundary_Adami2012.H"

#include "Kernels.H"

#include <cmath>

namespace sph
{

void ExtrapolationBoundary_Adami2012::init(SolverData& d)
{
    wallIds_ = wallParticleIds(d.p);
}

void ExtrapolationBoundary_Adami2012::updateWalls(SolverData& d)
{
    auto& P = d.p;
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* rho = d.rhon.data();
    const std::uint8_t* kind = P.kind.data();
    const auto& idx = d.indexOfId;
    const auto& phases = d.phases.phases();
    const std::size_t nw = wallIds_.size();
    const double support = d.schemes.support();
    const double support2 = support * support;
    withKernel(d.schemes.kernel, d.schemes.h, [&](const auto& K) {
        #pragma omp parallel for schedule(static)
        for (std::size_t w = 0; w < nw; ++w)
        {
            const std::size_t b = static_cast<std::size_t>(idx[wallIds_[w]]);
            const double xb = x[b], yb = y[b];
            // effective gravity g - a_w (moving tanks, bodies)
            const double gx = d.g[0] - P.ax[b], gy = d.g[1] - P.ay[b];
            double sw = 0, sp = 0, srx = 0, sry = 0;
            d.cells.forEachRangeInBox(xb, yb, support, [&](std::size_t a0, std::size_t a1) {
                for (std::size_t a = a0; a < a1; ++a)
                {
                    if (!isFluidKind(kind[a])) continue;
                    const double rx = xb - x[a], ry = yb - y[a];
                    const double r2 = rx * rx + ry * ry;
                    if (r2 >= support2) continue;
                    const double W = K.W(std::sqrt(r2));
                    sw += W;
                    sp += P.p[a] * W;
                    srx += rho[a] * rx * W;
                    sry += rho[a] * ry * W;
                }
            });
            const Phase& ph = phases[P.phase[b]];
            const bool wet = sw > 0;
            const double pb = wet ? (sp + gx * srx + gy * sry) / sw : ph.chi;
            const double r = wet ? ph.density(pb) : ph.rho0;
            P.p[b] = pb;
            d.rhon[b] = r;
            P.rho[b] = r;
            d.c[b] = ph.soundSpeed(r);
        }
    });
}

} // namespace sph
