#include "WallPenetrationGuard.H"

#include <algorithm>
#include <cmath>

namespace sph
{

WallPenetrationGuard::WallPenetrationGuard(const Dictionary& sphSchemes)
{
    if (const Dictionary* b = sphSchemes.findDict("boundary"))
        minWallDistance_ = b->getOrDefaultInRange<double>("minWallDistance", minWallDistance_, 0.0, 0.5);
}

void WallPenetrationGuard::init(const SolverData& d)
{
    const auto& P = d.p;
    segmentIds_.clear();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i) && P.layer[i] == 0) segmentIds_.push_back(P.id[i]);
    std::sort(segmentIds_.begin(), segmentIds_.end());
    minDistance_ = minWallDistance_ * d.schemes.dx;
    halfLength_ = 0.5 * d.schemes.dx;

    // each segment's extent on both sides: half way to the same face's next
    // segment, a whole dx at the end of a face (see the header)
    const double dx = d.schemes.dx;
    const std::size_t ns = segmentIds_.size();
    std::vector<std::size_t> idx(ns);
    for (std::size_t k = 0; k < ns; ++k) idx[k] = static_cast<std::size_t>(d.indexOfId[static_cast<std::size_t>(segmentIds_[k])]);
    reachMinus_.assign(ns, dx);
    reachPlus_.assign(ns, dx);
    tips_.clear();
    std::vector<char> endMinus(ns, 1), endPlus(ns, 1);   // no same-face neighbour on that side
    // neighbours within 1.5 dx: sort the segments by x to bound the search
    std::vector<std::size_t> byX(ns);
    for (std::size_t k = 0; k < ns; ++k) byX[k] = k;
    std::sort(byX.begin(), byX.end(), [&](std::size_t a, std::size_t b) { return P.wx[idx[a]] < P.wx[idx[b]]; });
    faceReach(P, idx, byX, endMinus, endPlus, dx);
    cornerReach(P, idx, byX, endMinus, endPlus, dx);
    std::sort(tips_.begin(), tips_.end(), [](const Tip& x, const Tip& y) { return x.segment < y.segment; });
}

void WallPenetrationGuard::faceReach(const ParticleSet& P, const std::vector<std::size_t>& idx,
                                     const std::vector<std::size_t>& byX, std::vector<char>& endMinus,
                                     std::vector<char>& endPlus, double dx)
{
    const double cos30 = std::sqrt(3.0) / 2.0;
    const std::size_t ns = idx.size();
    for (std::size_t ia = 0; ia < ns; ++ia)
    {
        const std::size_t ka = byX[ia], a = idx[ka];
        const double tx = -P.ny[a], ty = P.nx[a];
        for (std::size_t ib = ia + 1; ib < ns; ++ib)
        {
            const std::size_t kb = byX[ib], b = idx[kb];
            const double rx = P.wx[b] - P.wx[a], ry = P.wy[b] - P.wy[a];
            if (rx > 1.5 * dx) break;
            if (P.group[a] != P.group[b] || rx * rx + ry * ry > 2.25 * dx * dx) continue;
            if (P.nx[a] * P.nx[b] + P.ny[a] * P.ny[b] < cos30) continue;
            // the offset along a's tangent, and along b's (the same face: nearly opposite)
            const double oa = rx * tx + ry * ty, ob = -(rx * -P.ny[b] + ry * P.nx[b]);
            if (oa > 0.0) { reachPlus_[ka] = std::min(reachPlus_[ka], 0.5 * oa); endPlus[ka] = 0; }
            else { reachMinus_[ka] = std::min(reachMinus_[ka], -0.5 * oa); endMinus[ka] = 0; }
            if (ob > 0.0) { reachPlus_[kb] = std::min(reachPlus_[kb], 0.5 * ob); endPlus[kb] = 0; }
            else { reachMinus_[kb] = std::min(reachMinus_[kb], -0.5 * ob); endMinus[kb] = 0; }
        }
    }
}

