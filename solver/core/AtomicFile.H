/*---------------------------------------------------------------------------*\
  twoPhaseSph: AtomicFile

  Writing a file so that a reader never sees a torn one and a failed write
  is an error, not a crash:

  - writeFileAtomically(file, bytes): the bytes go to a new temporary
    "<file>.tmp.XXXXXX" (mkstemp: created with O_EXCL, so a link planted in
    a case cannot redirect the write outside it, and two writers of one
    file never share a temporary), are fsync'ed, and the temporary is
    renamed over <file>; the directory is fsync'ed after the rename (best
    effort), so the new name survives a power cut. The file gets 0644 less
    the umask, or the permissions given. A short write (disk full: ENOSPC, a file size
    limit: EFBIG, a read-only directory: EROFS/EACCES) is a FatalError naming
    the file and the system's reason, and removes the temporary: the old
    <file>, if any, stays as it was.
  - syncFile(file): fsync an already written file (the VTK writer's
    temporary) before it is renamed; a FatalError if that fails.
  - renameOver(tmp, file): the rename with the same error text and cleanup,
    then the directory's fsync.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace sph
{

//- "<file>.tmp"
std::filesystem::path temporaryName(const std::filesystem::path& file);

//- Write n bytes atomically to file (see above). With a shown name, errors
//  name that instead of the path; with permissions, the new file gets them
//  (an edited file keeps its own), otherwise 0644 less the umask.
void writeFileAtomically(const std::filesystem::path& file, const void* data, std::size_t n,
                         const std::string& shownAs = {},
                         std::optional<std::filesystem::perms> permissions = std::nullopt);

//- fsync a written file; FatalError naming shownAs (default: file) on failure
void syncFile(const std::filesystem::path& file, const std::filesystem::path& shownAs = {});

//- Rename tmp over file (tmp removed on failure), then fsync the directory
void renameOver(const std::filesystem::path& tmp, const std::filesystem::path& file);

} // namespace sph
