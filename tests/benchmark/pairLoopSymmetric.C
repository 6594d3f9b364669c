/*---------------------------------------------------------------------------*\
  twoPhaseSph: tests/benchmark/pairLoopSymmetric

  Is each pair worth evaluating once? Issue 14's remaining candidate for the
  pair loop, measured before rebuilding the solver's loop around it: the
  solver's single-phase terms of tests/benchmark/run's dam break
  (continuity, artificial viscosity with the switch k, pressure gradient,
  the switch's velocity gradient, XSPH; cubic spline, h = 1.3 dx, cells of
  2h, 52,500 jittered particles at dx 0.004, the same arithmetic per pair)
  summed two ways:
    gather     each particle a over all its neighbours, writing only its own
               rates (the solver's PairLoop.H: each pair twice);
    symmetric  each pair once (b > a in a's cell, and the cells E, NW, N, NE),
               its parts added to a and to b, every thread into its own
               buffers, which are summed after the loop.
  Prints the largest difference between the two (round-off), then three
  alternated rounds of each in particle-steps/s and the per-round ratios.
  The symmetric sums depend on the thread count (the buffers' order), so a
  solver built on it would lose the parallel runs' bitwise identity across
  process and thread counts (tests/regression/parallel.sh).

  Measured 2026-12-25 (this 2-core machine, nothing else running), the
  per-round ratios symmetric / gather: a g++ -O3 build of this file,
  1 thread 1.09 / 1.25 / 1.16, 2 threads 1.03 / 1.10 / 0.98; the CMake
  Release build a minute later, 1 thread 0.99 / 0.98 / 0.98, 2 threads
  1.07 / 1.04 / 1.05. So 1.0-1.25 at best: the saved half of the pair
  arithmetic is spent on the scattered writes and the buffers' sum.

  Usage: pairLoopSymmetric [-reps N]   (OMP_NUM_THREADS sets the threads)
\*---------------------------------------------------------------------------*/
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>
#include <omp.h>

namespace
{

struct P { std::vector<double> x, y, u, v, rho, p, m, c, k; };
struct R { std::vector<double> drho, ax, ay, lxx, lxy, lyx, lyy, xu, xv; void resize(size_t n){ for (auto* a : {&drho,&ax,&ay,&lxx,&lxy,&lyx,&lyy,&xu,&xv}) a->assign(n, 0.0);} };

static double h, invH, sup2, gradF, sigma;
inline double Fk(double r) { const double q = r * invH; if (q < 1.0) return gradF * (-3.0 + 2.25 * q); if (q < 2.0) { const double t = 2.0 - q; return gradF * (-0.75 * t * t / q); } return 0.0; }
inline double Wk(double r) { const double q = r * invH; if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q); if (q < 2.0) { const double t = 2.0 - q; return sigma * 0.25 * t * t * t; } return 0.0; }

} // namespace

