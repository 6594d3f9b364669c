/*---------------------------------------------------------------------------*\
  twoPhaseSph: GeoScriptCheck

  A gmsh .geo script is a program: gmsh's SystemCall, NonBlockingSystemCall
  and OnelabRun run other programs, CreateDir, DeleteFile, RenameFile, Save,
  Print and Printf redirected with > or >> write files. A case from someone
  else must not do that when seedParticles or makeBoundaryParticles read it,
  so GmshGeometry scans a .geo and every file it Includes (relative to the
  including file, 20 deep at most) before gmsh sees it: the first such
  command is a FatalError naming the file and line, unless the user allows
  them (-allowGeoCommands). Comments and strings are skipped; an Include
  whose name is computed (StrCat) is not followed.
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>

namespace sph
{

//- FatalError at the first command of the script (or of a file it Includes)
//  that runs a program or writes a file
void checkGeoScript(const std::filesystem::path& file, int depth = 0);

} // namespace sph
