/*---------------------------------------------------------------------------*\
Application
    seedParticles

Description
    Fill the physical surfaces of a gmsh geometry with fluid particles, one
    region per surface and phase, on a square lattice of spacing dx whose
    nodes lie dx/2 inside the region's bounding box (so a W x H rectangle
    gets exactly (W/dx)(H/dx) particles and wall layers continue the same
    lattice). With a hydrostatic start a particle at (x, y) carries the
    weight of all regions above it on its vertical line,
        p = chi + |g_y| sum_R rho0_R (height of R above y at x),
        rho = rho(p) (Tait EOS of its phase),
    so water under an air layer starts with the air's weight on it and a
    curved surface has p = chi along it; every particle has the mass
    rho dx^2 and zero velocity.

    The particles are written to <startTime>/particles.h5 (startTime of
    system/controlDict, default 0). If that file exists, its
    wall and body particles (from makeBoundaryParticles) are kept and its
    fluid particles replaced; ids are renumbered 0..N-1, fluid first. A
    summary (particles, mass and area per region) goes to the log (stdout).

Usage
    seedParticles [-case DIR] [-dx VALUE] [-dict FILE] [-verbose] [-allowGeoCommands]

    -dx VALUE   particle spacing [m] instead of particleSpacing of
                system/sphSchemes (h = hByDx * dx follows)
    -dict FILE  seeding dictionary instead of system/seedDict (relative
                to the case)
    -verbose    let gmsh print its messages
    -allowGeoCommands
                let the .geo script run programs or write files (gmsh's SystemCall,
                Save, Print, ...): refused without it, so that reading a case from
                someone else runs no code; trusted files only

    Exit status: 0 success, 1 fatal error (missing or bad dictionary,
    unknown surface or phase, overlapping regions), 2 bad command line.

Files read
    system/seedDict         geometry file and regions:
                                geometry "constant/geometry/tank.geo";
                                regions
                                {
                                    water { surface water; phase water; }
                                    // optional per region: freeSurface 0.6;
                                    //   (the region counts as filled up to
                                    //   y = 0.6 on every line; default:
                                    //   its own top on each line)
                                    //   latticeOrigin (0 0);
                                }
                                hydrostatic on;     // default on
    system/sphSchemes       particleSpacing, hByDx
    constant/phaseProperties  phases with rho0, gamma, B or c0,
                            backgroundPressure (chi)
    constant/g              gravity, value (0 -9.81);
    <geometry>              .geo, .msh, or any file meshio reads (.vtk,
                            .vtu, .obj, .stl, ...; converted with
                            /usr/bin/python3 + meshio)
    <startTime>/particles.h5  if present: its wall and body particles

Files written
    <startTime>/particles.h5  fluid particles (+ the kept walls and bodies)

Examples
    seedParticles
    seedParticles -case damBreak -dx 0.005
    seedParticles && makeBoundaryParticles
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "Dictionary.H"
#include "Error.H"
#include "GmshGeometry.H"
#include "FluidSeeding.H"
#include "Log.H"
#include "ParticleSubsets.H"
#include "PhaseProperties.H"
#include "SphSchemes.H"
#include "StateFile.H"
#include "seedParticlesUsage.H"

#include <cmath>

int main(int argc, char** argv)
{
    using namespace sph;
    return runApplication(argc, argv, applicationUsage,
        {{"dx", "VALUE", "particle spacing [m] (overrides particleSpacing of system/sphSchemes)"},
         {"dict", "FILE", "seeding dictionary (default system/seedDict)"},
         {"verbose", "", "let gmsh print its messages"},
         {"allowGeoCommands", "", "let the .geo run programs or write files (SystemCall, Save, ...): trusted files only"}},
        [](const ArgList& args) {
            logToStdout(true);   // no data on stdout: the log goes there
            GmshGeometry::allowScriptCommands(args.found("allowGeoCommands"));
            printBanner(args.executable(), args);
            const auto& caseDir = args.caseDir();

            const SphSchemes schemes = SphSchemes::read(caseDir);
            const double dx = particleSpacing(args, schemes);
            const double h = schemes.hByDx * dx;
            const PhaseProperties phases = PhaseProperties::read(caseDir);
            const Vector2 g = readGravity(caseDir);

            const auto dictFile = caseDir / args.getOrDefault("dict", "system/seedDict");
            const Dictionary seedDict = Dictionary::read(dictFile);

            Info << "Seeding " << dictFile.string() << " with dx = " << dx << " m\n";
            const FluidSeedResult seeded = seedFluid(seedDict, caseDir, phases, g, dx, args.found("verbose"));

            // keep the walls and bodies of an existing state file
            const auto stateFile = initialStateFile(caseDir);
            const KeptParticles kept = keepParticles(stateFile, false, dx);
            const ParticleSet& walls = kept.particles;
            StateInfo info = initialStateInfo(caseDir, dx, h, phases.names());
            if (walls.size() > 0) info.groupNames = kept.info.groupNames;
            info.liquidDepth = seeded.liquidDepth;

            const ParticleSet all = assemble(seeded.fluid, walls);
            std::filesystem::create_directories(stateFile.parent_path());
            writeState(stateFile, all, info);

            Info << '\n';
            seeded.print(Info, dx);
            if (seeded.liquidDepth > 0.0)
                Info << "Liquid depth (recorded for soundSpeed fromDepth): " << seeded.liquidDepth << " m\n";
            Info << seeded.phases.describeSoundSpeeds();
            Info << "\nWrote " << all.size() << " particles (" << seeded.fluid.size() << " fluid, " << walls.size()
                 << " wall/body) to " << stateFile.string() << "\n\nEnd\n";
            return 0;
        });
}
