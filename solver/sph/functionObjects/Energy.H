/*---------------------------------------------------------------------------*\
  twoPhaseSph: Energy

  Mechanical energy of the fluid particles (a conservation check: with
  alpha = 0 and no walls the total is constant up to the time integration
  error; artificial viscosity and walls dissipate it):

      kinetic   E_k = sum_b 1/2 m_b |u_b|^2
      potential E_p = sum_b m_b (-g) . r_b     (zero at the origin)
      total     E   = E_k + E_p

  per unit depth [J/m] (2D masses are per unit depth). u_b is the stored
  leapfrog velocity u^{n-1/2}. Wall and body particles are not included.

      energy
      {
          type            energy;
          executeControl  timeStep;
          executeInterval 10;
      }

  Output postProcessing/<name>/<startTime>/energy.dat with the columns
  kinetic potential total (all phases), and for a case with more than one
  phase also kinetic_<phase> potential_<phase> total_<phase> per phase;
  and momentum.dat with mass momentumX momentumY xCentre yCentre of all the
  fluid (the centre of mass measures the antisymmetric sloshing modes
  without the noise of a wave gauge); and walls.dat, what the walls and
  bodies give the fluid (the pressure and viscous forces of their particles
  on the fluid particles, PressureGradient_ColagrossiLandrini2003.H):

      forceX forceY    F = sum_a m_a a_a^walls = sum_a sum_b m_a a_ab    [N/m]
      power            P = sum_a sum_b m_a a_ab . u_b                     [W/m]

  over fluid particles a and wall or body particles b: the force of the
  walls on the fluid and its power at the walls' velocity, the power the
  moving walls put into the fluid (a sloshing tank's actuator; 0 for fixed
  walls, which do no work).
      impulseX impulseY, work
                       their integrals since t = 0 [N s/m], [J/m]
      guardImpulseX guardImpulseY, guardCorrections
                       what the wall-penetration guard's put-backs gave the
                       fluid since t = 0 (sum m du of the velocity it
                       removed into the wall, [N s/m]) and how many it made
                       (WallPenetrationGuard.H); not part of F

  F and P are those of the last step (velocities u^n of its start); the
  integrals are summed every step with the leapfrog's kick dt (so the
  fluid's momentum is exactly the impulse plus the guard's plus gravity's, to rounding:
  unit test SolverTest.C) and are kept in the state file, so they continue
  over a restart. With fixed walls the work is 0 and the impulse balances
  the weight. The work goes into the fluid's mechanical energy (energy.dat),
  its elastic energy (weak compressibility) and the artificial viscosity's
  dissipation. probeParticles (saved times, no step) writes nan for F and P
  and the saved integrals.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"

#include <string>
#include <vector>

namespace sph
{

class Energy : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "energy";

    Energy(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    //- Values of the last sample, in the order of the columns
    const std::vector<double>& lastValues() const { return values_; }

protected:
    void sample(const SolverData& d) override;

private:
    std::size_t nPhases_ = 0;   //!< phases with their own columns (0 for one phase)
    SampleTable* table_ = nullptr;
    std::vector<double> values_;
    SampleTable* momentumTable_ = nullptr;
    SampleTable* wallTable_ = nullptr;
};

} // namespace sph