int main(int argc, char** argv)
{
    int reps = 50;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help") { std::printf("Usage: pairLoopSymmetric [-reps N]   (OMP_NUM_THREADS sets the threads)\n"); return 0; }
        if (a == "-reps" && i + 1 < argc) { char* end = nullptr; reps = static_cast<int>(std::strtol(argv[++i], &end, 10)); if (*end || reps < 1) { std::fprintf(stderr, "pairLoopSymmetric: -reps takes a positive integer, got '%s'\n", argv[i]); return 2; } continue; }
        std::fprintf(stderr, "pairLoopSymmetric: unknown argument '%s'; usage: pairLoopSymmetric [-reps N]\n", argv[i]);
        return 2;
    }
    const double dx = 0.004; h = 1.3 * dx; invH = 1 / h; const double sup = 2 * h; sup2 = sup * sup;
    sigma = 10.0 / (7.0 * std::numbers::pi * h * h); gradF = sigma / (h * h);
    const int nx = 300, ny = 175;   // 52,500 particles
    P a; std::mt19937 g(1); std::uniform_real_distribution<double> U(-1, 1);
    for (int j = 0; j < ny; ++j) for (int i = 0; i < nx; ++i)
    {
        a.x.push_back((i + 0.5 + 0.1 * U(g)) * dx); a.y.push_back((j + 0.5 + 0.1 * U(g)) * dx);
        a.u.push_back(0.5 * U(g)); a.v.push_back(0.5 * U(g)); a.rho.push_back(1000 * (1 + 0.002 * U(g)));
        a.m.push_back(1000 * dx * dx); a.c.push_back(140); a.k.push_back(0.5 + 0.5 * U(g));
        a.p.push_back(2.8e6 / 7 * (std::pow(a.rho.back() / 1000, 7) - 1));
    }
    const size_t n = a.x.size();
    // cells of size sup, particles sorted by cell (row-major)
    const int cx = int(nx * dx / sup) + 1, cy = int(ny * dx / sup) + 1;
    auto cellOf = [&](double x, double y) { return std::min(cy - 1, int(y / sup)) * cx + std::min(cx - 1, int(x / sup)); };
    std::vector<size_t> ord(n); for (size_t i = 0; i < n; ++i) ord[i] = i;
    std::stable_sort(ord.begin(), ord.end(), [&](size_t i, size_t j) { return cellOf(a.x[i], a.y[i]) < cellOf(a.x[j], a.y[j]); });
    P s = a; for (size_t i = 0; i < n; ++i) { size_t o = ord[i]; s.x[i] = a.x[o]; s.y[i] = a.y[o]; s.u[i] = a.u[o]; s.v[i] = a.v[o]; s.rho[i] = a.rho[o]; s.p[i] = a.p[o]; s.m[i] = a.m[o]; s.c[i] = a.c[o]; s.k[i] = a.k[o]; }
    std::vector<unsigned> start(cx * cy + 1, 0);
    for (size_t i = 0; i < n; ++i) start[cellOf(s.x[i], s.y[i]) + 1]++;
    for (int c = 0; c < cx * cy; ++c) start[c + 1] += start[c];
    const double alpha = 0.03, eta2 = 0.01 * h * h, eps = 0.5;
    const double *x = s.x.data(), *y = s.y.data(), *u = s.u.data(), *v = s.v.data(), *rho = s.rho.data(), *p = s.p.data(), *m = s.m.data(), *c = s.c.data(), *k = s.k.data();

    auto gather = [&](R& r) {
        #pragma omp parallel for schedule(dynamic, 256)
        for (size_t i = 0; i < n; ++i)
        {
            const int ci = cellOf(x[i], y[i]), ix = ci % cx, iy = ci / cx;
            double dr = 0, ax = 0, ay = 0, lxx = 0, lxy = 0, lyx = 0, lyy = 0, xu = 0, xv = 0;
            for (int jy = std::max(0, iy - 1); jy <= std::min(cy - 1, iy + 1); ++jy)
            {
                const unsigned b0 = start[jy * cx + std::max(0, ix - 1)], b1 = start[jy * cx + std::min(cx - 1, ix + 1) + 1];
                for (unsigned b = b0; b < b1; ++b)
                {
                    const double rx = x[i] - x[b], ry = y[i] - y[b], r2 = rx * rx + ry * ry;
                    if (r2 >= sup2 || b == i) continue;
                    const double rr = std::sqrt(r2), F = Fk(rr);
                    const double ux = u[i] - u[b], uy = v[i] - v[b], ur = ux * rx + uy * ry;
                    const double vb = m[b] / rho[b];
                    dr += vb * F * ur;
                    double pi = 0;
                    if (ur < 0) { const double mu = h * 0.5 * (k[i] + k[b]) * ur / (r2 + eta2); pi = -alpha * 0.5 * (c[i] + c[b]) * mu / (0.5 * (rho[i] + rho[b])); }
                    const double f = m[b] * ((p[i] + p[b]) / (rho[i] * rho[b]) + pi) * F;
                    ax -= f * rx; ay -= f * ry;
                    const double vF = vb * F;
                    lxx -= ux * vF * rx; lxy -= ux * vF * ry; lyx -= uy * vF * rx; lyy -= uy * vF * ry;
                    const double w = m[b] * Wk(rr) / (0.5 * (rho[i] + rho[b]));
                    xu -= w * ux; xv -= w * uy;
                }
            }
            r.drho[i] = rho[i] * dr; r.ax[i] = ax; r.ay[i] = ay; r.lxx[i] = lxx; r.lxy[i] = lxy; r.lyx[i] = lyx; r.lyy[i] = lyy; r.xu[i] = eps * xu; r.xv[i] = eps * xv;
        }
    };

    // symmetric: each pair once (b > i in the own cell, and the cells E, NW, N, NE), its
    // contributions added to both; per-thread buffers summed after the loop
    const int nt = omp_get_max_threads();
    std::vector<R> tb(nt); for (auto& t : tb) t.resize(n);
    auto symmetric = [&](R& r) {
        #pragma omp parallel
        {
            R& t = tb[omp_get_thread_num()];
            for (auto* q : {&t.drho,&t.ax,&t.ay,&t.lxx,&t.lxy,&t.lyx,&t.lyy,&t.xu,&t.xv}) std::fill(q->begin(), q->end(), 0.0);
            double *tdr = t.drho.data(), *tax = t.ax.data(), *tay = t.ay.data(), *txx = t.lxx.data(), *txy = t.lxy.data(), *tyx = t.lyx.data(), *tyy = t.lyy.data(), *txu = t.xu.data(), *txv = t.xv.data();
            #pragma omp for schedule(dynamic, 256)
            for (size_t i = 0; i < n; ++i)
            {
                const int ci = cellOf(x[i], y[i]), ix = ci % cx, iy = ci / cx;
                double dr = 0, ax = 0, ay = 0, lxx = 0, lxy = 0, lyx = 0, lyy = 0, xu = 0, xv = 0;
                const double vi = m[i] / rho[i];
                auto range = [&](unsigned b0, unsigned b1) {
                    for (unsigned b = b0; b < b1; ++b)
                    {
                        const double rx = x[i] - x[b], ry = y[i] - y[b], r2 = rx * rx + ry * ry;
                        if (r2 >= sup2) continue;
                        const double rr = std::sqrt(r2), F = Fk(rr);
                        const double ux = u[i] - u[b], uy = v[i] - v[b], ur = ux * rx + uy * ry;
                        const double vb = m[b] / rho[b];
                        dr += vb * F * ur; tdr[b] += vi * F * ur;   // rho_b added after
                        double pi = 0;
                        if (ur < 0) { const double mu = h * 0.5 * (k[i] + k[b]) * ur / (r2 + eta2); pi = -alpha * 0.5 * (c[i] + c[b]) * mu / (0.5 * (rho[i] + rho[b])); }
                        const double g2 = ((p[i] + p[b]) / (rho[i] * rho[b]) + pi) * F;
                        ax -= m[b] * g2 * rx; ay -= m[b] * g2 * ry;
                        tax[b] += m[i] * g2 * rx; tay[b] += m[i] * g2 * ry;
                        const double vF = vb * F, vFi = vi * F;
                        lxx -= ux * vF * rx; lxy -= ux * vF * ry; lyx -= uy * vF * rx; lyy -= uy * vF * ry;
                        txx[b] -= ux * vFi * rx; txy[b] -= ux * vFi * ry; tyx[b] -= uy * vFi * rx; tyy[b] -= uy * vFi * ry;
                        const double w = Wk(rr) / (0.5 * (rho[i] + rho[b]));
                        xu -= m[b] * w * ux; xv -= m[b] * w * uy;
                        txu[b] += m[i] * w * ux; txv[b] += m[i] * w * uy;
                    }
                };
                // own cell: b > i
                range(unsigned(i + 1), start[ci + 1]);
                // E
                if (ix + 1 < cx) range(start[ci + 1], start[ci + 2]);
                // row above: NW, N, NE
                if (iy + 1 < cy) range(start[(iy + 1) * cx + std::max(0, ix - 1)], start[(iy + 1) * cx + std::min(cx - 1, ix + 1) + 1]);
                tdr[i] += dr; tax[i] += ax; tay[i] += ay; txx[i] += lxx; txy[i] += lxy; tyx[i] += lyx; tyy[i] += lyy; txu[i] += xu; txv[i] += xv;
            }
            #pragma omp for schedule(static)
            for (size_t i = 0; i < n; ++i)
            {
                double d = 0, axx = 0, ayy = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0, a6 = 0;
                for (int q = 0; q < nt; ++q) { const R& o = tb[q]; d += o.drho[i]; axx += o.ax[i]; ayy += o.ay[i]; a1 += o.lxx[i]; a2 += o.lxy[i]; a3 += o.lyx[i]; a4 += o.lyy[i]; a5 += o.xu[i]; a6 += o.xv[i]; }
                r.drho[i] = rho[i] * d; r.ax[i] = axx; r.ay[i] = ayy; r.lxx[i] = a1; r.lxy[i] = a2; r.lyx[i] = a3; r.lyy[i] = a4; r.xu[i] = eps * a5; r.xv[i] = eps * a6;
            }
        }
    };

    R rg, rs; rg.resize(n); rs.resize(n);
    gather(rg); symmetric(rs);
    double err = 0, scale = 0;
    for (size_t i = 0; i < n; ++i) { err = std::max(err, std::abs(rg.ax[i] - rs.ax[i]) + std::abs(rg.drho[i] - rs.drho[i]) + std::abs(rg.lxx[i] - rs.lxx[i]) + std::abs(rg.xu[i] - rs.xu[i])); scale = std::max(scale, std::abs(rg.ax[i]) + std::abs(rg.drho[i])); }
    std::printf("threads %d particles %zu max difference %.3g (scale %.3g)\n", nt, n, err, scale);
    for (int round = 0; round < 3; ++round)
    {
        double speed[2];
        for (int which = 0; which < 2; ++which)
        {
            auto t0 = std::chrono::steady_clock::now();
            for (int r = 0; r < reps; ++r) { if (which == 0) gather(rg); else symmetric(rs); }
            const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            speed[which] = static_cast<double>(n) * reps / dt;
        }
        std::printf("round %d: gather %.3e, symmetric %.3e particle-steps/s, ratio %.3f\n", round + 1, speed[0], speed[1],
                    speed[1] / speed[0]);
    }
}
