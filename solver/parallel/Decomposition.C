#include "Decomposition.H"

#include "DidYouMean.H"
#include "Error.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace sph
{

namespace
{

constexpr double inf = std::numeric_limits<double>::infinity();

//- Cut the points idx along coordinate c into pieces holding share[k] of
//  them (shares sum to 1): returns the cuts (one fewer than the pieces) and
//  leaves idx sorted by c with each piece contiguous, at the returned
//  offsets. A cut lies midway between two distinct coordinates; `fail`
//  reports a piece that cannot get a point.
struct Cut
{
    std::vector<double> at;             //!< the cut coordinates, ascending
    std::vector<std::size_t> offset;    //!< piece k is idx[offset[k], offset[k+1])
};

template<class Fail>
Cut cutAlong(const std::vector<double>& c, std::vector<std::size_t>& idx, const std::vector<double>& share,
             const Fail& fail)
{
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return c[a] < c[b]; });
    const std::size_t n = idx.size();
    Cut cut;
    cut.offset.push_back(0);
    double cum = 0.0;
    for (std::size_t k = 0; k + 1 < share.size(); ++k)
    {
        cum += share[k];
        const auto target = static_cast<std::ptrdiff_t>(std::llround(cum * static_cast<double>(n)));
        const std::size_t lo = cut.offset.back() + 1;   // at least one point in piece k
        // the distinct-coordinate boundary t (c[idx[t-1]] < c[idx[t]]) nearest the target
        std::ptrdiff_t best = -1;
        for (std::ptrdiff_t dist = 0; best < 0 && dist <= static_cast<std::ptrdiff_t>(n); ++dist)
            for (const std::ptrdiff_t t : {target - dist, target + dist})
                if (t >= static_cast<std::ptrdiff_t>(lo) && t < static_cast<std::ptrdiff_t>(n)
                    && c[idx[t - 1]] < c[idx[t]])
                {
                    best = t;
                    break;
                }
        if (best < 0) { fail(k + 2, share.size()); return Cut{}; }   // fail may return (rcb tries the other side)
        const auto t = static_cast<std::size_t>(best);
        cut.at.push_back(0.5 * (c[idx[t - 1]] + c[idx[t]]));
        cut.offset.push_back(t);
    }
    if (cut.offset.back() >= n) { fail(share.size(), share.size()); return Cut{}; }
    cut.offset.push_back(n);
    return cut;
}

std::vector<double> equalShares(std::size_t k) { return std::vector<double>(k, 1.0 / static_cast<double>(k)); }

//- n (nx ny [1]) of a Coeffs dictionary: whole numbers >= 1 whose product is nProc
std::array<std::size_t, 2> readN(const Dictionary& coeffs, std::size_t nProc)
{
    const auto n = coeffs.get<std::vector<double>>("n");
    if (n.size() != 2 && n.size() != 3)
        coeffs.fatal("n", "expected (nx ny) or OpenFOAM's (nx ny 1), got " + std::to_string(n.size()) + " numbers");
    for (const double v : n)
        if (!(v >= 1.0) || v != std::floor(v) || v > 1e6)
            coeffs.fatal("n", "every component must be a whole number of at least 1");
    if (n.size() == 3 && n[2] != 1.0) coeffs.fatal("n", "the z component must be 1 (the cases are 2D)");
    const std::array<std::size_t, 2> r{static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[1])};
    if (r[0] * r[1] != nProc)
        coeffs.fatal("n", "(" + std::to_string(r[0]) + " " + std::to_string(r[1]) + ") makes "
                              + std::to_string(r[0] * r[1]) + " subdomains, numberOfSubdomains is " + std::to_string(nProc));
    return r;
}

struct Points
{
    const std::vector<double>& x;
    const std::vector<double>& y;
    const std::vector<double>& operator[](int dir) const { return dir == 0 ? x : y; }
};

void bisect(const Points& pts, std::vector<std::size_t> idx, std::size_t nProc, Subdomain box, std::size_t first,
            std::vector<Subdomain>& boxes, const Dictionary& d)
{
    if (nProc == 1) { boxes[first] = box; return; }
    double lo[2] = {inf, inf}, hi[2] = {-inf, -inf};
    for (const std::size_t i : idx)
        for (int dir = 0; dir < 2; ++dir)
        {
            lo[dir] = std::min(lo[dir], pts[dir][i]);
            hi[dir] = std::max(hi[dir], pts[dir][i]);
        }
    const std::size_t n1 = nProc / 2;
    const double s1 = static_cast<double>(n1) / static_cast<double>(nProc);
    // the longer side first; the other if the longer one's coordinates are all equal
    for (const int dir : (hi[0] - lo[0] >= hi[1] - lo[1]) ? std::array<int, 2>{0, 1} : std::array<int, 2>{1, 0})
    {
        bool ok = true;
        std::vector<std::size_t> sorted = idx;
        const Cut cut = cutAlong(pts[dir], sorted, {s1, 1.0 - s1}, [&](std::size_t, std::size_t) { ok = false; });
        if (!ok) continue;
        Subdomain a = box, b = box;
        (dir == 0 ? a.x1 : a.y1) = cut.at[0];
        (dir == 0 ? b.x0 : b.y0) = cut.at[0];
        bisect(pts, {sorted.begin(), sorted.begin() + cut.offset[1]}, n1, a, first, boxes, d);
        bisect(pts, {sorted.begin() + cut.offset[1], sorted.end()}, nProc - n1, b, first + n1, boxes, d);
        return;
    }
    d.fatal("method", "rcb cannot cut " + std::to_string(idx.size()) + " fluid particles into "
                          + std::to_string(nProc) + " subdomains (too few distinct positions): use fewer subdomains");
}

