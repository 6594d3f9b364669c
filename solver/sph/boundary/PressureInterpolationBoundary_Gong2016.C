#include "PressureInterpolationBoundary_Gong2016.H"

#include "Error.H"

#include <algorithm>
#include <array>
#include <cmath>

namespace sph
{

PressureInterpolationBoundary_Gong2016::PressureInterpolationBoundary_Gong2016(const Dictionary& coeffs)
{
    projectionDistance_ = coeffs.getOrDefaultInRange<double>("projectionDistance", projectionDistance_, 0.5, 10.0);
    sensorRadius_ = coeffs.getOrDefaultInRange<double>("sensorRadius", sensorRadius_, 0.1, 10.0);
    layerExtrapolation_ = coeffs.getOrDefault<bool>("layerExtrapolation", layerExtrapolation_);
    perPhase_ = coeffs.getOrDefault<bool>("perPhase", perPhase_);
}

void PressureInterpolationBoundary_Gong2016::init(SolverData& d)
{
    const auto& P = d.p;
    const double h = d.schemes.h;
    segLength_ = d.schemes.dx;
    distance_ = projectionDistance_ * h;
    const double rs = sensorRadius_ * h;

    segmentIds_.clear();
    wallIds_.clear();
    std::int64_t maxId = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        maxId = std::max(maxId, P.id[i]);
        if (P.isFluid(i)) continue;
        wallIds_.push_back(P.id[i]);
        if (P.layer[i] == 0) segmentIds_.push_back(P.id[i]);
        const double nn = std::hypot(P.nx[i], P.ny[i]);
        if (std::abs(nn - 1.0) > 1e-6)
            throw FatalError("pressureInterpolation boundary: wall particle id " + std::to_string(P.id[i])
                             + " has no unit normal (|n| = " + std::to_string(nn)
                             + "); make the wall particles with makeBoundaryParticles");
    }
    std::sort(wallIds_.begin(), wallIds_.end());
    std::sort(segmentIds_.begin(), segmentIds_.end());
    if (!wallIds_.empty() && segmentIds_.empty())
        throw FatalError("pressureInterpolation boundary: no wall particle of layer 0 found");

    // Sensor lists (static: walls move rigidly per group)
    std::vector<std::size_t> at(static_cast<std::size_t>(maxId) + 1, 0);
    for (std::size_t i = 0; i < P.size(); ++i) at[static_cast<std::size_t>(P.id[i])] = i;
    const double rs2 = rs * rs * (1.0 + 2e-9);
    sensorStart_.assign(static_cast<std::size_t>(maxId) + 2, 0);
    std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(maxId) + 1);
    // bucket segments by group for speed
    for (std::int64_t wid : wallIds_)
    {
        const std::size_t b = at[static_cast<std::size_t>(wid)];
        auto& L = lists[static_cast<std::size_t>(wid)];
        for (std::size_t s = 0; s < segmentIds_.size(); ++s)
        {
            const std::size_t j = at[static_cast<std::size_t>(segmentIds_[s])];
            if (P.group[j] != P.group[b]) continue;
            const double ex = P.wx[j] - P.wx[b], ey = P.wy[j] - P.wy[b];
            if (ex * ex + ey * ey <= rs2) L.push_back(static_cast<std::uint32_t>(s));
        }
    }
    sensorSegments_.clear();
    for (std::size_t id = 0; id < lists.size(); ++id)
    {
        sensorStart_[id] = static_cast<std::uint32_t>(sensorSegments_.size());
        sensorSegments_.insert(sensorSegments_.end(), lists[id].begin(), lists[id].end());
    }
    sensorStart_[lists.size()] = static_cast<std::uint32_t>(sensorSegments_.size());
    segP_.assign(segmentIds_.size(), 0.0);
    segRho_.assign(segmentIds_.size(), 0.0);
    segCount_.assign(segmentIds_.size(), 0);
    nPhases_ = perPhase_ && d.multiPhaseRun ? d.phases.size() : 1;
    if (nPhases_ > maxPhases)
        throw FatalError("pressureInterpolation boundary: perPhase handles at most " + std::to_string(maxPhases)
                         + " phases, constant/phaseProperties has " + std::to_string(nPhases_));
    if (nPhases_ > 1)
    {
        segPk_.assign(segmentIds_.size() * nPhases_, 0.0);
        segRhok_.assign(segmentIds_.size() * nPhases_, 0.0);
        segCountk_.assign(segmentIds_.size() * nPhases_, 0);
        segFx_.assign(segmentIds_.size(), 0.0);
        segFy_.assign(segmentIds_.size(), 0.0);
    }
}

void PressureInterpolationBoundary_Gong2016::updateWalls(SolverData& d)
{
    projectOntoSegments(d);
    interpolateWallPressures(d);
}

