/*---------------------------------------------------------------------------*\
Application
    makeBoundaryParticles

Description
    Make the wall and body particles of a case from the physical curves of
    its gmsh geometry: for every patch of system/boundaryDict, `layers`
    layers of particles on the solid side of its curves at distances
    (k + 1/2) dx, spaced dx along them (the fluid lattice continued through
    the wall, with full corner blocks at right-angle corners and arcs at
    other convex corners). Each particle stores its layer, its foot point
    on the curve and the unit normal into the fluid; it starts with the
    density rho0 of its phase, p = chi (background pressure), m = rho0 dx^2.

    The particles are written to <startTime>/particles.h5 (startTime of
    system/controlDict, default 0). If that file exists, its
    fluid particles (from seedParticles) are kept and its wall and body
    particles replaced; ids are renumbered 0..N-1, fluid first. Fluid
    particles closer than dx/2 to a wall particle or inside a closed
    patch's solid (inside an obstacle, outside a tank) are reported (and
    removed with -removeOverlap). Where a patch's face looks into another
    closed patch's solid (a box standing on the floor: its bottom face and
    the floor under it), its candidates take the nearest exposed wall point
    as foot, or are dropped beyond `layers` dx: an obstacle may be drawn as
    a closed outline wherever it stands. A summary (particles per patch and
    layer) goes to the log (stdout).

Usage
    makeBoundaryParticles [-case DIR] [-dx VALUE] [-dict FILE]
                          [-removeOverlap] [-verbose]
                          [-allowGeoCommands]

    -dx VALUE       particle spacing [m] instead of particleSpacing of
                    system/sphSchemes
    -dict FILE      boundary dictionary instead of system/boundaryDict
                    (relative to the case)
    -removeOverlap  delete fluid particles closer than dx/2 to a wall
                    particle
    -verbose        let gmsh print its messages
    -allowGeoCommands
                    let the .geo script run programs or write files (gmsh's
                    SystemCall, Save, Print, ...): refused without it, so that reading a
                    case from someone else runs no code; trusted files only

    Exit status: 0 success, 1 fatal error (missing or bad dictionary,
    unknown curve, fluidSide inside/outside on an open curve), 2 bad
    command line.

Files read
    system/boundaryDict     geometry file and patches:
                                geometry "constant/geometry/tank.geo";
                                patches
                                {
                                    tank
                                    {
                                        curves    (walls);
                                        type      wall;    // wall | body
                                        fluidSide inside;  // inside | outside
                                                           // | left | right
                                        // optional: layers 3;
                                        //   (default ceil(2 h / dx))
                                        // optional: phase water;
                                        //   (default the first phase)
                                    }
                                }
    system/sphSchemes       particleSpacing, hByDx
    constant/phaseProperties  phases (rho0), backgroundPressure
    <geometry>              .geo, .msh, or any file meshio reads
    <startTime>/particles.h5  if present: its fluid particles

Files written
    <startTime>/particles.h5  wall and body particles (+ the kept fluid)

Examples
    makeBoundaryParticles
    seedParticles && makeBoundaryParticles -removeOverlap
    makeBoundaryParticles -case wedgeEntry -dict system/boundaryDict.fine
\*---------------------------------------------------------------------------*/

#include "ArgList.H"
#include "BoundaryParticles.H"
#include "Dictionary.H"
#include "Error.H"
#include "GmshGeometry.H"
#include "Log.H"
#include "ParticleSubsets.H"
#include "PhaseProperties.H"
#include "SphSchemes.H"
#include "StateFile.H"
#include "makeBoundaryParticlesUsage.H"
#include "NumberFormat.H"

#include <algorithm>

#include <cmath>

