#include "ParticleBuffer.H"

#include "Error.H"

#include <cstring>

namespace sph
{

ParticleSet selectParticles(const ParticleSet& from, const std::vector<std::size_t>& idx)
{
    ParticleSet s;
    s.resize(idx.size());
    from.forEachReal([&](const char* n, const auto& a) {
        s.forEachReal([&](const char* sn, auto& b) {
            if (std::string(n) == sn) for (std::size_t i = 0; i < idx.size(); ++i) b[i] = a[idx[i]];
        });
    });
    from.forEachInt([&](const char* n, const auto& a) {
        s.forEachInt([&](const char* sn, auto& b) {
            if (std::string(n) == sn)
                for (std::size_t i = 0; i < idx.size(); ++i) b[i] = static_cast<std::decay_t<decltype(b[0])>>(a[idx[i]]);
        });
    });
    return s;
}

void packParticles(ByteBuffer& b, const ParticleSet& p, const std::vector<std::size_t>& idx)
{
    pack<std::uint64_t>(b, idx.size());
    const auto field = [&](const char*, const auto& a) {
        using T = std::decay_t<decltype(a[0])>;
        const std::size_t at = b.size();
        b.resize(at + idx.size() * sizeof(T));
        char* out = b.data() + at;
        for (const std::size_t i : idx)
        {
            std::memcpy(out, &a[i], sizeof(T));
            out += sizeof(T);
        }
    };
    p.forEachReal(field);
    p.forEachInt(field);
}

std::size_t unpackParticles(const ByteBuffer& b, std::size_t& at, ParticleSet& p)
{
    const auto n = static_cast<std::size_t>(unpack<std::uint64_t>(b, at));
    const std::size_t first = p.size();
    p.resize(first + n);
    const auto field = [&](const char*, auto& a) {
        using T = std::decay_t<decltype(a[0])>;
        if (at + n * sizeof(T) > b.size()) throw FatalError("unpackParticles: a truncated message");
        std::memcpy(a.data() + first, b.data() + at, n * sizeof(T));
        at += n * sizeof(T);
    };
    p.forEachReal(field);
    p.forEachInt(field);
    return n;
}

} // namespace sph
