#include "WallLayerGenerator.H"

#include "Error.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace sph
{

const std::vector<std::string>& fluidSideNames()
{
    static const std::vector<std::string> n{"inside", "outside", "left", "right"};
    return n;
}

FluidSide fluidSideFromName(const std::string& name)
{
    if (name == "inside") return FluidSide::inside;
    if (name == "outside") return FluidSide::outside;
    if (name == "left") return FluidSide::left;
    if (name == "right") return FluidSide::right;
    throw FatalError("unknown fluidSide '" + name + "'; valid: inside outside left right");
}

namespace
{

//- A polyline prepared for offsetting: tangents and solid-side normals
struct Curve
{
    Polyline line;
    double solidSign = 1.0;            // +1: solid on the left of the direction
    std::vector<Vector2> t, ns;        // per segment: unit tangent, unit normal into the solid

    std::size_t nSeg() const { return line.nSegments(); }
    std::size_t nVert() const { return line.points.size(); }
    //- Turn angle at vertex v (0 for the ends of an open curve)
    double turn(std::size_t v) const
    {
        if (!line.closed && (v == 0 || v + 1 == nVert())) return 0.0;
        const std::size_t a = (v + nSeg() - 1) % nSeg(), b = v % nSeg();
        return std::atan2(cross(t[a], t[b]), dot(t[a], t[b]));
    }
};

struct Candidate
{
    Vector2 p;
    int layer;
};

//- Equidistant samples along a polyline (offset run), half a step from its ends
void sampleRun(const std::vector<Vector2>& pts, bool closedRun, double dx, int layer, std::vector<Candidate>& out)
{
    std::vector<double> s{0.0};
    const std::size_t nSeg = closedRun ? pts.size() : pts.size() - 1;
    for (std::size_t i = 0; i < nSeg; ++i) s.push_back(s.back() + norm(pts[(i + 1) % pts.size()] - pts[i]));
    const double L = s.back();
    if (!(L > 0.0)) return;
    const long n = std::max<long>(closedRun ? 3 : 1, std::lround(L / dx));
    const double step = L / double(n);
    std::size_t seg = 0;
    for (long j = 0; j < n; ++j)
    {
        const double sj = (double(j) + 0.5) * step;
        while (seg + 1 < nSeg && s[seg + 1] < sj) ++seg;
        const double segLen = s[seg + 1] - s[seg];
        const double f = segLen > 0.0 ? (sj - s[seg]) / segLen : 0.0;
        const Vector2& a = pts[seg];
        const Vector2& b = pts[(seg + 1) % pts.size()];
        out.push_back({a + f * (b - a), layer});
    }
}

//- The usable input curves, simplified, with their solid side
std::vector<Curve> prepareCurves(const std::vector<Polyline>& input, FluidSide side, double scale)
{
    std::vector<Curve> curves;
    for (const auto& in : input)
    {
        Curve c;
        c.line = simplified(in, 1e-9 * scale);
        if (c.line.points.size() < 2 || (c.line.closed && c.line.points.size() < 3)) continue;
        if (side == FluidSide::inside || side == FluidSide::outside)
        {
            if (!c.line.closed)
                throw FatalError("fluidSide inside/outside needs closed curves, but a curve from ("
                                 + std::to_string(in.points.front()[0]) + " " + std::to_string(in.points.front()[1])
                                 + ") to (" + std::to_string(in.points.back()[0]) + " "
                                 + std::to_string(in.points.back()[1]) + ") is open; use fluidSide left or right");
            const double a = c.line.signedArea();
            // counter-clockwise (a > 0): the polygon's inside is on the left
            const double insideSign = a > 0.0 ? 1.0 : -1.0;
            c.solidSign = side == FluidSide::outside ? insideSign : -insideSign;
        }
        else
        {
            c.solidSign = side == FluidSide::right ? 1.0 : -1.0;
        }
        for (std::size_t s = 0; s < c.nSeg(); ++s)
        {
            const Vector2 t = normalised(c.line.segmentEnd(s) - c.line.segmentStart(s));
            c.t.push_back(t);
            c.ns.push_back(c.solidSign * leftNormal(t));
        }
        curves.push_back(std::move(c));
    }
    return curves;
}

//- Smooth runs: lists of consecutive vertices between corners; closedRun:
//  the curve has no corner and is one closed run
std::vector<std::vector<std::size_t>> smoothRuns(const Curve& c, double cornerAngle, bool& closedRun)
{
    const std::size_t nV = c.nVert(), nS = c.nSeg();
    std::vector<bool> corner(nV, false);
    for (std::size_t v = 0; v < nV; ++v)
        corner[v] = (!c.line.closed && (v == 0 || v + 1 == nV)) || std::abs(c.turn(v)) > cornerAngle;

    std::vector<std::vector<std::size_t>> runs;
    closedRun = false;
    const auto firstCorner = std::find(corner.begin(), corner.end(), true);
    if (firstCorner == corner.end())
    {
        std::vector<std::size_t> all(nV);
        for (std::size_t v = 0; v < nV; ++v) all[v] = v;
        runs.push_back(all);
        closedRun = true;
    }
    else
    {
        const std::size_t v0 = std::size_t(firstCorner - corner.begin());
        std::vector<std::size_t> run{v0};
        for (std::size_t k = 1; k <= nS; ++k)
        {
            const std::size_t v = (v0 + k) % nV;
            run.push_back(v);
            if (corner[v])
            {
                runs.push_back(run);
                run = {v};
            }
        }
    }
    return runs;
}

//- Samples of the offset runs, layer by layer
void offsetRunCandidates(const Curve& c, const std::vector<std::vector<std::size_t>>& runs, bool closedRun, double dx,
                         int nLayers, std::vector<Candidate>& cand)
{
    const std::size_t nS = c.nSeg();
    for (int k = 0; k < nLayers; ++k)
    {
        const double d = (k + 0.5) * dx;
        for (const auto& run : runs)
        {
            std::vector<Vector2> off;
            const std::size_t m = run.size();
            for (std::size_t i = 0; i < m; ++i)
            {
                const std::size_t v = run[i];
                const std::size_t segIn = (v + nS - 1) % nS, segOut = v % nS;
                const bool atStart = !closedRun && i == 0;
                const bool atEnd = !closedRun && i + 1 == m;
                Vector2 n;
                if (atStart) n = c.ns[segOut];
                else if (atEnd) n = c.ns[segIn];
                else
                {
                    const Vector2 sum = c.ns[segIn] + c.ns[segOut];
                    n = (1.0 / (1.0 + dot(c.ns[segIn], c.ns[segOut]))) * sum;   // miter
                }
                off.push_back(c.line.points[v] + d * n);
            }
            sampleRun(off, closedRun, dx, k, cand);
        }
    }
}

//- Fill the gaps the offset runs open at corners convex from the solid side
void gapCornerCandidates(const Curve& c, double dx, int nLayers, double cornerAngle, std::vector<Candidate>& cand)
{
    const double rightAngleTol = 1e-6;
    const std::size_t nV = c.nVert(), nS = c.nSeg();
    for (std::size_t v = 0; v < nV; ++v)
    {
        if (!c.line.closed && (v == 0 || v + 1 == nV)) continue;
        const double th = c.turn(v);
        if (std::abs(th) <= cornerAngle || c.solidSign * th >= 0.0) continue;   // smooth or overlapping
        const Vector2& V = c.line.points[v];
        const Vector2& nIn = c.ns[(v + nS - 1) % nS];
        const Vector2& nOut = c.ns[v % nS];
        if (std::abs(std::abs(th) - 0.5 * std::numbers::pi) < rightAngleTol)
        {
            for (int i = 0; i < nLayers; ++i)
                for (int j = 0; j < nLayers; ++j)
                    cand.push_back({V + ((i + 0.5) * dx) * nIn + ((j + 0.5) * dx) * nOut, std::max(i, j)});
        }
        else
        {
            for (int k = 0; k < nLayers; ++k)
            {
                const double d = (k + 0.5) * dx;
                const long n = std::lround(d * std::abs(th) / dx);
                for (long j = 0; j < n; ++j)
                    cand.push_back({V + d * rotated(nIn, th * (double(j) + 0.5) / double(n)), k});
            }
        }
    }
}

//- Whether p lies on the solid side of the curve feature closest to it
bool onSolidSide(const std::vector<Curve>& curves, const Vector2& p, const SegmentIndex::Hit& h)
{
    const Curve& c = curves[h.line];
    const std::size_t nS = c.nSeg();
    if (h.tRaw > 0.0 && h.tRaw < 1.0) return c.solidSign * cross(c.t[h.segment], p - h.point) > 0.0;
    // closest feature is a vertex
    const bool atStart = h.tRaw <= 0.0;
    const std::size_t v = atStart ? h.segment : (h.segment + 1) % c.nVert();
    const bool hasPrev = c.line.closed || v > 0;
    const bool hasNext = c.line.closed || v + 1 < c.nVert();
    if (hasPrev && hasNext)
        return dot(p - c.line.points[v], c.ns[(v + nS - 1) % nS] + c.ns[v % nS]) > 0.0;
    return c.solidSign * cross(c.t[h.segment], p - h.point) > 0.0;
}

//- The candidates (sorted by layer) kept: far enough from the curves, on the
//  solid side, not closer than dx/2 to one kept before
std::vector<WallParticle> filterCandidates(const std::vector<Curve>& curves, const std::vector<Candidate>& cand,
                                           double dx, int nLayers)
{
    std::vector<Polyline> lines;
    for (const auto& c : curves) lines.push_back(c.line);
    const SegmentIndex index(lines, nLayers * dx);

    std::vector<WallParticle> out;
    const double mergeDist = 0.5 * dx;
    std::map<std::pair<long, long>, std::vector<std::size_t>> kept;
    for (const auto& cd : cand)
    {
        const SegmentIndex::Hit h = index.closest(cd.p);
        if (!h.found() || h.distance < (cd.layer + 0.5) * dx - 0.25 * dx) continue;
        if (!onSolidSide(curves, cd.p, h)) continue;
        const long ci = std::lround(std::floor(cd.p[0] / mergeDist));
        const long cj = std::lround(std::floor(cd.p[1] / mergeDist));
        bool close = false;
        for (long i = ci - 1; i <= ci + 1 && !close; ++i)
            for (long j = cj - 1; j <= cj + 1 && !close; ++j)
            {
                const auto it = kept.find({i, j});
                if (it == kept.end()) continue;
                for (const auto q : it->second)
                    if (norm(out[q].position - cd.p) < mergeDist) { close = true; break; }
            }
        if (close) continue;
        kept[{ci, cj}].push_back(out.size());
        out.push_back({cd.p, h.point, normalised(h.point - cd.p), cd.layer});
    }
    return out;
}

} // namespace


WallLayerGenerator::WallLayerGenerator(double dx, int nLayers, double cornerAngleDeg)
:
    dx_(dx),
    nLayers_(nLayers),
    cornerAngle_(cornerAngleDeg * std::numbers::pi / 180.0)
{
    if (!(dx > 0.0)) throw FatalError("WallLayerGenerator: particle spacing must be positive");
    if (nLayers < 1) throw FatalError("WallLayerGenerator: at least one layer is needed");
}


std::vector<WallParticle> WallLayerGenerator::generate(const std::vector<Polyline>& input, FluidSide side) const
{
    const double scale = std::max(boundingBox(input).diagonal(), dx_);

    // 1. prepare the curves
    const std::vector<Curve> curves = prepareCurves(input, side, scale);
    if (curves.empty()) return {};

    // 2. candidates: offset runs and gap corners, lower layers first
    std::vector<Candidate> cand;
    for (const auto& c : curves)
    {
        bool closedRun = false;
        const auto runs = smoothRuns(c, cornerAngle_, closedRun);
        offsetRunCandidates(c, runs, closedRun, dx_, nLayers_, cand);
        gapCornerCandidates(c, dx_, nLayers_, cornerAngle_, cand);
    }
    std::stable_sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.layer < b.layer; });

    // 3. filter and finish
    return filterCandidates(curves, cand, dx_, nLayers_);
}

} // namespace sph
