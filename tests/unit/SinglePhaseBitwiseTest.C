// "Model only what a scene needs": the two-phase code (per-phase wall
// states, phase-wise XSPH) must not change a single-phase run at all. The
// small tank of TankFixture.H (both boundary treatments, 40 steps, with a
// surge so that walls, XSPH and the switch all act) is hashed (FNV-1a over
// the bits of x y u v rho p of every particle); the expected hashes were
// produced by the solver before the two-phase code existed (commit be3549b,
// g++ 12, default flags, no -march=native). A deliberate change of the
// single-phase model changes them: then update them in the same commit and
// say why in its message.
#include "TankFixture.H"

#include <gtest/gtest.h>
#include <cstdint>
#include <cstring>
#include <iostream>

using namespace sph;

namespace
{

std::uint64_t stateHash(const ParticleSet& p)
{
    std::uint64_t h = 1469598103934665603ull;
    auto add = [&h](double v) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        for (int k = 0; k < 8; ++k) { h ^= (bits >> (8 * k)) & 0xffu; h *= 1099511628211ull; }
    };
    std::vector<std::size_t> byId(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) byId[static_cast<std::size_t>(p.id[i])] = i;
    for (std::size_t i : byId)
        for (const auto* f : {&p.x, &p.y, &p.u, &p.v, &p.rho, &p.p}) add((*f)[i]);
    return h;
}

std::uint64_t run(const std::string& bt)
{
    SphSolver s = sphtest::makeTankSolver(0.03, bt);
    s.setMotion(PrescribedMotion::fromDictionary(
        Dictionary::parse("motion { type oscillatingLinear; amplitude 0.01; period 0.5; }", "motionProperties"),
        {"tank"}));
    for (int i = 0; i < 40; ++i) s.step(s.maxDeltaT(0.3));
    return stateHash(s.particles());
}

} // namespace

TEST(SinglePhase, BitwiseUnchangedByTheTwoPhaseCode)
{
    const std::uint64_t pi = run("pressureInterpolation"), dyn = run("dynamic");
    std::cout << std::hex << "hashes: pressureInterpolation 0x" << pi << ", dynamic 0x" << dyn << std::dec << "\n";
    EXPECT_EQ(pi, 0x4bae6fb5ec1217full);
    EXPECT_EQ(dyn, 0xcad9e297fffe98f5ull);
}
