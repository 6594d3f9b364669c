/*---------------------------------------------------------------------------*\
  twoPhaseSph: Polyline

  A 2D polyline (open or closed) and the small computational-geometry helpers
  the pre-processing utilities need: length, signed area, bounding box,
  closest point, removal of collinear vertices, and SegmentIndex, a uniform
  grid over the segments of a set of polylines for fast closest-point
  queries (wall foot points, overlap checks).

  A closed polyline stores each vertex once (the segment back from the last
  to the first vertex is implied).
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

namespace sph
{

using Vector2 = std::array<double, 2>;   // same alias as core's Dictionary.H

inline Vector2 operator+(const Vector2& a, const Vector2& b) { return {a[0] + b[0], a[1] + b[1]}; }
inline Vector2 operator-(const Vector2& a, const Vector2& b) { return {a[0] - b[0], a[1] - b[1]}; }
inline Vector2 operator*(double s, const Vector2& a) { return {s * a[0], s * a[1]}; }
inline double dot(const Vector2& a, const Vector2& b) { return a[0] * b[0] + a[1] * b[1]; }
inline double cross(const Vector2& a, const Vector2& b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(const Vector2& a);
//- Unit vector along a (a must not be zero)
Vector2 normalised(const Vector2& a);
//- a rotated by +90 degrees (to the left)
inline Vector2 leftNormal(const Vector2& a) { return {-a[1], a[0]}; }
//- a rotated by angle [rad], counter-clockwise
Vector2 rotated(const Vector2& a, double angle);

struct BoundingBox
{
    Vector2 min{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vector2 max{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};

    void add(const Vector2& p);
    bool empty() const { return min[0] > max[0]; }
    double diagonal() const;
};

struct Polyline
{
    std::vector<Vector2> points;
    bool closed = false;

    std::size_t nSegments() const
    {
        if (points.size() < 2) return 0;
        return closed ? points.size() : points.size() - 1;
    }
    const Vector2& segmentStart(std::size_t s) const { return points[s]; }
    const Vector2& segmentEnd(std::size_t s) const { return points[(s + 1) % points.size()]; }

    double length() const;
    //- Shoelace area (> 0 counter-clockwise); an open polyline is closed
    //  implicitly
    double signedArea() const;
    BoundingBox bounds() const;
};

BoundingBox boundingBox(const std::vector<Polyline>& lines);

//- Closest point on segment ab to p; t in [0,1] is the parameter of the
//  point, tRaw the unclamped projection parameter
struct SegmentProjection
{
    Vector2 point;
    double distance;
    double t;
    double tRaw;
};
SegmentProjection projectOnSegment(const Vector2& p, const Vector2& a, const Vector2& b);

//- Remove consecutive duplicate vertices (closer than tol) and vertices where
//  the polyline goes straight on (|sin(turn angle)| < sinTol, turn angle
//  below 90 degrees). End points of open polylines are kept.
Polyline simplified(const Polyline& line, double tol, double sinTol = 1e-8);

//- Where a closed polyline crosses itself (two segments that are not
//  neighbours along it cross inside both: a bow-tie outline), the first such
//  point; nothing for a simple loop, nor where it only touches itself at a
//  vertex (a hole's corner on the outline, chained into one loop). O(n^2) over the segments, with a bounding-box
//  test first (fine for the few thousand segments of a meshed outline).
std::optional<Vector2> selfCrossing(const Polyline& loop);

//- Uniform grid over the segments of a set of polylines
class SegmentIndex
{
public:
    struct Hit
    {
        Vector2 point;                                      //!< closest point
        double distance = std::numeric_limits<double>::max();
        std::size_t line = 0;                               //!< polyline index
        std::size_t segment = 0;                            //!< segment in that polyline
        double tRaw = 0.0;                                  //!< unclamped projection parameter
        bool found() const { return distance < std::numeric_limits<double>::max(); }
    };

    //- cellSize: grid spacing, of the order of the typical query radius
    SegmentIndex(const std::vector<Polyline>& lines, double cellSize);

    //- Closest point among segments within radius of p (Hit::found() false
    //  if none is that close)
    Hit closestWithin(const Vector2& p, double radius) const;
    //- Closest point overall (grid first, brute force if nothing is near)
    Hit closest(const Vector2& p) const;

    const std::vector<Polyline>& lines() const { return lines_; }

private:
    std::vector<Polyline> lines_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> segs_;   // (line, segment)
    double cell_;
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid_;

    std::int64_t key(std::int64_t i, std::int64_t j) const { return (i << 32) ^ (j & 0xffffffff); }
    std::int64_t cellOf(double v) const;
    void test(const Vector2& p, std::uint32_t s, Hit& best) const;
};

} // namespace sph
