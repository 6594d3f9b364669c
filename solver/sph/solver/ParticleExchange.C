#include "ParticleExchange.H"

#include "CellSort.H"
#include "Error.H"
#include "ParticleBuffer.H"

#include <algorithm>
#include <cmath>

namespace sph
{

double distanceToBox(const Subdomain& b, double x, double y)
{
    const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
    const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
    return std::hypot(dx, dy);
}

namespace
{
//- How far (x, y) lies inside box b: the distance to its nearest edge
double depthInside(const Subdomain& b, double x, double y)
{
    return std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y});
}
} // namespace

void exchangeParticles(SolverData& d, const Decomposition& dec, double depth)
{
    const Communicator& comm = *d.comm;
    const int me = comm.rank();
    const auto nr = static_cast<std::size_t>(comm.size());
    if (dec.size() != nr)
        throw FatalError("the state is decomposed for " + std::to_string(dec.size()) + " processors, the run has "
                         + std::to_string(nr) + " (mpirun -np " + std::to_string(dec.size()) + ")");
    auto& P = d.p;

    // 1. migration: own fluid particles in another box leave; halos are dropped
    std::vector<std::size_t> keep;
    std::vector<std::vector<std::size_t>> leave(nr);
    keep.reserve(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.isFluid(i)) { keep.push_back(i); continue; }
        if (d.isHalo(i)) continue;
        const int o = dec.owner(P.x[i], P.y[i]);
        if (o < 0)
            throw FatalError("particle id " + std::to_string(P.id[i]) + " has a position that is not a number");
        if (o == me) keep.push_back(i);
        else leave[static_cast<std::size_t>(o)].push_back(i);
    }
    std::vector<ByteBuffer> out(nr);
    for (std::size_t r = 0; r < nr; ++r)
        if (!leave[r].empty()) packParticles(out[r], P, leave[r]);
    const auto in = comm.exchange(out);
    ParticleSet next = selectParticles(P, keep);
    for (std::size_t r = 0; r < nr; ++r)
    {
        std::size_t at = 0;
        if (!in[r].empty()) unpackParticles(in[r], at, next);
    }

    // 2. halos: own fluid within depth of another box
    const Subdomain& mine = dec[static_cast<std::size_t>(me)];
    std::vector<std::vector<std::size_t>> halo(nr);
    for (std::size_t i = 0; i < next.size(); ++i)
    {
        if (!next.isFluid(i)) continue;
        if (depthInside(mine, next.x[i], next.y[i]) >= depth) continue;
        for (std::size_t r = 0; r < nr; ++r)
            if (static_cast<int>(r) != me && distanceToBox(dec[r], next.x[i], next.y[i]) < depth) halo[r].push_back(i);
    }
    for (std::size_t r = 0; r < nr; ++r)
    {
        out[r].clear();
        if (!halo[r].empty()) packParticles(out[r], next, halo[r]);
    }
    const auto copies = comm.exchange(out);
    const std::size_t own = next.size();
    for (std::size_t r = 0; r < nr; ++r)
    {
        std::size_t at = 0;
        if (!copies[r].empty()) unpackParticles(copies[r], at, next);
    }
    for (std::size_t i = own; i < next.size(); ++i) next.layer[i] = SolverData::haloLayer;

    P = std::move(next);
    std::size_t nFluid = 0;
    for (std::size_t i = 0; i < own; ++i) nFluid += P.isFluid(i);
    d.nFluid = nFluid;
    d.nWall = own - nFluid;
}

} // namespace sph
