/*---------------------------------------------------------------------------*\
  twoPhaseSph: ModifiedDynamicBoundary_English2022

  The modified dynamic boundary (mDBC) of English et al. (2022), as
  DualSPHysics implements it: every wall particle b (all layers, bodies
  included) has a ghost node g mirrored into the fluid through its foot
  point w on the wall surface,

      r_g = 2 r_w - r_b,

  the fluid around g is interpolated there to first order with the kernel-
  gradient-corrected system (Liu & Liu 2006's corrected SPH; English et
  al.'s eq. 8-10)

      [ sum V W          -sum V x_gf W        -sum V y_gf W      ] [ p_g    ]   [ sum V p W    ]
      [ sum V dW/dx      -sum V x_gf dW/dx    -sum V y_gf dW/dx  ] [ dp/dx  ] = [ sum V p dW/dx ]
      [ sum V dW/dy      -sum V x_gf dW/dy    -sum V y_gf dW/dy  ] [ dp/dy  ]   [ sum V p dW/dy ]

  (sums over the fluid f within the support of g, V = m_f / rho_f,
  x_gf = x_g - x_f, grad W taken at g), and the wall particle takes the
  ghost value carried back to it:

      gradient (default, English et al. 2022):   p_b = p_g + (r_b - r_g) . grad p_g
      hydrostatic (DualSPHysics's later "pressure cloning"):
                                                 p_b = p_g + rho_g (g - a_w) . (r_b - r_g)

  with rho_g the Shepard mean of the fluid's density at g and a_w the wall
  particle's prescribed acceleration. Its density is its phase's EOS at p_b.

  Safeguards, as DualSPHysics has them (JSphCpu_mdbc.cpp):
  - a ghost with no fluid in its support: the wall particle is switched
    off, p = chi and rho = rho0 (the rest state; its velocity is the wall's
    as always here);
  - a thinly wetted ghost, sum V W < 0.1 (a tenth of a full support): the
    Shepard value p_g = sum V p W / sum V W, carried hydrostatically, and not
    below chi ("trying to avoid too negative pressures": one splashed
    particle must not pull the wall into tension);
  - an ill-conditioned system (|det| < 1e-3 or a condition number above 50
    of the matrix made dimensionless with h, see below): the Shepard value,
    carried hydrostatically.

  Resolved ambiguities:
  - Pressure is interpolated, not density as in DualSPHysics (single phase,
    p is the EOS of rho, so the two agree to first order): pressure is
    continuous across a water-air interface where density jumps 1000-fold,
    so one interpolation serves both phases and each phase then sees the
    wall in its own state (WallPhaseStates.H), as with the other treatments.
  - DualSPHysics tests conditioning on Dp^2 ||A||_inf ||A^-1||_inf with
    single-precision moments; here A's position columns are divided by h
    and its gradient rows multiplied by h (a dimensionless matrix, I for a
    full uniform support) and the same limit 50 applies to its
    infinity-norm condition number.
  - The Shepard fall-backs are carried hydrostatically (the hydrostatic
    mode's formula) instead of taking the ghost value unchanged: a wall
    particle 1.5 dx deep under a thin film otherwise reads the film's
    pressure, not the pressure its depth gives (Adami et al.'s eq. 27 does
    the same carry).
  - The wall velocity is the prescribed one (English et al.'s free-slip
    form); boundary { mirrorVelocity on; } adds the mirrored velocity in the
    fluid's continuity as for the other treatments.
  - Foot points and normals are those makeBoundaryParticles wrote (the
    nearest point on the wall curve; at a concave corner the corner, so the
    ghost of a corner particle lies on the bisector in the fluid). A ghost
    that falls inside another part of a solid (a thin body) finds little or
    no fluid and takes the fall-backs.

  Two phases: not validated. On damBreak/zhou1999TwoPhase (dx 0.04, the
  Riemann interface, physical air) it diverged at the impact with and
  without mirrorVelocity (2026-12-24), so init() warns for a case of more
  than one phase.

  Reference: A. English, J.M. Dominguez, R. Vacondio, A.J.C. Crespo, P.K.
  Stansby, S.J. Lind, L. Chiapponi, M. Gomez-Gesteira (2022), Modified
  dynamic boundary conditions (mDBC) for general-purpose smoothed particle
  hydrodynamics (SPH): application to tank sloshing, dam break and fish
  pass problems, Comp. Part. Mech. 9, 1-15.
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryTreatment.H"

#include <cstdint>
#include <vector>

namespace sph
{

class ModifiedDynamicBoundary_English2022 : public BoundaryTreatment
{
public:
    enum class Extrapolation { gradient, hydrostatic };

    //- The ghost-node interpolation of one wall particle (exposed for tests)
    struct Ghost
    {
        double p = 0.0;          //!< the wall particle's pressure
        double volumeSum = 0.0;  //!< sum V W at the ghost (1 for a full support)
        enum Mode { dry, thin, shepard, corrected } mode = dry;
    };

    static constexpr const char* typeName = "mDBC";
    static std::vector<std::string> coefficientKeys() { return {"extrapolation"}; }
    explicit ModifiedDynamicBoundary_English2022(const Dictionary& boundary);

    std::string name() const override { return typeName; }
    void init(SolverData& d) override;
    void updateWalls(SolverData& d) override;
    bool wallsIntegrateDensity() const override { return false; }
    //- The ghost node lies as far inside the fluid as the particle is behind
    //  the wall; its interpolation sums the fluid within the support
    double fluidReach(const SolverData& d) const override { return 2.0 * maxWallDepth(d.p) + d.schemes.support(); }

    //- The ghost value of wall particle b (level-n fluid state, current cell list)
    template<class Kernel>
    Ghost ghost(const SolverData& d, const Kernel& K, std::size_t b) const;

private:
    Extrapolation extrapolation_ = Extrapolation::gradient;
    std::vector<std::int64_t> wallIds_;   //!< ids of all wall and body particles
};

} // namespace sph
