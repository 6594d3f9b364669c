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

  Walls where they bound the fluid: a closed curve with fluidSide inside
  (a tank) or outside (an obstacle) also says where the solid is (outside
  the tank, inside the obstacle). A candidate particle whose face looks
  into another patch's solid (the bottom face of a box standing on the
  floor, the floor under that box) is buried: it takes the nearest point of
  the curves that do face the fluid as its foot point (normal and layer from
  it; the corner particles of the box's foot) or, farther than `layers` dx
  from them, is dropped. Before 2026-12-24 the box's bottom face got normals
  pointing into the floor and pushed fluid under it (issue 15). Open curves
  (fluidSide left/right) bound no solid region.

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
#include "PolygonRegion.H"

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

//- The solid of the closed patches: outside every tank (fluidSide inside;
//  with several tanks, or a tank inside a tank, the fluid is inside any of
//  them) and inside any obstacle (fluidSide outside)
class SolidRegions
{
public:
    void add(std::vector<Polyline> loops, bool solidInside);
    bool empty() const { return tanks_.empty() && obstacles_.empty(); }
    //- p lies in the solid
    bool contains(const Vector2& p) const;

private:
    std::vector<PolygonRegion> tanks_, obstacles_;
};

struct BoundaryResult
{
    ParticleSet walls;                        //!< kind wall/body, ids 0..N-1
    std::vector<std::string> groupNames;      //!< patch names
    std::vector<BoundaryPatchSummary> patches;
    std::size_t nCrossPatchClose = 0;         //!< particles closer than dx/2 to another patch's
    SolidRegions solid;                       //!< where no fluid may be (closed patches)
    std::size_t nBuriedMoved = 0;             //!< buried candidates given a new foot point
    std::size_t nBuriedDropped = 0;           //!< buried candidates dropped

    void print(std::ostream& os) const;
};

//- Build the patches of boundaryDict (see the header comment); h is the
//  smoothing length (default layers ceil(2h/dx))
BoundaryResult makeBoundary(const Dictionary& boundaryDict, const std::filesystem::path& caseDir,
                            const PhaseProperties& phases, double dx, double h, bool verbose = false);

} // namespace sph
