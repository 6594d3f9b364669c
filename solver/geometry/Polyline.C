#include "Polyline.H"

#include <algorithm>
#include <cmath>

namespace sph
{

double norm(const Vector2& a)
{
    return std::hypot(a[0], a[1]);
}

Vector2 normalised(const Vector2& a)
{
    const double l = norm(a);
    return {a[0] / l, a[1] / l};
}

Vector2 rotated(const Vector2& a, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * a[0] - s * a[1], s * a[0] + c * a[1]};
}

void BoundingBox::add(const Vector2& p)
{
    min[0] = std::min(min[0], p[0]);
    min[1] = std::min(min[1], p[1]);
    max[0] = std::max(max[0], p[0]);
    max[1] = std::max(max[1], p[1]);
}

double BoundingBox::diagonal() const
{
    return empty() ? 0.0 : norm(max - min);
}

double Polyline::length() const
{
    double l = 0.0;
    for (std::size_t s = 0; s < nSegments(); ++s) l += norm(segmentEnd(s) - segmentStart(s));
    return l;
}

double Polyline::signedArea() const
{
    double a = 0.0;
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) a += cross(points[i], points[(i + 1) % n]);
    return 0.5 * a;
}

BoundingBox Polyline::bounds() const
{
    BoundingBox b;
    for (const auto& p : points) b.add(p);
    return b;
}

BoundingBox boundingBox(const std::vector<Polyline>& lines)
{
    BoundingBox b;
    for (const auto& l : lines)
        for (const auto& p : l.points) b.add(p);
    return b;
}

SegmentProjection projectOnSegment(const Vector2& p, const Vector2& a, const Vector2& b)
{
    const Vector2 ab = b - a;
    const double l2 = dot(ab, ab);
    const double tRaw = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
    const double t = std::clamp(tRaw, 0.0, 1.0);
    const Vector2 q = a + t * ab;
    return {q, norm(p - q), t, tRaw};
}

Polyline simplified(const Polyline& line, double tol, double sinTol)
{
    // 1. drop consecutive duplicates
    Polyline d;
    d.closed = line.closed;
    for (const auto& p : line.points)
        if (d.points.empty() || norm(p - d.points.back()) > tol) d.points.push_back(p);
    if (d.closed && d.points.size() > 1 && norm(d.points.front() - d.points.back()) <= tol)
        d.points.pop_back();
    const std::size_t n = d.points.size();
    if (n < 3) return d;

    // 2. drop vertices where the line goes straight on
    auto straight = [sinTol](const Vector2& a, const Vector2& b, const Vector2& c) {
        const Vector2 u = b - a, v = c - b;
        const double lu = norm(u), lv = norm(v);
        return dot(u, v) > 0.0 && std::abs(cross(u, v)) <= sinTol * lu * lv;
    };
    Polyline out;
    out.closed = d.closed;
    if (!d.closed)
    {
        out.points.push_back(d.points[0]);
        for (std::size_t i = 1; i + 1 < n; ++i)
            if (!straight(out.points.back(), d.points[i], d.points[i + 1])) out.points.push_back(d.points[i]);
        out.points.push_back(d.points[n - 1]);
        return out;
    }
    // closed: start at a vertex that is a real corner (if there is one)
    std::size_t start = 0;
    bool anyCorner = false;
    for (std::size_t i = 0; i < n; ++i)
        if (!straight(d.points[(i + n - 1) % n], d.points[i], d.points[(i + 1) % n]))
        {
            start = i;
            anyCorner = true;
            break;
        }
    if (!anyCorner) return d;   // degenerate (all collinear): keep as is
    out.points.push_back(d.points[start]);
    for (std::size_t k = 1; k < n; ++k)
    {
        const std::size_t i = (start + k) % n, next = (start + k + 1) % n;
        if (!straight(out.points.back(), d.points[i], d.points[next])) out.points.push_back(d.points[i]);
    }
    return out;
}

// * * * * * * * * * * * * * * * * SegmentIndex * * * * * * * * * * * * * * * //