int main(int argc, char** argv)
{
    using namespace sph;
    return runApplication(argc, argv, applicationUsage,
        {{"dx", "VALUE", "particle spacing [m] (overrides particleSpacing of system/sphSchemes)"},
         {"dict", "FILE", "boundary dictionary (default system/boundaryDict)"},
         {"removeOverlap", "", "delete fluid particles closer than dx/2 to a wall particle"},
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

            const auto dictFile = caseDir / args.getOrDefault("dict", "system/boundaryDict");
            const Dictionary boundaryDict = Dictionary::read(dictFile);

            Info << "Boundary particles from " << dictFile.string() << " with dx = " << dx << " m\n";
            const BoundaryResult boundary = makeBoundary(boundaryDict, caseDir, phases, dx, h, args.found("verbose"));
            if (boundary.nCrossPatchClose > 0)
                warning(std::to_string(boundary.nCrossPatchClose)
                        + " boundary particles are closer than dx/2 to a particle of another patch");

            if (boundary.nBuriedMoved + boundary.nBuriedDropped > 0)
                Info << "Buried candidates (their face looks into another patch's solid, e.g. the foot of an "
                        "obstacle on the floor): " << boundary.nBuriedMoved << " given the nearest exposed wall "
                        "point as foot, " << boundary.nBuriedDropped << " dropped\n";

            // keep the fluid of an existing state file
            const auto stateFile = initialStateFile(caseDir);
            KeptParticles kept = keepParticles(stateFile, true, dx);
            ParticleSet& fluid = kept.particles;
            // fluid seeded inside an obstacle or outside the tank (a water surface drawn
            // over an obstacle): never kept silently (a warning, as for the overlap below)
            std::vector<std::size_t> inSolid;
            for (std::size_t i = 0; i < fluid.size(); ++i)
                if (boundary.solid.contains({fluid.x[i], fluid.y[i]})) inSolid.push_back(i);
            std::vector<std::size_t> close = closerThan(fluid, boundary.walls, 0.5 * dx);
            if (!inSolid.empty())
            {
                if (!args.found("removeOverlap"))
                    warning(stateFile.string() + ": " + std::to_string(inSolid.size())
                            + " fluid particles lie inside a wall's solid (inside a closed obstacle, outside a "
                              "closed tank), the first at (" + shortNumber(fluid.x[inSolid[0]]) + " "
                            + shortNumber(fluid.y[inSolid[0]]) + "): cut the obstacle out of the fluid's "
                              "physical surfaces in the geometry, or rerun with -removeOverlap to delete them");
                close.insert(close.end(), inSolid.begin(), inSolid.end());
                std::sort(close.begin(), close.end());
                close.erase(std::unique(close.begin(), close.end()), close.end());
            }
            if (!close.empty())
            {
                if (args.found("removeOverlap"))
                {
                    std::vector<bool> drop(fluid.size(), false);
                    for (const auto i : close) drop[i] = true;
                    std::vector<std::size_t> keep;
                    for (std::size_t i = 0; i < fluid.size(); ++i)
                        if (!drop[i]) keep.push_back(i);
                    fluid = subset(fluid, keep);
                    Info << "Removed " << close.size()
                         << " fluid particles closer than dx/2 to a wall particle or inside a wall's solid"
                            " (-removeOverlap)\n";
                }
                else
                {
                    warning(std::to_string(close.size())
                            + " fluid particles are closer than dx/2 to a wall particle; "
                              "fix the geometry or rerun with -removeOverlap to delete them");
                }
            }
            StateInfo info = initialStateInfo(caseDir, dx, h, phases.names());
            info.groupNames = boundary.groupNames;
            info.liquidDepth = kept.info.liquidDepth;   // of seedParticles (soundSpeed fromDepth)

            const ParticleSet all = assemble(fluid, boundary.walls);
            std::filesystem::create_directories(stateFile.parent_path());
            writeState(stateFile, all, info);

            Info << '\n';
            boundary.print(Info);
            Info << "\nWrote " << all.size() << " particles (" << fluid.size() << " fluid, " << boundary.walls.size()
                 << " wall/body) to " << stateFile.string() << "\n\nEnd\n";
            return 0;
        });
}