//- The boxes of simple and hierarchical: processor i + nx j; `where` names a
//  missing n (the Coeffs dictionary, or the top level when there is none)
std::vector<Subdomain> gridBoxes(const std::string& method, const Dictionary& coeffs, const Dictionary& where,
                                 std::size_t nProc, const Points& pts)
{
    const std::vector<double>& x = pts.x;
    const std::vector<double>& y = pts.y;
    std::vector<std::size_t> idx(x.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::vector<Subdomain> boxes(nProc, Subdomain{-inf, -inf, inf, inf});
    if (method == "simple") coeffs.checkKeys({"n", "delta"});
    else coeffs.checkKeys({"n", "delta", "order"});
    if (!coeffs.found("n"))
        where.fatal(&where == &coeffs ? "n" : "method", "method " + method + " needs n (nx ny) in " + method + "Coeffs");
    const auto n = readN(coeffs, nProc);
    const auto tooFew = [&](std::size_t dirName, const std::string& piece) {
        return [&, dirName, piece](std::size_t, std::size_t) {
            coeffs.fatal("n", std::string("cannot cut ") + piece + " into " + std::to_string(n[dirName]) + " in "
                                  + (dirName == 0 ? "x" : "y")
                                  + ": too few distinct fluid particle positions (fewer subdomains in that direction)");
        };
    };
    // the box edges of processor i + nx j from the cuts in x (edges of i) and in y (of j)
    const auto edges = [](const std::vector<double>& cuts, std::size_t k) {
        return std::pair{k == 0 ? -inf : cuts[k - 1], k == cuts.size() ? inf : cuts[k]};
    };

    if (method == "simple")
    {
        std::vector<std::size_t> sx = idx, sy = idx;
        const Cut cx = cutAlong(x, sx, equalShares(n[0]), tooFew(0, "the fluid"));
        const Cut cy = cutAlong(y, sy, equalShares(n[1]), tooFew(1, "the fluid"));
        for (std::size_t j = 0; j < n[1]; ++j)
            for (std::size_t i = 0; i < n[0]; ++i)
            {
                const auto [x0, x1] = edges(cx.at, i);
                const auto [y0, y1] = edges(cy.at, j);
                boxes[i + n[0] * j] = {x0, y0, x1, y1};
            }
    }
    else
    {
        const std::string order = coeffs.getOrDefault("order", "xy");
        if (order != "xy" && order != "yx" && order != "xyz" && order != "yxz")
            coeffs.fatal("order", "'" + order + "': xy (x slabs first, each cut in y) or yx");
        const int first = order[0] == 'x' ? 0 : 1, second = 1 - first;
        const Cut slabs = cutAlong(pts[first], idx, equalShares(n[first]), tooFew(first, "the fluid"));
        for (std::size_t s = 0; s < n[first]; ++s)
        {
            std::vector<std::size_t> part(idx.begin() + slabs.offset[s], idx.begin() + slabs.offset[s + 1]);
            const Cut c = cutAlong(pts[second], part, equalShares(n[second]),
                                   tooFew(second, "slab " + std::to_string(s)));
            for (std::size_t k = 0; k < n[second]; ++k)
            {
                const auto [a0, a1] = edges(slabs.at, s);
                const auto [b0, b1] = edges(c.at, k);
                const std::size_t i = first == 0 ? s : k, j = first == 0 ? k : s;
                boxes[i + n[0] * j] = first == 0 ? Subdomain{a0, b0, a1, b1} : Subdomain{b0, a0, b1, a1};
            }
        }
    }
    return boxes;
}

} // namespace

const std::vector<std::string>& decompositionMethods()
{
    static const std::vector<std::string> m{"simple", "hierarchical", "rcb"};
    return m;
}

