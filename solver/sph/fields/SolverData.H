/*---------------------------------------------------------------------------*\
  twoPhaseSph: SolverData

  What every solver stage works on: the particles (ParticleSet, in cell
  order), the per-step scratch fields at time level n, the cell list, the
  schemes and the phases. Stages are free functions or small classes taking
  a SolverData&, in the spirit of SPHinXsys' small per-particle pieces.
\*---------------------------------------------------------------------------*/
#pragma once

#include "CellList.H"
#include "Communicator.H"
#include "ParticleSet.H"
#include "PhaseProperties.H"
#include "SphSchemes.H"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{

//- The most rigid bodies of a case: the pair loop keeps each fluid particle's
//  share of the bodies' loads in a fixed array (RigidBodies::fromDictionary
//  refuses more)
constexpr std::size_t maxRigidBodies = 8;
//- The most load slots (rigid bodies plus patches of forces function
//  objects): the pair loop's per-particle array
constexpr std::size_t maxLoadSlots = 8;

//- The layout of one fluid particle's share of one load slot (a rigid body
//  or a patch of a forces function object; SolverData::loadShare): the part
//  of its acceleration due to the slot's particles, pressure and viscous,
//  and their moments (r_b - X_j) x a_ab about the slot's centre X_j (a
//  body's centre of mass, the origin for a patch)
namespace bodyLoad
{
enum : std::size_t { pressureX, pressureY, viscousX, viscousY, momentPressure, momentViscous, size };
}

//- A rigid body's kinematics and the fluid's load on it (RigidBodies.H)
struct BodyState
{
    std::string name;
    bool free = false;                  //!< driven by the fluid (else prescribed)
    Vector2 X{0, 0};                    //!< centre of mass at level n [m]
    double theta = 0;                   //!< rotation since t = 0 [rad], level n
    Vector2 V{0, 0};                    //!< velocity: n - 1/2 (free), n (prescribed) [m/s]
    double omega = 0;                   //!< angular velocity, as V [rad/s]
    Vector2 A{0, 0};                    //!< acceleration at level n - 1 (the last step's) [m/s^2]
    double alpha = 0;                   //!< angular acceleration, as A [rad/s^2]
    //- The fluid's force and moment about X on the body at the last step's
    //  level (the reaction of the pair forces), pressure and viscous parts
    Vector2 forcePressure{0, 0}, forceViscous{0, 0};   //!< [N/m]
    double momentPressure = 0, momentViscous = 0;      //!< [N m/m]
    bool haveLoad = false;              //!< computed (a step ran)
};

//- The fluid's load on the wall particles of one patch (the reaction of the
//  pair forces), moments about the origin: a `forces` function object on
//  `patches` (Forces.H) moves them to its CofR
struct PatchLoad
{
    std::string name;                                  //!< the patch (wall group)
    Vector2 forcePressure{0, 0}, forceViscous{0, 0};   //!< [N/m]
    double momentPressure = 0, momentViscous = 0;      //!< [N m/m] about (0, 0)
};

//- The wall's load from the summed shares of one slot (sumLoadShares): the
//  reaction, minus what the slot's particles gave the fluid; L has
//  forcePressure, forceViscous, momentPressure, momentViscous
template<class L>
void setReactionLoad(L& l, const double* s)
{
    l.forcePressure = {-s[bodyLoad::pressureX], -s[bodyLoad::pressureY]};
    l.forceViscous = {-s[bodyLoad::viscousX], -s[bodyLoad::viscousY]};
    l.momentPressure = -s[bodyLoad::momentPressure];
    l.momentViscous = -s[bodyLoad::momentViscous];
}

//- Where wall particle b's state as seen by phase k is kept in
//  SolverData::wallRho, wallC, wallM, wallP (nPhases: SolverData::wallPhases)
constexpr std::size_t wallPhaseIndex(std::size_t b, std::size_t k, std::size_t nPhases)
{
    return b * nPhases + k;
}

struct SolverData
{
    ParticleSet p;
    StateInfo info;
    SphSchemes schemes;
    PhaseProperties phases;
    Vector2 g{0.0, -9.81};

    // Scratch at time level n (sized with the particles; reordered never:
    // they are recomputed every step after sorting)
    std::vector<double> un, vn, rhon;   //!< predicted velocity and density at n
    std::vector<double> c;              //!< sound speed at n
    std::vector<double> wax, way;       //!< part of a fluid particle's acceleration due to the
                                        //!< wall and body particles (0 for walls)
    std::vector<double> wpw;            //!< its power at the walls' velocities, sum_b a_ab . u_b
    Vector2 wallForce{0, 0};            //!< sum m_a (wax, way)_a at level n [N/m]
    double wallPower = 0.0;             //!< sum m_a wpw_a: the moving walls' power [W/m]
    bool haveWallForce = false;         //!< wallForce/wallPower computed (a solver step ran)
    std::vector<double> sortBuf;        //!< re-sort scratch (CellSort.H), per field type
    std::vector<std::int32_t> sortI32;
    std::vector<std::uint8_t> sortU8;
    std::vector<std::int64_t> sortI64;
    std::vector<std::int64_t> indexOfId; //!< particle id -> current index

