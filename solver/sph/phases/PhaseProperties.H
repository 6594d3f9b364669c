/*---------------------------------------------------------------------------*\
  twoPhaseSph: PhaseProperties

  The phases of a case (constant/phaseProperties) with their equation of
  state, eq. (6) of Gong et al. (2016), after Colagrossi & Landrini (2003):

      P = B [ (rho/rho0)^gamma - 1 ] + chi

  B = rho0 c0^2 / gamma is given directly (`B`) or through the reference
  sound speed (`c0`); chi (`backgroundPressure`) is shared by all phases.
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

class PhaseProperties
{
    std::vector<Phase> phases_;
    double chi_ = 0.0;

public:
    static PhaseProperties read(const std::filesystem::path& caseDir);
    static PhaseProperties fromDictionary(const Dictionary& dict);

    const std::vector<Phase>& phases() const { return phases_; }
    const Phase& operator[](std::size_t i) const { return phases_[i]; }
    std::size_t size() const { return phases_.size(); }
    double backgroundPressure() const { return chi_; }

    //- Index of a phase by name; FatalError listing the phases if unknown
    int index(const std::string& name) const;
    //- The liquid: the phase with the largest rho0 (-1 without phases)
    int liquid() const;
    std::vector<std::string> names() const;
};

//- Gravity from constant/g ("value (0 -9.81);")
Vector2 readGravity(const std::filesystem::path& caseDir);

} // namespace sph
