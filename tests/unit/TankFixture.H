// A small closed-bottom tank built directly (no gmsh): water lattice
// W x H with spacing dx, wall particles in nLayer layers below and beside
// it (corner blocks filled), normals pointing into the fluid, foot points
// on the wall surface. Used by the solver unit tests.
#pragma once

#include "PhaseProperties.H"
#include "SphSolver.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace sphtest
{

inline sph::ParticleSet makeTank(double W, double H, double dx, int nLayer, double rho0, double B, double g,
                                 double wallHeight)
{
    using namespace sph;
    ParticleSet p;
    const int nx = static_cast<int>(std::lround(W / dx)), ny = static_cast<int>(std::lround(H / dx));
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
        {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            const double pr = rho0 * g * (H - y);
            const double rho = rho0 * std::pow(1.0 + pr / B, 1.0 / 7.0);
            p.push(x, y, rho * dx * dx, rho, ParticleKind::fluid, 0);
        }
    const int nwy = static_cast<int>(std::lround(wallHeight / dx));
    auto wall = [&](double x, double y, double fx, double fy, int layer) {
        const std::size_t k = p.push(x, y, rho0 * dx * dx, rho0, ParticleKind::wall, 0);
        const double nxv = fx - x, nyv = fy - y, nn = std::hypot(nxv, nyv);
        p.nx[k] = nxv / nn; p.ny[k] = nyv / nn; p.wx[k] = fx; p.wy[k] = fy;
        p.layer[k] = layer; p.group[k] = 0;
    };
    for (int l = 0; l < nLayer; ++l)
    {
        const double o = (l + 0.5) * dx;
        for (int i = 0; i < nx; ++i) wall((i + 0.5) * dx, -o, (i + 0.5) * dx, 0.0, l);           // bottom
        for (int j = 0; j < nwy; ++j)
        {
            wall(-o, (j + 0.5) * dx, 0.0, (j + 0.5) * dx, l);                                      // left
            wall(W + o, (j + 0.5) * dx, W, (j + 0.5) * dx, l);                                     // right
        }
    }
    for (int a = 0; a < nLayer; ++a)                                                             // corner blocks
        for (int b = 0; b < nLayer; ++b)
        {
            const double ox = (a + 0.5) * dx, oy = (b + 0.5) * dx;
            wall(-ox, -oy, 0.0, 0.0, std::max(a, b));
            wall(W + ox, -oy, W, 0.0, std::max(a, b));
        }
    for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = static_cast<std::int64_t>(i);
    return p;
}

//- system/sphSchemes with particleSpacing dx (to the last digit) and the
//  given entries (the models at their defaults otherwise)
inline sph::SphSchemes schemes(double dx, const std::string& entries = "")
{
    std::ostringstream os;
    os.precision(17);
    os << "particleSpacing " << dx << ";\n" << entries;
    return sph::SphSchemes::parse(os.str());
}

//- The tank's solver: boundary type bt, alpha 0.05 without the switch, XSPH
//  0.5, and any further sphSchemes entries
inline sph::SphSolver makeTankSolver(double dx, const std::string& bt, double H = 0.3, double W = 0.4,
                                     const std::string& moreSchemes = "")
{
    using namespace sph;
    const double rho0 = 1000, c0 = 25, g = 9.81;
    const double B = rho0 * c0 * c0 / 7.0;
    const SphSchemes s = schemes(dx, "hByDx 1.3; artificialViscosity { alpha 0.05; switch off; }\n"
                                     "XSPH { epsilon 0.5; }\nboundary { type " + bt + "; }\n" + moreSchemes);
    const auto pp = PhaseProperties::fromDictionary(Dictionary::parse(
        "phases (water); water { rho0 1000; gamma 7; c0 25; }", "phaseProperties"));
    StateInfo info;
    info.dx = dx; info.h = s.h; info.phaseNames = {"water"}; info.groupNames = {"tank"};
    return SphSolver(makeTank(W, H, dx, 3, rho0, B, g, H + 0.1), info, s, pp, Vector2{0.0, -g});
}

//- Step s at the CFL step (maxCo 0.3) to exactly tEnd
inline double runTo(sph::SphSolver& s, double tEnd)
{
    while (s.time() < tEnd - 1e-12)
    {
        const double dt = std::min(s.maxDeltaT(0.3), tEnd - s.time());
        s.step(dt);
    }
    return s.time();
}

} // namespace sphtest