Decomposition Decomposition::fromDict(const Dictionary& d, const std::vector<double>& x, const std::vector<double>& y)
{
    // the Coeffs of OpenFOAM's other methods may stand in a template dictionary
    d.checkKeys({"numberOfSubdomains", "method", "coeffs", "simpleCoeffs", "hierarchicalCoeffs", "rcbCoeffs",
                 "manualCoeffs", "scotchCoeffs", "metisCoeffs", "kahipCoeffs", "multiLevelCoeffs",
                 "structuredCoeffs", "distributed", "roots", "rebalanceInterval", "maxImbalance"});
    if (d.found("distributed") && d.get<bool>("distributed"))
        d.fatal("distributed", "distributed roots are not supported: every processor directory is in the case");
    const std::size_t nProc = static_cast<std::size_t>(d.getInRange<int>("numberOfSubdomains", 1, 1 << 20));
    const std::string methodWord = d.get<std::string>("method");
    if (methodWord == "scotch" || methodWord == "metis" || methodWord == "kahip" || methodWord == "ptscotch")
        d.fatal("method", methodWord + " partitions a mesh's cell graph; particles move, so subdomains are boxes: "
                              "use rcb (balanced for any count), hierarchical or simple");
    const std::string method = d.getChoice("method", decompositionMethods());
    if (x.size() != y.size()) throw FatalError("Decomposition: x and y differ in length");
    if (x.size() < nProc)
        d.fatal("numberOfSubdomains", std::to_string(nProc) + " subdomains for " + std::to_string(x.size())
                                          + " fluid particles: at least one fluid particle each");

    const Dictionary empty;
    const Dictionary* own = d.findDict(method + "Coeffs");
    const Dictionary* generic = d.findDict("coeffs");
    if (own && generic) d.fatal("coeffs", "give either coeffs or " + method + "Coeffs, not both");
    const Dictionary& coeffs = own ? *own : generic ? *generic : empty;

    const Points pts{x, y};
    if (method == "rcb")
    {
        coeffs.checkKeys({});
        std::vector<std::size_t> idx(x.size());
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        std::vector<Subdomain> boxes(nProc, Subdomain{-inf, -inf, inf, inf});
        bisect(pts, idx, nProc, Subdomain{-inf, -inf, inf, inf}, 0, boxes, d);
        return Decomposition(std::move(boxes));
    }

    return Decomposition(gridBoxes(method, coeffs, own || generic ? coeffs : d, nProc, pts));
}

Decomposition Decomposition::fromFlat(const std::vector<double>& flat, const std::string& where)
{
    if (flat.empty() || flat.size() % 4 != 0)
        throw FatalError(where + ": " + std::to_string(flat.size())
                         + " subdomain values (4 per processor: xmin ymin xmax ymax)");
    std::vector<Subdomain> boxes;
    for (std::size_t i = 0; i < flat.size(); i += 4) boxes.push_back({flat[i], flat[i + 1], flat[i + 2], flat[i + 3]});
    Decomposition dec(std::move(boxes));
    const std::string why = dec.tilingProblem();
    if (!why.empty()) throw FatalError(where + ": the subdomains do not tile the plane: " + why);
    return dec;
}

std::vector<double> Decomposition::flat() const
{
    std::vector<double> f;
    for (const auto& b : boxes_) f.insert(f.end(), {b.x0, b.y0, b.x1, b.y1});
    return f;
}

int Decomposition::owner(double x, double y) const
{
    for (std::size_t i = 0; i < boxes_.size(); ++i)
        if (boxes_[i].contains(x, y)) return static_cast<int>(i);
    return -1;
}

std::string Decomposition::tilingProblem() const
{
    // every cell of the arrangement of the boxes' edges must lie in exactly one box
    std::set<double> xs, ys;
    for (std::size_t i = 0; i < boxes_.size(); ++i)
    {
        const auto& b = boxes_[i];
        if (std::isnan(b.x0) || std::isnan(b.y0) || std::isnan(b.x1) || std::isnan(b.y1) || !(b.x0 < b.x1)
            || !(b.y0 < b.y1))
            return "processor " + std::to_string(i) + "'s box is empty or not a number";
        for (const double v : {b.x0, b.x1}) if (std::isfinite(v)) xs.insert(v);
        for (const double v : {b.y0, b.y1}) if (std::isfinite(v)) ys.insert(v);
    }
    const auto probes = [](const std::set<double>& s) {
        std::vector<double> v(s.begin(), s.end()), mid;
        if (v.empty()) return std::vector<double>{0.0};
        mid.push_back(v.front() - 1.0);
        for (std::size_t k = 0; k + 1 < v.size(); ++k) mid.push_back(0.5 * (v[k] + v[k + 1]));
        mid.push_back(v.back() + 1.0);
        return mid;
    };
    for (const double px : probes(xs))
        for (const double py : probes(ys))
        {
            int count = 0;
            for (const auto& b : boxes_) count += b.contains(px, py);
            if (count != 1)
                return "the point (" + std::to_string(px) + ", " + std::to_string(py) + ") lies in " + std::to_string(count)
                       + " boxes";
        }
    return "";
}

} // namespace sph
