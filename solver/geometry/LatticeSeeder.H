/*---------------------------------------------------------------------------*\
  twoPhaseSph: LatticeSeeder

  Fills a PolygonRegion with points of a square lattice of spacing dx. The
  lattice nodes are at (x0 + (i+1/2) dx, y0 + (j+1/2) dx), with (x0, y0) the
  min corner of the region's bounding box, or a given lattice origin: a
  W x H rectangle gets exactly round(W/dx) * round(H/dx) points, each dx/2
  from the walls, so that the wall layers of WallLayerGenerator continue the
  same lattice. A node is kept when it is inside the region (even-odd rule;
  scan line per lattice row). Points are ordered row by row, bottom to top,
  left to right.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PolygonRegion.H"

#include <optional>
#include <vector>

namespace sph
{

std::vector<Vector2> seedLattice(const PolygonRegion& region, double dx,
                                 const std::optional<Vector2>& origin = std::nullopt);

} // namespace sph
