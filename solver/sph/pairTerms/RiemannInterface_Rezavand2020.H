/*---------------------------------------------------------------------------*\
  twoPhaseSph: RiemannInterface_Rezavand2020

  The water-air interface of Rezavand, Zhang & Hu (2020) for pairs of
  different phases (`phaseInterface { type Rezavand2020; }`; the paper's
  Colagrossi-Landrini terms alone: `type ColagrossiLandrini2003`, the
  default). Across the interface the pair sees the state of the linearised
  (acoustic) Riemann problem between a and b, with the impedances
  Z = rho0 c0 of their phases:

      p* = (Z_b P_a + Z_a P_b) / (Z_a + Z_b)
      u* = (Z_a u_a + Z_b u_b) / (Z_a + Z_b)

  and continuity (eq. 3) and the pressure gradient (eq. 4) use 2 (u_a - u*)
  in place of u_ab and 2 p* in place of P_a + P_b:

      drho_a/dt = rho_a sum_b (m_b/rho_b) 2 (u_a - u*) . grad_a W_ab
      du_a/dt   = - sum_b m_b 2 p* / (rho_a rho_b) grad_a W_ab + ...

  With w_ab = Z_b / (Z_a + Z_b): u_a - u* = w_ab u_ab and 2 p* - (P_a + P_b)
  = (2 w_ab - 1)(P_a - P_b), so the term adds to what Continuity and
  PressureGradient summed (they run before it) the differences

      rho_a (m_b/rho_b) (2 w_ab - 1) u_ab . grad W          (continuity)
      - m_b (2 w_ab - 1)(P_a - P_b) / (rho_a rho_b) grad W   (momentum)

  Why: with the paper's terms an air particle enters the water's continuity
  with its volume as a water particle would, and feels the water's pressure
  over its own density, a light mass on the heavy phase's spring that
  oscillates at sqrt(gamma_w B_w / rho_air) (StableTimeStep_Gong2016.H).
  Here water sees air as a free surface at the air's pressure (w ~ Z_air /
  Z_water: p* ~ P_air, u* ~ u_water) and air sees water as a moving wall
  (2 (u_a - u*) ~ 2 (u_air - u_water), the mirror velocity), each with its
  own sound speed. p* is symmetric in a and b, so the pair force stays
  antisymmetric: momentum is conserved exactly.

  Resolved choices: Z from rho0 and c0 of each phase (as in SPHinXsys's
  multi-phase dynamics: the weights are constants per pair of phases); the
  artificial viscosity (eq. 7) is kept across the interface (no Riemann
  dissipation in p*); walls appear in a's phase (WallPhaseStatesTerm), so
  wall pairs are same-phase pairs and unchanged, as are all same-phase
  pairs: single-phase results are bitwise those without it.

  Reference: M. Rezavand, C. Zhang, X. Hu (2020), A weakly compressible SPH
  method for violent multi-phase flows with high density ratio, J. Comput.
  Phys. 402, 109092.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PairLoop.H"
#include "SelectionTable.H"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct RiemannInterface
{
    //- `phaseInterface { type Rezavand2020; }` (no coefficients)
    struct Coefficients
    {
        static constexpr const char* typeName = "Rezavand2020";
        static std::vector<std::string> coefficientKeys() { return {}; }

        Coefficients() = default;
        explicit Coefficients(const Dictionary&) {}
    };
    //- The interface family: ColagrossiLandrini2003 (null: the paper's terms
    //  alone) | Rezavand2020, one line per type (RiemannInterface_Rezavand2020.C)
    using Table = SelectionTable<Coefficients, const Dictionary&>;
    static const Table& table();
    static constexpr const char* paperType = "ColagrossiLandrini2003";
    //- The model of system/sphSchemes (the paper's if it has no phaseInterface)
    static std::unique_ptr<Coefficients> New(const Dictionary& sphSchemes);

    static constexpr std::size_t maxPhases = 8;
    static constexpr bool onWalls = false;
    struct Local { double sum = 0.0; };

    std::size_t nPhases;
    std::array<double, maxPhases * maxPhases> w2m1{};   //!< 2 w_ab - 1 per (phase a, phase b)
    const std::int32_t* phase;
    double* drho;

    explicit RiemannInterface(SolverData& d);

    SPH_PAIR_INLINE void pair(const PairParticle& a, const Pair& q, Local& l, SharedSums& s) const
    {
        if (q.wall) return;
        const std::int32_t kb = phase[q.b];
        if (kb == a.phase) return;
        const double c = w2m1[static_cast<std::size_t>(a.phase) * nPhases + static_cast<std::size_t>(kb)];
        l.sum += c * q.mb / q.rb * q.F * q.urdot;
        const double df = c * q.mb * (a.p - q.pb) / (a.rho * q.rb) * q.F;
        s.ax -= df * q.rx;
        s.ay -= df * q.ry;
    }
    SPH_PAIR_INLINE void fluid(const PairParticle& a, const Local& l) const { drho[a.i] += a.rho * l.sum; }
    SPH_PAIR_INLINE void wall(const PairParticle&, const Local&) const {}
};

} // namespace sph
