#include "PolygonRegion.H"

#include <algorithm>
#include <cmath>

namespace sph
{

PolygonRegion::PolygonRegion(std::vector<Polyline> loops)
:
    loops_(std::move(loops))
{
    for (auto& l : loops_)
    {
        l.closed = true;
        for (std::size_t s = 0; s < l.nSegments(); ++s)
        {
            segs_.push_back({l.segmentStart(s), l.segmentEnd(s)});
            box_.add(l.segmentStart(s));
        }
    }
    if (segs_.empty()) return;
    const std::size_t nb = std::clamp<std::size_t>(segs_.size() / 2, 1, 8192);
    y0_ = box_.min[1];
    bucketH_ = std::max((box_.max[1] - box_.min[1]) / double(nb), 1e-300);
    buckets_.resize(nb);
    for (std::uint32_t s = 0; s < segs_.size(); ++s)
    {
        const double lo = std::min(segs_[s].a[1], segs_[s].b[1]);
        const double hi = std::max(segs_[s].a[1], segs_[s].b[1]);
        for (std::size_t k = bucketOf(lo); k <= bucketOf(hi); ++k) buckets_[k].push_back(s);
    }
}

std::size_t PolygonRegion::bucketOf(double y) const
{
    const double k = std::floor((y - y0_) / bucketH_);
    if (k <= 0.0) return 0;
    return std::min(static_cast<std::size_t>(k), buckets_.size() - 1);
}

std::vector<double> PolygonRegion::crossings(double y) const
{
    std::vector<double> xs;
    if (segs_.empty() || y < box_.min[1] || y > box_.max[1]) return xs;
    for (const auto s : buckets_[bucketOf(y)])
    {
        const Vector2& a = segs_[s].a;
        const Vector2& b = segs_[s].b;
        if ((a[1] <= y) != (b[1] <= y))
            xs.push_back(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
    }
    std::sort(xs.begin(), xs.end());
    return xs;
}

std::vector<double> PolygonRegion::verticalCrossings(double x) const
{
    std::vector<double> ys;
    if (segs_.empty() || x < box_.min[0] || x > box_.max[0]) return ys;
    for (const auto& s : segs_)
        if ((s.a[0] <= x) != (s.b[0] <= x))
            ys.push_back(s.a[1] == s.b[1] ? s.a[1] : s.a[1] + (x - s.a[0]) * (s.b[1] - s.a[1]) / (s.b[0] - s.a[0]));
    std::sort(ys.begin(), ys.end());
    return ys;
}

bool PolygonRegion::contains(const Vector2& p) const
{
    if (segs_.empty() || p[0] < box_.min[0] || p[0] > box_.max[0] || p[1] < box_.min[1] || p[1] > box_.max[1])
        return false;
    bool in = false;
    for (const auto s : buckets_[bucketOf(p[1])])
    {
        const Vector2& a = segs_[s].a;
        const Vector2& b = segs_[s].b;
        if ((a[1] <= p[1]) != (b[1] <= p[1]))
        {
            const double x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if (x > p[0]) in = !in;
        }
    }
    return in;
}

double PolygonRegion::area() const
{
    // each loop counts with the sign (-1)^(number of other loops around it)
    double a = 0.0;
    for (std::size_t i = 0; i < loops_.size(); ++i)
    {
        if (loops_[i].points.empty()) continue;
        const Vector2& probe = loops_[i].points.front();
        int depth = 0;
        for (std::size_t j = 0; j < loops_.size(); ++j)
            if (j != i && PolygonRegion({loops_[j]}).contains(probe)) ++depth;
        a += (depth % 2 ? -1.0 : 1.0) * std::abs(loops_[i].signedArea());
    }
    return a;
}

} // namespace sph