void WallPenetrationGuard::cornerReach(const ParticleSet& P, const std::vector<std::size_t>& idx,
                                       const std::vector<std::size_t>& byX, const std::vector<char>& endMinus,
                                       const std::vector<char>& endPlus, double dx)
{
    const double cos30 = std::sqrt(3.0) / 2.0;
    const std::size_t ns = idx.size();
    // a face's end at an acute convex corner (a wedge's 30 deg chine): the body
    // is thinner than dx/2 over the corner's last dx / (2 tan(angle/2)), so no
    // first-layer particle fits there and the end segment's whole dx falls
    // short of the corner (1.5 dx at a 30 deg corner). Reach the corner, where
    // this face's line meets the other face's (the nearest first-layer
    // particle of the same patch behind this face, normals more than 30 deg
    // apart), when it is further than dx and within 3 dx. Concave corners (the
    // other face in front of this one: a tank's corner) and right-angle or
    // obtuse convex ones (the corner within dx) keep dx.
    for (std::size_t ia = 0; ia < ns; ++ia)
    {
        const std::size_t ka = byX[ia], a = idx[ka];
        if (!endMinus[ka] && !endPlus[ka]) continue;
        const double tx = -P.ny[a], ty = P.nx[a];
        double cornerPlus = 0.0, cornerMinus = 0.0, bestPlus = 1e300, bestMinus = 1e300;
        std::size_t facePlus = 0, faceMinus = 0;
        for (std::size_t ib = 0; ib < ns; ++ib)
        {
            const std::size_t b = idx[ib];
            if (ib == ka || P.group[a] != P.group[b]) continue;
            const double rx = P.wx[b] - P.wx[a], ry = P.wy[b] - P.wy[a];
            const double r2 = rx * rx + ry * ry;
            if (r2 > 9.0 * dx * dx) continue;
            if (P.nx[a] * P.nx[b] + P.ny[a] * P.ny[b] >= cos30) continue;      // the same face
            if (rx * P.nx[a] + ry * P.ny[a] >= 0.0) continue;                  // in front: concave
            // this face's line f_a + s t_a meets b's face line where (f_a + s t_a - f_b) . n_b = 0
            const double tn = tx * P.nx[b] + ty * P.ny[b];
            if (std::abs(tn) < 1e-12) continue;
            const double sc = (rx * P.nx[b] + ry * P.ny[b]) / tn;
            if (sc > 0.0 && endPlus[ka] && r2 < bestPlus) { bestPlus = r2; cornerPlus = sc; facePlus = b; }
            if (sc < 0.0 && endMinus[ka] && r2 < bestMinus) { bestMinus = r2; cornerMinus = -sc; faceMinus = b; }
        }
        // beyond dx only a particle also behind the other face is inside the tip
        // (one below the other face is in the fluid, within 0.5 dx of this face's line)
        const auto extend = [&](double corner, std::size_t b, double sign, double& reach) {
            if (!(corner > dx && corner <= 3.0 * dx)) return;
            reach = corner;
            // in the segment's frame (t, n), so that it turns with a body
            tips_.push_back({ka, sign * corner, P.nx[b] * tx + P.ny[b] * ty, P.nx[b] * P.nx[a] + P.ny[b] * P.ny[a]});
        };
        extend(cornerPlus, facePlus, 1.0, reachPlus_[ka]);
        extend(cornerMinus, faceMinus, -1.0, reachMinus_[ka]);
    }
}

void WallPenetrationGuard::apply(SolverData& d)
{
    if (!active()) return;
    auto& P = d.p;
    // particles moved up to |u| dt since the cell list was built; search wide enough
    const double reach = std::hypot(2.0 * halfLength_, minDistance_) + d.schemes.support();
    const double dx = d.schemes.dx;
    std::size_t tip = 0;
    for (std::size_t k = 0; k < segmentIds_.size(); ++k)
    {
        const std::size_t s = static_cast<std::size_t>(d.indexOfId[static_cast<std::size_t>(segmentIds_[k])]);
        const double hMinus = reachMinus_[k], hPlus = reachPlus_[k];
        // this segment's reaches to acute corners, if any (tips_ sorted by segment)
        while (tip < tips_.size() && tips_[tip].segment < k) ++tip;
        const Tip* tipPlus = nullptr;
        const Tip* tipMinus = nullptr;
        for (std::size_t q = tip; q < tips_.size() && tips_[q].segment == k; ++q)
            (tips_[q].corner > 0 ? tipPlus : tipMinus) = &tips_[q];
        const double fx = P.wx[s], fy = P.wy[s], nx = P.nx[s], ny = P.ny[s];
        const double tx = -ny, ty = nx;
        const double uwn = P.u[s] * nx + P.v[s] * ny;   // wall velocity along n
        d.cells.forEachRangeInBox(fx, fy, reach, [&](std::size_t b0, std::size_t b1) {
            for (std::size_t a = b0; a < b1; ++a)
            {
                // a parallel run's halo copy is put back by its own rank (and counted there)
                if (!P.isFluid(a) || d.isHalo(a)) continue;
                const double rx = P.x[a] - fx, ry = P.y[a] - fy;
                const double dn = rx * nx + ry * ny;
                // only a particle that can have just crossed: at most 0.5 dx behind the
                // minimum distance (a step moves a particle by ~0.3 h at most); one
                // further behind is on the other side of a thin body (a wedge's chine
                // is thinner than 2h: the wider window of 2h put air particles under a
                // wedge's face on top of it, where they were crushed)
                if (dn >= minDistance_ || dn < -(minDistance_ + 0.5 * d.schemes.dx)) continue;
                const double dtan = rx * tx + ry * ty;
                if (dtan > hPlus || -dtan > hMinus) continue;
                // the corner's part of the reach (beyond dx): only inside the tip,
                // behind the other face's line through the corner
                const Tip* tp = dtan > dx ? tipPlus : -dtan > dx ? tipMinus : nullptr;
                if (tp && (dtan - tp->corner) * tp->nbt + dn * tp->nbn >= 0.0) continue;
                P.x[a] += (minDistance_ - dn) * nx;
                P.y[a] += (minDistance_ - dn) * ny;
                const double un = P.u[a] * nx + P.v[a] * ny;
                if (un < uwn)
                {
                    P.u[a] += (uwn - un) * nx;
                    P.v[a] += (uwn - un) * ny;
                    d.info.guardImpulse[0] += P.m[a] * (uwn - un) * nx;
                    d.info.guardImpulse[1] += P.m[a] * (uwn - un) * ny;
                }
                ++corrections_;
                ++d.info.guardCorrections;
            }
        });
    }
}

} // namespace sph