    // Two-phase walls (WallPhaseStates.H): wall particle b as seen by phase k
    // at wallPhaseIndex(b, k, wallPhases); filled only when wallPhases > 1
    std::size_t wallPhases = 1;
    //- fluid of more than one phase in the run (on any rank), set before the boundary
    //  treatment's init: a phase listed in constant/phaseProperties without particles
    //  needs no wall state of its own
    bool multiPhaseRun = false;
    std::vector<double> wallRho, wallC, wallM, wallP;
    //- Each phase's own wall pressure, at the same index, where the boundary
    //  treatment gives one (pressureInterpolation with perPhase on); empty:
    //  every phase sees the wall particle's one pressure P.p
    std::vector<double> wallPhasePressure;

    // Rigid bodies (RigidBodies.H): bodyOfGroup[group] = body index or -1
    std::vector<BodyState> bodies;
    std::vector<int> bodyOfGroup;

    // Loads on walls (pair term WallLoads.H): slots 0 .. bodies.size() - 1
    // are the rigid bodies, then the patches whose load a forces function
    // object asked for (patchLoads, in slot order); loadSlotOfGroup[group]
    // = slot or -1; loadShare[(a * nLoadSlots + slot) * bodyLoad::size + k]
    // each fluid particle's share, written by the pair loop
    std::size_t nLoadSlots = 0;
    std::vector<int> loadSlotOfGroup;
    std::vector<double> loadShare;
    std::vector<PatchLoad> patchLoads;
    bool havePatchLoads = false;        //!< patchLoads computed (a step ran)

    CellList cells;
    std::size_t nFluid = 0, nWall = 0;

    // A parallel run (SphParallel, ParticleExchange.H; serial: comm nullptr):
    // this rank holds the fluid particles of its subdomain, copies of the other
    // ranks' fluid particles within the halo depth (layer haloLayer: neighbours
    // only, the pair loop skips them) and every wall and body particle (replicated)
    const Communicator* comm = nullptr;
    std::size_t nGlobal = 0;            //!< particles of all ranks (ids are 0 .. nGlobal - 1)
    bool canonicalOrder = false;        //!< cells hold their particles in id order (CellSort.H)
    static constexpr std::int32_t haloLayer = -2;
    bool isHalo(std::size_t i) const { return p.layer[i] == haloLayer; }

    //- The number of fluid (fluid true) or wall and body particles of each phase
    std::vector<std::size_t> particlesPerPhase(bool fluid) const
    {
        std::vector<std::size_t> n(phases.size(), 0);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.isFluid(i) == fluid) ++n[static_cast<std::size_t>(p.phase[i])];
        return n;
    }
    //- Whether the fluid has particles of more than one phase
    bool multiPhase() const
    {
        const auto n = particlesPerPhase(true);
        return std::count_if(n.begin(), n.end(), [](std::size_t count) { return count > 0; }) > 1;
    }

    //- Sum over the fluid particles of m_a times their loadShare for the
    //  load slots first .. first + count - 1: count * bodyLoad::size numbers
    //  (serial: the same sum at any thread count; parallel: over every rank's
    //  own particles, halos left out)
    std::vector<double> sumLoadShares(std::size_t first, std::size_t count) const
    {
        std::vector<double> sum(bodyLoad::size * count, 0.0);
        const std::size_t stride = bodyLoad::size * nLoadSlots;
        for (std::size_t a = 0; a < p.size(); ++a)
        {
            if (!p.isFluid(a) || isHalo(a)) continue;
            const double* s = loadShare.data() + a * stride + bodyLoad::size * first;
            for (std::size_t q = 0; q < sum.size(); ++q) sum[q] += p.m[a] * s[q];
        }
        if (comm) comm->sumAll(sum);
        return sum;
    }

    //- Why a wall patch's load cannot be asked for ("" if it can): not a
    //  patch of the state file, or a rigid body's (its load is the body's)
    std::string patchLoadProblem(const std::string& patch) const
    {
        const auto& groups = info.groupNames;
        const auto it = std::find(groups.begin(), groups.end(), patch);
        if (it == groups.end())
        {
            std::string list;
            for (const auto& name : groups) list += " " + name;
            return "no wall patch '" + patch + "' (the patches of system/boundaryDict in the state file:"
                   + (list.empty() ? std::string(" none") : list) + ")";
        }
        const auto k = static_cast<std::size_t>(it - groups.begin());
        if (k < bodyOfGroup.size() && bodyOfGroup[k] >= 0)
        {
            const std::string& body = bodies[static_cast<std::size_t>(bodyOfGroup[k])].name;
            return "patch '" + patch + "' belongs to rigid body '" + body + "': use 'body " + body
                   + ";' (its moment is about its centre of mass)";
        }
        return "";
    }

    //- The per-particle work fields (resized with the particle set: resizeScratch,
    //  and a parallel run's exchange)
    std::array<std::vector<double>*, 7> scratchFields() { return {&un, &vn, &rhon, &c, &wax, &way, &wpw}; }

    void resizeScratch()
    {
        const std::size_t n = p.size();
        for (auto* a : scratchFields()) a->assign(n, 0.0);
        indexOfId.assign(std::max(n, nGlobal), -1);
    }
};

} // namespace sph
