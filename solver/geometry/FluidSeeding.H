/*---------------------------------------------------------------------------*\
  twoPhaseSph: FluidSeeding

  What seedParticles does, as library code: fill the physical surfaces
  named in system/seedDict with fluid particles of their phase.

    geometry    "constant/geometry/tank.geo";   // relative to the case
    regions
    {
        water
        {
            surface     water;      // physical surface (default: region name)
            phase       water;      // phase of constant/phaseProperties (default: region name)
            freeSurface 0.6;        // optional: y of the free surface [m]
                                    //   (default: the region's own top on
                                    //   each vertical line)
            latticeOrigin (0 0);    // optional: lattice alignment point
        }
    }
    hydrostatic     on;             // default on
    latticeOrigin   (0 0);          // optional default for every region

  Each region is seeded on the square lattice of LatticeSeeder (nodes at
  (i + 1/2) dx from the region's bounding-box min corner, or from the
  lattice origin). With hydrostatic on, a particle at (x, y) gets the
  weight of everything above it on its vertical line,

      p = chi + gz * sum_R rho0_R * |{s >= y : (x, s) inside R, s <= top_R}|

  over all regions R (gz = -g_y, chi the background pressure: p = chi at a
  free surface with nothing above): in a single region the pressure under
  the local surface, p = chi + rho0 gz (y_surface(x) - y), also under a
  sloped or curved surface; water under an air layer starts with the air's
  weight on it, the two-layer formula of shared/reference/README.md
  ("Two-phase"). `freeSurface` sets a region's top instead: R then counts
  as filled from below up to y = freeSurface on every vertical line
  through it, and its own particles get p = chi + rho0 gz (freeSurface - y)
  plus the weight above freeSurface (the single-level rule, e.g. for a
  region whose polygon top is not the water level). Density rho = phase.density(p) from the
  Tait equation of state, mass rho dx^2; with hydrostatic off, p = chi,
  rho = rho0. Velocities are zero.
  Two regions may not overlap: a particle of one region inside the surface
  of another is a FatalError naming both.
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

struct SeedRegionSummary
{
    std::string name, surface, phase;
    std::size_t nParticles = 0;
    double mass = 0.0;          //!< sum of particle masses [kg/m]
    double surfaceArea = 0.0;   //!< area of the polygon [m^2]
    double latticeArea = 0.0;   //!< nParticles dx^2 [m^2]
    double freeSurface = 0.0;   //!< y of the free surface used [m]
};

struct FluidSeedResult
{
    ParticleSet fluid;                        //!< kind fluid, ids 0..N-1
    std::vector<SeedRegionSummary> regions;
    //- The liquid's depth [m]: the vertical extent of the regions of the
    //  densest phase, from the lowest bottom to the highest top (freeSurface
    //  where given); 0 without such a region. Recorded in the state file
    //  (StateInfo::liquidDepth) for soundSpeed { type fromDepth; }.
    double liquidDepth = 0.0;
    //- The phases as seeded: the given ones with a fromDepth sound speed
    //  resolved for liquidDepth (the hydrostatic densities use it)
    PhaseProperties phases;

    //- Table of the regions (particles, mass, area check)
    void print(std::ostream& os, double dx) const;
};

//- Seed the regions of seedDict (see the header comment). caseDir resolves
//  the geometry path; dx is the particle spacing.
FluidSeedResult seedFluid(const Dictionary& seedDict, const std::filesystem::path& caseDir,
                          const PhaseProperties& phases, const Vector2& gravity, double dx,
                          bool verbose = false);

} // namespace sph
