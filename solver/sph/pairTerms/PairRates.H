/*---------------------------------------------------------------------------*\
  twoPhaseSph: PairRates

  Which pair terms a run sums (PairLoop.H), and the one call that sums them.
  The selection is the configuration: a model chosen in system/sphSchemes or
  implied by the case (walls that follow continuity, fluid of several
  phases, a phase with nu > 0, rigid bodies) selects its term, and each
  selected list of terms is compiled as its own fused loop. Terms that are
  always present: continuity (either form), artificial viscosity, pressure
  gradient. Optional: two-phase walls, laminar viscosity, rigid-body loads,
  viscosity switch, density diffusion, XSPH: 2^7 = 128 lists; the Riemann
  interface only in the 64 with two-phase walls (192), and the light
  phase's fused kernel count (LightPhaseCount_Rezavand2020.H) only in the
  128 of those: 320 per kernel, each kernel in its own translation unit
  (PairRates_<kernel>.C).
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArtificialViscosity_Monaghan1992.H"
#include "DensityDiffusion_MolteniColagrossi2009.H"
#include "LaminarViscosity_Morris1997.H"
#include "LightPhaseCount_Rezavand2020.H"
#include "RiemannInterface_Rezavand2020.H"
#include "SolverData.H"
#include "Xsph_Monaghan1994.H"

namespace sph
{

//- The selected pair terms of a step, with the coefficients of those that
//  have any (owned by the solver)
struct PairTermSelection
{
    bool wallPhaseStates = false;   //!< fluid of more than one phase (WallPhaseStatesTerm)
    bool wallContinuity = false;    //!< walls follow continuity (dynamic boundary)
    bool mirrorWallVelocity = false; //!< continuity sees walls at the mirrored velocity (boundary mirrorVelocity)
    bool noSlipWalls = false;       //!< the viscous terms see walls at the mirrored velocity (boundary noSlip)
    bool mirrorWallPressure = false; //!< fluid sees walls in its own state carried to them (boundary mirrorPressure)
    bool wallLoads = false;         //!< loads on bodies or patches (WallLoads: d.nLoadSlots > 0)
    //- artificial viscosity (always), its switch if viscosity->switched()
    const ArtificialViscosity::Coefficients* viscosity = nullptr;
    const LaminarViscosity::Coefficients* laminar = nullptr;     //!< null: no phase has nu > 0
    const DensityDiffusion::Coefficients* diffusion = nullptr;   //!< null: none
    //- null: the paper's interface (Continuity and PressureGradient alone);
    //  used only with wallPhaseStates (several phases)
    const RiemannInterface::Coefficients* riemannInterface = nullptr;
    XsphCorrection* xsph = nullptr;                //!< null or epsilon 0: no XSPH
    //- null: no kernel count in the loop; used only with wallPhaseStates
    LightPhaseCounts* lightCount = nullptr;
    double* kNext = nullptr;                       //!< the switch's k^{n+1}
};

//- drho, the accelerations and their wall and body shares, XSPH and the
//  next switch k of every particle at level n. Defined in PairRatesImpl.H
//  and instantiated for each kernel of the table (Kernels.H) in its own
//  PairRates_<kernel>.C: a kernel without one is a link error naming it.
template<class Kernel>
void computePairRates(SolverData& d, const Kernel& K, const PairTermSelection& s);


} // namespace sph