SegmentIndex::SegmentIndex(const std::vector<Polyline>& lines, double cellSize)
:
    lines_(lines),
    cell_(cellSize)
{
    for (std::size_t l = 0; l < lines_.size(); ++l)
        for (std::size_t s = 0; s < lines_[l].nSegments(); ++s)
        {
            const auto id = static_cast<std::uint32_t>(segs_.size());
            segs_.emplace_back(static_cast<std::uint32_t>(l), static_cast<std::uint32_t>(s));
            const Vector2& a = lines_[l].segmentStart(s);
            const Vector2& b = lines_[l].segmentEnd(s);
            const std::int64_t i0 = cellOf(std::min(a[0], b[0])), i1 = cellOf(std::max(a[0], b[0]));
            const std::int64_t j0 = cellOf(std::min(a[1], b[1])), j1 = cellOf(std::max(a[1], b[1]));
            const Vector2 dir = b - a;
            const double len = norm(dir);
            for (std::int64_t i = i0; i <= i1; ++i)
                for (std::int64_t j = j0; j <= j1; ++j)
                {
                    // skip cells of a long diagonal segment's box that it misses
                    if (len > 0.0)
                    {
                        const Vector2 c{(i + 0.5) * cell_, (j + 0.5) * cell_};
                        const double off = std::abs(cross(dir, c - a)) / len;
                        if (off > 0.7072 * cell_) continue;
                    }
                    grid_[key(i, j)].push_back(id);
                }
        }
}

std::int64_t SegmentIndex::cellOf(double v) const
{
    return static_cast<std::int64_t>(std::floor(v / cell_));
}

void SegmentIndex::test(const Vector2& p, std::uint32_t s, Hit& best) const
{
    const auto [l, k] = segs_[s];
    const auto pr = projectOnSegment(p, lines_[l].segmentStart(k), lines_[l].segmentEnd(k));
    if (pr.distance < best.distance)
    {
        best.point = pr.point;
        best.distance = pr.distance;
        best.line = l;
        best.segment = k;
        best.tRaw = pr.tRaw;
    }
}

SegmentIndex::Hit SegmentIndex::closestWithin(const Vector2& p, double radius) const
{
    Hit best;
    const std::int64_t i0 = cellOf(p[0] - radius), i1 = cellOf(p[0] + radius);
    const std::int64_t j0 = cellOf(p[1] - radius), j1 = cellOf(p[1] + radius);
    for (std::int64_t i = i0; i <= i1; ++i)
        for (std::int64_t j = j0; j <= j1; ++j)
        {
            const auto it = grid_.find(key(i, j));
            if (it == grid_.end()) continue;
            for (const auto s : it->second) test(p, s, best);
        }
    if (best.distance > radius) return Hit{};
    return best;
}

SegmentIndex::Hit SegmentIndex::closest(const Vector2& p) const
{
    Hit h = closestWithin(p, 2.0 * cell_);
    if (h.found()) return h;
    Hit best;
    for (std::uint32_t s = 0; s < segs_.size(); ++s) test(p, s, best);
    return best;
}

std::optional<Vector2> selfCrossing(const Polyline& line)
{
    // without repeated and straight-on vertices (a zero-length segment would make its
    // two neighbours meet)
    const double tol = 1e-12 * std::max(1.0, line.bounds().diagonal());
    const Polyline loop = simplified(line, tol);
    const std::size_t n = loop.nSegments();
    if (n < 4) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vector2 a = loop.segmentStart(i), b = loop.segmentEnd(i);
        const double ax0 = std::min(a[0], b[0]) - tol, ax1 = std::max(a[0], b[0]) + tol;
        const double ay0 = std::min(a[1], b[1]) - tol, ay1 = std::max(a[1], b[1]) + tol;
        for (std::size_t j = i + 2; j < n; ++j)
        {
            if (loop.closed && i == 0 && j == n - 1) continue;   // neighbours across the closing vertex
            const Vector2 c = loop.segmentStart(j), e = loop.segmentEnd(j);
            if (std::max(c[0], e[0]) < ax0 || std::min(c[0], e[0]) > ax1 || std::max(c[1], e[1]) < ay0
                || std::min(c[1], e[1]) > ay1)
                continue;
            const Vector2 r = b - a, q = e - c;
            const double den = cross(r, q);
            if (std::abs(den) <= tol * (norm(r) + norm(q))) continue;   // parallel
            // a proper crossing, inside both segments: loops that only touch at a vertex
            // (a hole's corner on the outline, chained into one loop) are regions still
            const Vector2 ac = c - a;
            const double t = cross(ac, q) / den, u = cross(ac, r) / den;
            const double eps = 1e-9;
            if (t > eps && t < 1 - eps && u > eps && u < 1 - eps) return a + t * r;
        }
    }
    return std::nullopt;
}

} // namespace sph