void PressureInterpolationBoundary_Gong2016::projectOntoSegments(const SolverData& d)
{
    const auto& P = d.p;
    const double half = 0.5 * segLength_;
    const double dist = distance_;
    const double reach = std::hypot(dist, half);
    const double* x = P.x.data(); const double* y = P.y.data();
    const double* rho = d.rhon.data(); const double* p = P.p.data();
    const std::uint8_t* kind = P.kind.data();
    const std::int32_t* phase = P.phase.data();
    const auto& idx = d.indexOfId;
    const std::size_t nSeg = segmentIds_.size();
    const std::size_t np = nPhases_;

    // 1-2: projected pressures per segment (gather per segment)
    #pragma omp parallel for schedule(static)
    for (std::size_t s = 0; s < nSeg; ++s)
    {
        const std::size_t i = static_cast<std::size_t>(idx[segmentIds_[s]]);
        const double fx = P.wx[i], fy = P.wy[i], nx = P.nx[i], ny = P.ny[i];
        const double tx = -ny, ty = nx;
        // effective gravity g - a_wall at the segment (moving tanks)
        const double gx = d.g[0] - P.ax[i], gy = d.g[1] - P.ay[i];
        const double cx = fx + 0.5 * dist * nx, cy = fy + 0.5 * dist * ny;
        double sp = 0, sr = 0;
        std::uint32_t cnt = 0;
        std::array<double, maxPhases> spk{}, srk{};
        std::array<std::uint32_t, maxPhases> cntk{};
        d.cells.forEachRangeInBox(cx, cy, reach, [&](std::size_t b0, std::size_t b1) {
            for (std::size_t a = b0; a < b1; ++a)
            {
                if (!isFluidKind(kind[a])) continue;
                const double rx = x[a] - fx, ry = y[a] - fy;
                const double dn = rx * nx + ry * ny;
                if (dn < 0.0 || dn > dist) continue;
                const double dt = rx * tx + ry * ty;
                if (std::abs(dt) > half) continue;
                // projection point fx + dt t; r_proj - r_a = -dn n
                const double pa = p[a] + rho[a] * (-dn) * (gx * nx + gy * ny);
                sp += pa;
                sr += rho[a];
                ++cnt;
                if (np > 1)
                {
                    const std::size_t k = static_cast<std::size_t>(phase[a]);
                    spk[k] += pa;
                    srk[k] += rho[a];
                    ++cntk[k];
                }
            }
        });
        segCount_[s] = cnt;
        segP_[s] = cnt ? sp / cnt : 0.0;
        segRho_[s] = cnt ? sr / cnt : 0.0;
        if (np > 1) { segFx_[s] = fx; segFy_[s] = fy; }
        for (std::size_t k = 0; np > 1 && k < np; ++k)
        {
            segCountk_[s * np + k] = cntk[k];
            segPk_[s * np + k] = cntk[k] ? spk[k] / cntk[k] : 0.0;
            segRhok_[s * np + k] = cntk[k] ? srk[k] / cntk[k] : 0.0;
        }
    }
}

void PressureInterpolationBoundary_Gong2016::interpolateWallPressures(SolverData& d) const
{
    // 3-5: eq. (15) per wall particle (uniform dS_i = dx cancels)
    auto& P = d.p;
    const double* x = P.x.data(); const double* y = P.y.data();
    const auto& idx = d.indexOfId;
    const auto& phases = d.phases.phases();
    const bool extrap = layerExtrapolation_;
    const std::size_t nw = wallIds_.size();
    const std::size_t np = nPhases_;
    if (np > 1) d.wallPhasePressure.resize(P.size() * np);
    #pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < nw; ++w)
    {
        const std::int64_t id = wallIds_[w];
        const std::size_t b = static_cast<std::size_t>(idx[id]);
        const Phase& ph = phases[P.phase[b]];
        double sp = 0, sr = 0;
        int ns = 0;
        for (std::uint32_t q = sensorStart_[id]; q < sensorStart_[id + 1]; ++q)
        {
            const std::uint32_t s = sensorSegments_[q];
            if (!segCount_[s]) continue;
            sp += segP_[s];
            sr += segRho_[s];
            ++ns;
        }
        double pb = ph.chi;
        if (ns)
        {
            pb = sp / ns;
            if (extrap)
            {
                const double gx = d.g[0] - P.ax[b], gy = d.g[1] - P.ay[b];
                pb += (sr / ns) * (gx * (x[b] - P.wx[b]) + gy * (y[b] - P.wy[b]));
            }
        }
        P.p[b] = pb;
        // perPhase (point 6): each phase's own eq. (15) over the segments its particles
        // reach, each segment's pressure carried hydrostatically from its centre to B; a
        // phase that reaches none of them sees pb
        const double gx = d.g[0] - P.ax[b], gy = d.g[1] - P.ay[b];
        for (std::size_t k = 0; np > 1 && k < np; ++k)
        {
            double spk = 0, nsk = 0;
            for (std::uint32_t q = sensorStart_[id]; q < sensorStart_[id + 1]; ++q)
            {
                const std::uint32_t s = sensorSegments_[q];
                const std::size_t sk = s * np + k;
                if (!segCountk_[sk]) continue;
                const double ex = (extrap ? x[b] : P.wx[b]) - segFx_[s];
                const double ey = (extrap ? y[b] : P.wy[b]) - segFy_[s];
                const double wk = segCountk_[sk];   // pooled: each projected particle counts once
                spk += wk * (segPk_[sk] + segRhok_[sk] * (gx * ex + gy * ey));
                nsk += wk;
            }
            d.wallPhasePressure[wallPhaseIndex(b, k, np)] = nsk > 0 ? spk / nsk : pb;
        }
        const double r = ns ? ph.density(pb) : ph.rho0;
        d.rhon[b] = r;
        P.rho[b] = r;
        d.c[b] = ph.soundSpeed(r);
    }
}

} // namespace sph
