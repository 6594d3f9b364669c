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
  (DualSPHysics 5.4's mDBC2 clones so, with rho0 and the normal part of
  r_b - r_g; its first mDBC used the gradient.) Why the carry matters with
  mirrorVelocity: a fluid particle above the ghost at a higher pressure than
  its neighbours tilts the fitted gradient, and carried back over 2 d the
  wall reads lower, into tension where the particle pushes (unit test
  Mdbc.PhaseGhostLimitedToItsParticlesCarriedRange: +20 kPa on one particle,
  the wall at -3.3 kPa). On damBreak/zhou1999 at dx 0.01 a thin film on the
  left wall rang so (its particle at +-1.5 MPa, the walls following it) until
  one of three runs diverged (t* 7.94); from the same state the hydrostatic
  carry damped the ringing within 0.005 s, and its three runs reached t* 8
  (README "Accuracy", 2026-12-25). The tutorial takes hydrostatic; the
  default stays the paper's gradient.

  Safeguards, as DualSPHysics has them (JSphCpu_mdbc.cpp):
  - a ghost with no fluid in its support: the wall particle is switched
    off, p = chi and rho = rho0 (the rest state; its velocity is the wall's
    as always here);
  - a thinly wetted ghost, sum V W < 0.1 (a tenth of a full support): the
    Shepard value sum V p W / sum V W, carried hydrostatically (below), and
    not below chi ("trying to avoid too negative pressures": one splashed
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
  - The Shepard fall-backs are carried hydrostatically instead of taking
    the ghost value unchanged: a wall particle 1.5 dx deep under a thin film
    otherwise reads the film's pressure, not the pressure its depth gives
    (Adami et al.'s eq. 27 does the same carry). The carry starts at the
    fluid's weighted centroid r_c = sum V W r_f / sum V W (= r_g + (A01,
    A02) / A00), where the Shepard mean is the pressure of a linear field,
    not at the ghost: a fall-back is a ghost whose support is cut (a free
    surface, a water-air interface, a corner), and there the centroid lies
    up to h from the ghost; carried from the ghost, a side wall's particle
    just above the water read the water's pressure h below it (unit test
    RiemannInterface.MdbcPerPhaseGhostsAreEachPhasesOwn: 512 Pa too high at
    dx 0.05, now within 0.01 Pa of the hydrostatic line). Since
    2026-12-24; before, the carry began at the ghost (single-phase results
    moved: README "Wall treatments on one sensor").
  - The wall velocity is the prescribed one (English et al.'s free-slip
    form); boundary { mirrorVelocity on; } adds the mirrored velocity in the
    fluid's continuity as for the other treatments.
  - Foot points and normals are those makeBoundaryParticles wrote (the
    nearest point on the wall curve; at a concave corner the corner, so the
    ghost of a corner particle lies on the bisector in the fluid). A ghost
    that falls inside another part of a solid (a thin body) finds little or
    no fluid and takes the fall-backs.

  Two phases (perPhase on, the default; beyond English et al., who treat
  one phase): each phase k gets its own ghost value from its own particles
  alone (the moments summed per phase in the same pass), which the wall
  shows to phase k (SolverData::wallPhasePressure, WallPhaseStates.H); a
  phase with no particle at the ghost sees the value over all phases. The
  pressure is continuous across a water-air interface but its gradient
  jumps 1000-fold (rho g), so one first-order fit across the interface is
  wrong for both phases near it: on the hydrostatic two-layer column (dx
  0.05) the air's wall particles at the interface read 308 Pa above the
  air's pressure with one ghost, 5e-5 Pa with their own (unit test). A
  phase's own value is limited to the range of its particles' pressures
  carried hydrostatically to the wall particle, p_f + rho_f (g - a_w) .
  (r_b - r_f) (exact for hydrostatics, so the limit never acts there): a
  phase with a few particles at the ghost fits a gradient that is noise,
  and extrapolated over 2 d it gave an air wall particle tens of kPa of
  tension; two air particles pinned 0.1 dx apart in the impact corner by
  the guard were then pulled through the wall (damBreak/zhou1999TwoPhase,
  dx 0.04, mirrorVelocity, write interval 0.013 s: diverged at t = 0.842 s
  without the limit). With one ghost over all phases (perPhase off) the
  same case diverged at the impact (t = 0.54 and 0.76 s, with and without
  mirrorVelocity). The wall particle's own pressure (written, probed) is
  the unlimited ghost over all phases either way, bitwise.

  Reference: A. English, J.M. Dominguez, R. Vacondio, A.J.C. Crespo, P.K.
  Stansby, S.J. Lind, L. Chiapponi, M. Gomez-Gesteira (2022), Modified
  dynamic boundary conditions (mDBC) for general-purpose smoothed particle
  hydrodynamics (SPH): application to tank sloshing, dam break and fish
  pass problems, Comp. Part. Mech. 9, 1-15.
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryTreatment.H"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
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
    static std::vector<std::string> coefficientKeys() { return {"extrapolation", "perPhase"}; }
    //- Reads extrapolation (gradient), perPhase (on)
    explicit ModifiedDynamicBoundary_English2022(const Dictionary& boundary);

    std::string name() const override { return typeName; }
    void init(SolverData& d) override;
    void updateWalls(SolverData& d) override;
    bool wallsIntegrateDensity() const override { return false; }
    //- The ghost node lies as far inside the fluid as the particle is behind
    //  the wall; its interpolation sums the fluid within the support
    double fluidReach(const SolverData& d) const override { return 2.0 * maxWallDepth(d.p) + d.schemes.support(); }

    //- The ghost value of wall particle b over all fluid (level-n fluid state,
    //  current cell list); with phasePressure (nPhases entries) also each
    //  phase's own value, limited to the range of its particles' pressures
    //  carried to b (a phase with no particle at the ghost: the one over all)
    template<class Kernel>
    Ghost ghost(const SolverData& d, const Kernel& K, std::size_t b, std::size_t nPhases = 1,
                double* phasePressure = nullptr) const;

    static constexpr std::size_t maxPhases = 8;

private:
    //- The corrected system's moments of one set of fluid particles at a ghost
    //  (left uninitialised by construction, so that the per-phase array costs
    //  nothing where it is not used: reset() before summing)
    struct Moments
    {
        Eigen::Matrix3d A;
        Eigen::Vector3d rhs;
        double srho;   //!< sum V rho W
        //- the range of p_f + rho_f (g - a_w) . (r_b - r_f) over the set (each particle's
        //  pressure carried to the wall particle): the bounds of a phase's own ghost value
        double lo, hi;
        void reset()
        {
            A.setZero(); rhs.setZero(); srho = 0.0;
            lo = std::numeric_limits<double>::infinity(); hi = -lo;
        }
    };
    //- What carrying a ghost value back to its wall particle needs
    struct GhostFrame
    {
        double h = 0.0, chi = 0.0;
        double dbx = 0.0, dby = 0.0;   //!< r_b - r_g
        double gx = 0.0, gy = 0.0;     //!< g - a_w
    };
    //- The wall particle's value from one set of moments, with the safeguards
    Ghost solve(const Moments& M, const GhostFrame& f) const;

    Extrapolation extrapolation_ = Extrapolation::gradient;
    bool perPhase_ = true;                //!< each phase its own ghost (two phases)
    std::size_t nPhases_ = 1;             //!< > 1: perPhase with several phases
    std::vector<std::int64_t> wallIds_;   //!< ids of all wall and body particles
};

} // namespace sph
