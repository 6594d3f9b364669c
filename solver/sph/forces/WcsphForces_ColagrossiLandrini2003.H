/*---------------------------------------------------------------------------*\
  twoPhaseSph: WcsphForces_ColagrossiLandrini2003

  The pair loop of the weakly compressible model of Gong et al. (2016),
  after Colagrossi & Landrini (2003), gather formulation (each particle a
  writes only its own rates):

  continuity, eq. (3):   drho_a/dt = rho_a sum_b (m_b/rho_b) u_ab . grad_a W_ab
  momentum, eq. (10):    du_a/dt = - sum_b m_b [ (P_a + P_b)/(rho_a rho_b)
                                                 + Pi_ab ] grad_a W_ab + g
  artificial viscosity, eqs. (7)-(8):
                         Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab  if u_ab.r_ab < 0
                         mu_ab = h (k_a + k_b)/2 u_ab.r_ab / (r_ab^2 + eta^2)
  laminar viscosity (Morris, Fox & Zhu 1997), when a phase has nu > 0:
                         du_a/dt += sum_b m_b (mu_a + mu_b)/(rho_a rho_b)
                                    r_ab.grad_a W_ab / (r_ab^2 + eta^2) u_ab
                         mu = rho nu of each particle's phase; a wall or body
                         particle takes the fluid particle's mu (no slip at
                         the wall's velocity). Symmetric in a, b: momentum is
                         conserved; nu grad^2 u on a regular lattice.
  XSPH (Monaghan 1994):  du_a^XSPH = eps sum_b (m_b / rhobar_ab) (u_b - u_a) W_ab
                         over fluid neighbours of a's own phase (walls
                         excluded: XSPH smooths the fluid velocity, it is not
                         a wall friction).

  With the switch on, the same loop accumulates the velocity gradient
  L_a = sum_b V_b (u_b - u_a) (x) grad_a W_ab and gives k_a of eq. (9)
  (ViscositySwitch_ColagrossiLandrini2003.H), which the NEXT step uses.

  The wall and body particles' share of a fluid particle's acceleration
  (pressure and viscous terms of the neighbours b that are not fluid) is
  kept apart as well (SolverData::wax, way), with its power at the walls'
  velocity, sum_b a_ab . u_b (SolverData::wpw): what the walls give the
  fluid, the Energy function object's walls.dat. The pair force is antisymmetric
  (m_a m_b [(P_a+P_b)/(rho_a rho_b) + Pi_ab] grad W_ab), so the fluid-fluid
  pairs cancel and the fluid's momentum changes only by gravity and this.

  Fluid particles get all three; wall particles of the dynamic boundary
  (Gomez-Gesteira & Dalrymple 2004) get the continuity rate only. The kernel
  and the optional terms are template parameters: no branch on a model
  choice inside the loop.

  Two phases (Colagrossi & Landrini 2003, as the paper uses them): the
  continuity, pressure and viscosity sums run over all neighbours whatever
  their phase, with the pair means of c and rho; a wall particle appears to
  a fluid particle of phase k in phase k's state (WallPhaseStates.H).

  Resolved ambiguities:
  - XSPH within each phase only. The paper says "the standard XSPH"; across
    the interface its weight m_b / rhobar_ab makes one water neighbour pull an
    air particle as hard as two air neighbours (m_w / rhobar = 2 dx^2 vs
    dx^2), so the air at the interface would be carried with the water and
    the interface smeared, while a water particle hardly feels the air
    (m_a / rhobar = dx^2 / 500). A tangential velocity jump across an
    inviscid interface is physical; XSPH is meant to order particles within
    one continuum, like the per-phase MLS re-initialisation of Colagrossi &
    Landrini (2003). A single-phase case is unchanged.
  - the velocities and densities in the rates are those predicted at level n
    (u^n = u^{n-1/2} + dt^{n-1}/2 a^{n-1}), which makes eqs. (11)-(13) the
    usual kick-drift-kick leapfrog for a varying step;
  - eta^2 = eta h^2 with eta = 0.01 (Monaghan's usual choice);
  - the switch k of eq. (9) is lagged by one step: k^n comes from the
    velocity gradient of level n-1, computed in the previous step's pair
    loop. A separate gradient pass before the rates cost 27 % of the
    instructions of a step (callgrind, Zhou case at dx = 0.004); in one step (CFL-limited
    by the sound speed) the velocity field changes by a fraction |u| dt / h
    < 1 % of its variation over a kernel, and so does k.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"
#include "DensityDiffusion_MolteniColagrossi2009.H"
#include "ViscositySwitch_ColagrossiLandrini2003.H"

#include <cmath>
#include <stdexcept>

namespace sph
{

template<class Kernel, bool WithXsph, bool DynamicWalls, bool WithSwitch, bool WithDiffusion, bool MultiPhase,
         bool WithLaminar, bool WithBodies>
void computeRates(SolverData& d, const Kernel& K)
{
    auto& P = d.p;
    const std::size_t n = P.size();
    const double h = K.h;
    const double sup2 = 4.0 * h * h;
    const double eta2 = d.schemes.eta * h * h;
    const double alpha = d.schemes.alpha;
    const double eps = d.schemes.xsphEpsilon;
    const double gx = d.g[0], gy = d.g[1];

    const double* x = P.x.data(); const double* y = P.y.data();
    const double* u = d.un.data(); const double* v = d.vn.data();
    const double* rho = d.rhon.data(); const double* p = P.p.data();
    const double* m = P.m.data(); const double* c = d.c.data(); const double* kk = P.k.data();
    // two-phase walls: a wall particle in phase k's state for a fluid particle of phase k
    // (MultiPhase: fluid of more than one phase; a single-phase run compiles none of it)
    const std::size_t np = d.wallPhases;
    const double* wRho = d.wallRho.data(); const double* wC = d.wallC.data(); const double* wM = d.wallM.data();
    double* kNext = d.k.data();
    const double floorC = 1e-4 / h;
    const double delta = d.schemes.diffusionDelta;
    const bool hydro = d.schemes.diffusionHydrostatic;
    const std::int32_t* phase = P.phase.data();
    const auto& phases = d.phases.phases();
    const std::uint8_t* kind = P.kind.data();
    double* ax = P.ax.data(); double* ay = P.ay.data(); double* drho = P.drho.data();
    double* xu = d.xu.data(); double* xv = d.xv.data();
    double* wax = d.wax.data(); double* way = d.way.data(); double* wpw = d.wpw.data();
    // rigid bodies (RigidBodies.H): each fluid particle's share from each body's
    // particles, pressure and viscous parts and their moments about the body's
    // centre of mass (WithBodies: a case without bodies compiles none of it;
    // as a run-time branch it cost 6.5 % instructions: callgrind, Zhou dx 0.02)
    constexpr std::size_t kMaxBodies = maxRigidBodies;   // RigidBodies::fromDictionary checks it
    const std::size_t nb = d.bodies.size();
    if (nb > kMaxBodies) throw std::logic_error("computeRates: more rigid bodies than maxRigidBodies");
    const int* bodyOfGroup = d.bodyOfGroup.data();
    const std::int32_t* group = P.group.data();
    double* bodyShare = d.bodyShare.data();
    double bcx[kMaxBodies] = {}, bcy[kMaxBodies] = {};
    for (std::size_t j = 0; j < nb; ++j) { bcx[j] = d.bodies[j].X[0]; bcy[j] = d.bodies[j].X[1]; }

    #pragma omp parallel for schedule(dynamic, 256)   // walls and fluid cost differently: balance
    for (std::size_t a = 0; a < n; ++a)
    {
        const bool fluid = kind[a] == 0;
        // wall particles keep ax, ay: their prescribed acceleration (PrescribedMotion)
        if (!fluid && !DynamicWalls) { drho[a] = 0.0; kNext[a] = 1.0; continue; }

        const double xa = x[a], ya = y[a], ua = u[a], va = v[a];
        const double ra = rho[a], pa = p[a], ca = c[a], ka = kk[a];
        double sdrho = 0, sax = 0, say = 0, sxu = 0, sxv = 0, swx = 0, swy = 0, swp = 0;
        double Lxx = 0, Lxy = 0, Lyx = 0, Lyy = 0;
        double bs[6 * kMaxBodies];
        if constexpr (WithBodies) for (std::size_t q = 0; q < 6 * nb; ++q) bs[q] = 0.0;
        double sdiff = 0;
        const std::int32_t pha = phase[a];
        const double nua = WithLaminar ? phases[pha].nu : 0.0;
        // hydrostatic density difference per unit g.(r_b - r_a): rho0 / c0^2
        const double rhoHFactor = (WithDiffusion && fluid && hydro)
                                ? phases[pha].rho0 / (phases[pha].c0 * phases[pha].c0) : 0.0;

        // always_inline: GCC 12 otherwise outlines this lambda once the loop body
        // grows (every captured variable is then reloaded per pair: +30 % instructions)
        d.cells.forEachNeighbourRange(xa, ya, [&](std::size_t b0, std::size_t b1) __attribute__((always_inline)) {
            for (std::size_t b = b0; b < b1; ++b)
            {
                const double rx = xa - x[b], ry = ya - y[b];
                const double r2 = rx * rx + ry * ry;
                if (r2 >= sup2 || b == a) continue;
                const double r = std::sqrt(r2);
                const double F = K.F(r);
                const double uabx = ua - u[b], uaby = va - v[b];
                const double urdot = uabx * rx + uaby * ry;    // u_ab . r_ab
                double mb = m[b], rb = rho[b], cb = c[b];
                if (MultiPhase && fluid && kind[b] != 0)
                {
                    const std::size_t q = b * np + static_cast<std::size_t>(pha);
                    mb = wM[q]; rb = wRho[q]; cb = wC[q];
                }
                // continuity: (m_b/rho_b) u_ab . grad W, grad W = F r_ab
                sdrho += mb / rb * F * urdot;
                if (!fluid) continue;
                double term = (pa + p[b]) / (ra * rb);
                if (urdot < 0.0)
                {
                    const double mu = h * 0.5 * (ka + kk[b]) * urdot / (r2 + eta2);
                    term += -alpha * 0.5 * (ca + cb) * mu / (0.5 * (ra + rb));
                }
                if constexpr (WithLaminar)
                {
                    // (mu_a + mu_b)/(rho_a rho_b) = nu_a/rho_b + nu_b/rho_a
                    const double nub = kind[b] == 0 ? phases[phase[b]].nu : nua;
                    const double lam = mb * (nua / rb + nub / ra) * F * r2 / (r2 + eta2);
                    sax += lam * uabx;
                    say += lam * uaby;
                    if (kind[b] != 0)
                    {
                        swx += lam * uabx;
                        swy += lam * uaby;
                        swp += lam * (uabx * u[b] + uaby * v[b]);
                        const int j = WithBodies ? bodyOfGroup[group[b]] : -1;
                        if (WithBodies && j >= 0)
                        {
                            double* s6 = bs + 6 * j;
                            const double dxb = x[b] - bcx[j], dyb = y[b] - bcy[j];
                            s6[2] += lam * uabx;
                            s6[3] += lam * uaby;
                            s6[5] += lam * (dxb * uaby - dyb * uabx);
                        }
                    }
                }
                const double f = mb * term * F;
                sax -= f * rx;
                say -= f * ry;
                if (kind[b] != 0)
                {
                    swx -= f * rx;
                    swy -= f * ry;
                    swp -= f * (rx * u[b] + ry * v[b]);
                    const int j = WithBodies ? bodyOfGroup[group[b]] : -1;
                    if (WithBodies && j >= 0)
                    {
                        // a_ab = -f r_ab, split into the pressure term of eq. (4) and the
                        // viscous rest; moment (r_b - X_j) x a_ab
                        const double fp = mb * ((pa + p[b]) / (ra * rb)) * F, fv = f - fp;
                        const double arm = (x[b] - bcx[j]) * ry - (y[b] - bcy[j]) * rx;
                        double* s6 = bs + 6 * j;
                        s6[0] -= fp * rx; s6[1] -= fp * ry;
                        s6[2] -= fv * rx; s6[3] -= fv * ry;
                        s6[4] -= fp * arm; s6[5] -= fv * arm;
                    }
                }
                if constexpr (WithSwitch)
                {
                    const double vF = mb / rb * F;   // L += V_b (u_b - u_a) (x) F r_ab
                    Lxx -= uabx * vF * rx; Lxy -= uabx * vF * ry;
                    Lyx -= uaby * vF * rx; Lyy -= uaby * vF * ry;
                }
                if constexpr (WithDiffusion)
                {
                    if (kind[b] == 0 && (!MultiPhase || phase[b] == pha))
                    {
                        const double rH = rhoHFactor * (gx * (-rx) + gy * (-ry));   // g.(r_b - r_a)
                        sdiff += mb / rb * F * (rb - ra - rH);
                    }
                }
                if constexpr (WithXsph)
                {
                    if (kind[b] == 0 && phase[b] == pha)
                    {
                        const double w = mb / (0.5 * (ra + rb)) * K.W(r);
                        sxu -= w * uabx;
                        sxv -= w * uaby;
                    }
                }
            }
        });
        drho[a] = ra * sdrho;
        if (fluid)
        {
            if constexpr (WithDiffusion) drho[a] += densityDiffusionRate(sdiff, delta, h, phases[pha].c0);
            ax[a] = sax + gx;
            ay[a] = say + gy;
            wax[a] = swx;
            way[a] = swy;
            wpw[a] = swp;
            if constexpr (WithBodies)
                for (std::size_t q = 0; q < 6 * nb; ++q) bodyShare[a * 6 * nb + q] = bs[q];
            if constexpr (WithXsph) { xu[a] = eps * sxu; xv[a] = eps * sxv; }
            if constexpr (WithSwitch)
                kNext[a] = viscositySwitch(Lxx, Lxy, Lyx, Lyy, floorC * ca);
            else
                kNext[a] = 1.0;
        }
        else
        {
            kNext[a] = 1.0;
        }
    }
}

} // namespace sph
