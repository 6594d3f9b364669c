/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallLayerGenerator

  Layers of wall (or body) particles on the solid side of a set of
  polylines, continuing the fluid's square lattice of spacing dx:

  - layer k = 0 .. nLayers-1 lies at distance (k + 1/2) dx from the curve
    (layer 0 next to the fluid);
  - along each smooth run of the curve (between corners sharper than
    cornerAngle, default 20 degrees) the offset curve at that distance is
    sampled at equal arc-length steps close to dx, the first and last sample
    half a step from the run's ends, so that a straight wall of length
    n dx gets exactly n particles per layer, level with the fluid lattice;
  - at a corner where the offset runs open a gap (a convex corner seen from
    the solid side, e.g. the corners of a tank seen from outside): a
    right-angle corner gets the full nLayers x nLayers block of lattice
    points (layer = the larger of the two lattice indices), any other angle
    gets arc points at radius (k + 1/2) dx about the corner, spaced about dx;
  - candidates closer to the curves than (k + 1/2) dx - dx/4 (overlaps at
    concave corners), on the fluid side of the curves, or closer than dx/2
    to an accepted particle (lower layers first) are dropped.

  Each particle gets its foot point (the closest point on the curves) and
  the unit normal (foot - particle)/|foot - particle|, which points out of
  the solid into the fluid (radially from a corner for corner particles).

  Which side is solid: FluidSide inside|outside for closed curves (fluid
  inside a tank: layers outside the polygon; fluid around a body: layers
  inside), left|right for any curve, relative to its direction.

  A rectangular tank W x H (closed, fluid inside, W = nW dx, H = nH dx)
  gets exactly nLayers (2 nW + 2 nH) + 4 nLayers^2 particles: the fluid
  lattice continued through the walls.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Polyline.H"

#include <string>
#include <vector>

namespace sph
{

enum class FluidSide { inside, outside, left, right };

//- "inside", "outside", "left", "right"
const std::vector<std::string>& fluidSideNames();
FluidSide fluidSideFromName(const std::string& name);

struct WallParticle
{
    Vector2 position;
    Vector2 foot;     //!< closest point on the curves
    Vector2 normal;   //!< unit, out of the solid into the fluid
    int layer = 0;    //!< 0 next to the fluid
};

class WallLayerGenerator
{
public:
    WallLayerGenerator(double dx, int nLayers, double cornerAngleDeg = 20.0);

    //- Particles for the curves (all curves of one patch together, so that
    //  overlaps where they meet are removed). FatalError if side is inside
    //  or outside and a curve is not closed.
    std::vector<WallParticle> generate(const std::vector<Polyline>& curves, FluidSide side) const;

    double dx() const { return dx_; }
    int nLayers() const { return nLayers_; }

private:
    double dx_;
    int nLayers_;
    double cornerAngle_;   // [rad]
};

} // namespace sph
