/*---------------------------------------------------------------------------*\
  twoPhaseSph: PhaseProperties

  The phases of a case (constant/phaseProperties) with their equation of
  state, eq. (6) of Gong et al. (2016), after Colagrossi & Landrini (2003):

      P = B [ (rho/rho0)^gamma - 1 ] + chi

  B = rho0 c0^2 / gamma is given directly (`B`), through the reference
  sound speed (`c0`), or from the scene (`soundSpeed`, below); chi
  (`backgroundPressure`) is shared by all phases.

  Sound speed from the scene (issue 14), a weakly compressible fluid being as
  soft as the flow allows (Monaghan 1994: c0 >= 10 |u|max keeps the density
  within 1 %), so that a scene that allows a softer fluid takes larger steps:

      soundSpeed { type fromDepth; coefficient 20; }   c0 = coefficient sqrt(|g| H)
      soundSpeed { type fromSpeed; speed 6.15; mach 0.1; }  c0 = speed / mach

  H is the liquid's depth as seeded (seedParticles records it in the state
  file, so a restart or post-processing uses the same c0), or `depth` [m]
  when given. coefficient 20 by default: the fastest flow a still column of
  depth H makes of itself is the dam-break front, 2 sqrt(g H) (Ritter), and
  10 x that is Monaghan's bound (DualSPHysics's default coefsound 20 is the
  same choice). Not for impact pressure or trapped air: the pressure of an
  impact scales with rho c and a bubble's stiffness with the air's c (a softer
  fluid cushions, and rings, at the wrong frequency). One B, c0 of a phase:
  exactly one of B, c0, soundSpeed.
  Colagrossi & Landrini's artificial cohesion of the light phase (- a rho^2)
  is not modelled: the paper does not use it, and no case here needs it.

  Reference: K. Gong, S. Shao, H. Liu, B. Wang, S.-K. Tan (2016), Two-phase
  SPH simulation of fluid-structure interactions, J. Fluids Struct. 65,
  155-179. A. Colagrossi, M. Landrini (2003), Numerical simulation of
  interfacial flows by smoothed particle hydrodynamics, J. Comput. Phys.
  191, 448-475.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph
{

struct Phase
{
    std::string name;
    double rho0 = 1000.0;   //!< reference density [kg/m^3]
    double gamma = 7.0;     //!< Tait exponent [-]
    double B = 0.0;         //!< stiffness [Pa]
    double c0 = 0.0;        //!< reference sound speed sqrt(gamma B / rho0) [m/s]
    double chi = 0.0;       //!< background pressure (shared) [Pa]
    double nu = 0.0;        //!< kinematic viscosity [m^2/s] (0: inviscid + artificial viscosity)

    double pressure(double rho) const
    {
        return B * (powGamma(rho / rho0) - 1.0) + chi;
    }

    //- (rho/rho0)^gamma; gamma = 7 (water) without std::pow (per particle per step)
    double powGamma(double r) const
    {
        if (gamma == 7.0) { const double r2 = r * r; return r2 * r2 * r2 * r; }
        return std::pow(r, gamma);
    }

    //- Inverse of pressure() (used for hydrostatic starts
    //  and wall densities); clipped so that a tension below -B gives a
    //  tiny positive density instead of NaN.
    double density(double p) const
    {
        const double r = 1.0 + (p - chi) / B;
        return rho0 * std::pow(r > 1e-6 ? r : 1e-6, 1.0 / gamma);
    }

    //- Sound speed c = sqrt(dP/drho)
    double soundSpeed(double rho) const
    {
        const double r = rho / rho0;
        return std::sqrt(gamma * B / rho0 * powGamma(r) / r);
    }
};

//- A phase's `soundSpeed` rule (see the top of this file)
struct SoundSpeedRule
{
    enum class Type { fromDepth, fromSpeed };
    Type type = Type::fromDepth;
    double coefficient = 20.0;   //!< fromDepth: c0 = coefficient sqrt(|g| H)
    double depth = 0.0;          //!< fromDepth: H [m] as given (0: the seeded liquid's depth)
    double speed = 0.0;          //!< fromSpeed: the largest speed the flow reaches [m/s]
    double mach = 0.1;           //!< fromSpeed: c0 = speed / mach
    double usedDepth = 0.0;      //!< fromDepth: the H of c0, once resolved
    std::shared_ptr<const Dictionary> dict;   //!< the soundSpeed dictionary (messages)
};

class PhaseProperties
{
    std::vector<Phase> phases_;
    std::vector<std::optional<SoundSpeedRule>> rules_;   // per phase
    double chi_ = 0.0;
    bool resolved_ = true;

public:
    static PhaseProperties read(const std::filesystem::path& caseDir);
    static PhaseProperties fromDictionary(const Dictionary& dict);

    const std::vector<Phase>& phases() const { return phases_; }
    const Phase& operator[](std::size_t i) const { return phases_[i]; }
    std::size_t size() const { return phases_.size(); }
    double backgroundPressure() const { return chi_; }

    //- Whether every phase has its B and c0 (false until resolveSoundSpeeds
    //  when a phase's sound speed is fromDepth: B and c0 are NaN until then)
    bool resolved() const { return resolved_; }
    //- B and c0 of the phases with a fromDepth rule, for the liquid depth
    //  depth [m] (0: unknown) from depthSource (for the message when it is
    //  unknown and needed) and gravity g; FatalError naming the dictionary
    //  and key when the depth is needed and unknown.
    void resolveSoundSpeeds(double depth, const Vector2& g, const std::string& depthSource);
    //- One line per phase with a rule: how its c0 was set (for the logs)
    std::string describeSoundSpeeds() const;

    //- Index of a phase by name; FatalError listing the phases if unknown
    int index(const std::string& name) const;
    //- The liquid: the phase with the largest rho0 (-1 without phases)
    int liquid() const;
    std::vector<std::string> names() const;
};

//- Gravity from constant/g ("value (0 -9.81);")
Vector2 readGravity(const std::filesystem::path& caseDir);

} // namespace sph
