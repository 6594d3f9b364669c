/*---------------------------------------------------------------------------*\
  twoPhaseSph: GmshGeometry

  The named 2D geometry of a case, read through the gmsh API (gmsh >= 4.8):

  - .geo (and the CAD formats gmsh opens: .geo_unrolled .brep .step .stp
    .iges .igs): opened and meshed in 1D only, with Mesh.MeshSizeMax =
    meshSize (the callers pass dx/4, so curved boundaries are approximated
    well below the particle spacing; mesh sizes at points are ignored);
  - .msh: used as it is (its 1D elements, or the boundary edges of its 2D
    elements where a surface's bounding curves carry no elements);
  - anything else meshio reads (.vtk .vtu .obj .stl .ply ...): converted
    first with /usr/bin/python3 + meshio to a temporary gmsh 2.2 .msh
    (override the interpreter with the environment variable SPH_PYTHON).

  What it exposes, by physical name (a physical group without a name is
  reachable as its tag number, "3"):
  - physical surfaces -> closed loops bounding the surface (holes included
    as extra loops; use them with PolygonRegion, even-odd rule);
  - physical curves -> polylines ordered along the curves' direction (a
    closed chain of curves gives one closed polyline; disconnected pieces
    give several polylines).
  A file without any physical group (typical of meshio conversions) exposes
  all its 2D elements as the surface "all", the boundary loops of that
  surface as the curve "boundary" and all its 1D elements, if any, as the
  curve "all".

  A .geo script (and every file it Includes) is scanned first: gmsh's
  commands that run programs or write files (SystemCall,
  NonBlockingSystemCall, OnelabRun, CreateDir, DeleteFile, RenameFile,
  Save, Print, Printf redirected with > or >>) are refused with a
  FatalError naming the file and line, unless allowScriptCommands(true)
  (seedParticles and makeBoundaryParticles -allowGeoCommands): a case from
  someone else must not run code when it is read.

  The geometry must lie in a plane z = const; z is dropped. gmsh is always
  finalised before the constructor returns (the class holds plain data).
  Asking for an unknown name is a FatalError naming the file, the name and
  the available physical names.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Polyline.H"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph
{

class GmshGeometry
{
public:
    //- Load file; meshSize: largest 1D mesh size for CAD input (<= 0: gmsh's
    //  default); verbose: let gmsh print to the terminal
    GmshGeometry(const std::filesystem::path& file, double meshSize, bool verbose = false);

    //- Allow a .geo's commands that run programs or write files (off by default)
    static void allowScriptCommands(bool on);

    const std::filesystem::path& file() const { return file_; }

    std::vector<std::string> surfaceNames() const;
    std::vector<std::string> curveNames() const;
    bool hasSurface(const std::string& name) const { return surfaces_.count(name) > 0; }
    bool hasCurve(const std::string& name) const { return curves_.count(name) > 0; }

    //- Boundary loops of a physical surface (FatalError if unknown)
    const std::vector<Polyline>& surface(const std::string& name) const;
    //- Polylines of a physical curve (FatalError if unknown)
    const std::vector<Polyline>& curve(const std::string& name) const;

private:
    std::filesystem::path file_;
    std::map<std::string, std::vector<Polyline>> surfaces_;
    std::map<std::string, std::vector<Polyline>> curves_;

    void load(const std::filesystem::path& mshOrCad, bool isCad, double meshSize, bool verbose);
    std::string available() const;
};

} // namespace sph
