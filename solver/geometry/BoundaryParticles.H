/*---------------------------------------------------------------------------*\
  twoPhaseSph: BoundaryParticles

  What makeBoundaryParticles does, as library code: wall and body particles
  from the physical curves named in system/boundaryDict.

    geometry    "constant/geometry/tank.geo";   // relative to the case
    patches
    {
        tank
        {
            curves      (walls);    // physical curves (a list, or one word)
            type        wall;       // wall (fixed or moving tank) | body (rigid body)
            fluidSide   inside;     // inside | outside (closed curves),
                                    // left | right (any curve, along its direction)
            layers      3;          // optional, default ceil(2 h / dx)
            phase       water;      // optional: phase whose rho0 the particles
                                    //   start with (default: the first phase)
        }
    }

  Every patch is one group (group index = patch index, in file order; the
  StateInfo groupNames are the patch names). Its particles come from
  WallLayerGenerator on all its curves together: kind wall or body, layer
  k, foot point (wx, wy), unit normal (nx, ny) into the fluid, rho = rho0,
  p = chi (the background pressure), m = rho0 dx^2, velocity zero.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "ParticleSet.H"
#include "PhaseProperties.H"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sph
{

struct BoundaryPatchSummary
{
    std::string name, type, fluidSide, phase;
    std::vector<std::string> curves;
    int nLayers = 0;
    std::vector<std::size_t> perLayer;   //!< particles in each layer
    std::size_t nParticles = 0;
};

struct BoundaryResult
{
    ParticleSet walls;                        //!< kind wall/body, ids 0..N-1
    std::vector<std::string> groupNames;      //!< patch names
    std::vector<BoundaryPatchSummary> patches;
    std::size_t nCrossPatchClose = 0;         //!< particles closer than dx/2 to another patch's

    void print(std::ostream& os) const;
};

//- Build the patches of boundaryDict (see the header comment); h is the
//  smoothing length (default layers ceil(2h/dx))
BoundaryResult makeBoundary(const Dictionary& boundaryDict, const std::filesystem::path& caseDir,
                            const PhaseProperties& phases, double dx, double h, bool verbose = false);

} // namespace sph
