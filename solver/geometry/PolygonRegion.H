/*---------------------------------------------------------------------------*\
  twoPhaseSph: PolygonRegion

  A planar region bounded by closed loops with the even-odd rule: a point is
  inside when a ray from it crosses the loops an odd number of times, so a
  loop inside another one is a hole (the way gmsh plane surfaces with holes
  come out of GmshGeometry). Segments are bucketed by y so that the
  point-in-region test and the horizontal scan lines used by the lattice
  seeding only look at the segments that can cross.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Polyline.H"

#include <vector>

namespace sph
{

class PolygonRegion
{
public:
    //- From closed loops (the closed flag is not required: every loop is
    //  closed implicitly)
    explicit PolygonRegion(std::vector<Polyline> loops);

    const std::vector<Polyline>& loops() const { return loops_; }
    const BoundingBox& bounds() const { return box_; }

    //- Area of the region (even-odd: holes subtracted)
    double area() const;

    //- Even-odd point-in-region test
    bool contains(const Vector2& p) const;

    //- Sorted x of the crossings of the horizontal line at height y (a
    //  vertex exactly at y counts once: half-open rule)
    std::vector<double> crossings(double y) const;

    //- Sorted y of the crossings of the vertical line at x (half-open rule
    //  in x); consecutive pairs are the inside intervals (even-odd)
    std::vector<double> verticalCrossings(double x) const;

private:
    std::vector<Polyline> loops_;
    BoundingBox box_;
    struct Seg { Vector2 a, b; };
    std::vector<Seg> segs_;
    std::vector<std::vector<std::uint32_t>> buckets_;
    double y0_ = 0.0, bucketH_ = 1.0;

    std::size_t bucketOf(double y) const;
};

} // namespace sph
