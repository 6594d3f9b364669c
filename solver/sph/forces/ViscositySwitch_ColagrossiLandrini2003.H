/*---------------------------------------------------------------------------*\
  twoPhaseSph: ViscositySwitch_ColagrossiLandrini2003

  The artificial-viscosity switch k of eq. (9) of Gong et al. (2016):

      k_a = |div u_a| / ( |div u_a| + sqrt(S_a : S_a) + 1e-4 c_a / h )

  with the velocity gradient L_a = sum_b V_b (u_b - u_a) (x) grad_a W_ab over
  all neighbours (fluid of every phase and walls, which carry their wall
  velocity), S = (L + L^T)/2 and S:S = S_ij S_ij. k -> 1 in compression or
  expansion, k -> 0 in shear, so the viscosity acts on shocks and splashes
  but not on the sloshing shear layers.

  Resolved ambiguity: the paper (and Colagrossi & Landrini 2003) do not say
  which k a wall particle has; walls get k = 1 (full viscosity in the pair
  with a fluid particle approaching the wall), which is what the constant-
  coefficient option gives everywhere.

  Reference: A. Colagrossi, M. Landrini (2003), J. Comput. Phys. 191,
  448-475; K. Gong et al. (2016), J. Fluids Struct. 65, 155-179, eq. (9).
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

#include <cmath>

namespace sph
{

template<class Kernel>
void computeViscositySwitch(SolverData& d, const Kernel& K)
{
    const auto& P = d.p;
    const std::size_t n = P.size();
    const double sup2 = 4.0 * K.h * K.h;
    const double floorC = 1e-4 / K.h;
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* u = d.un.data(); const double* v = d.vn.data();
    const double* rho = d.rhon.data(); const double* m = P.m.data();
    double* kk = d.k.data();
    const std::uint8_t* kind = P.kind.data();

    #pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (kind[a] != 0) { kk[a] = 1.0; continue; }
        double Lxx = 0, Lxy = 0, Lyx = 0, Lyy = 0;
        const double xa = x[a], ya = y[a], ua = u[a], va = v[a];
        d.cells.forEachNeighbourRange(xa, ya, [&](std::size_t b0, std::size_t b1) {
            for (std::size_t b = b0; b < b1; ++b)
            {
                const double rx = xa - x[b], ry = ya - y[b];
                const double r2 = rx * rx + ry * ry;
                if (r2 >= sup2 || b == a) continue;
                const double F = K.F(std::sqrt(r2)) * m[b] / rho[b];
                const double dux = u[b] - ua, duy = v[b] - va;
                const double gx = F * rx, gy = F * ry;
                Lxx += dux * gx; Lxy += dux * gy; Lyx += duy * gx; Lyy += duy * gy;
            }
        });
        const double div = std::abs(Lxx + Lyy);
        const double Sxy = 0.5 * (Lxy + Lyx);
        const double SS = Lxx * Lxx + Lyy * Lyy + 2.0 * Sxy * Sxy;
        kk[a] = div / (div + std::sqrt(SS) + floorC * d.c[a]);
    }
}

} // namespace sph
