#include "AtomicFile.H"

#include "Error.H"

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sph
{
namespace fs = std::filesystem;

namespace
{

std::string systemReason(int err)
{
    std::string why = std::strerror(err);
    if (err == ENOSPC || err == EDQUOT) why += " (disk full?)";
    else if (err == EFBIG) why += " (file size limit: ulimit -f?)";
    return why;
}

//- Closes a descriptor on scope exit unless released
struct Fd
{
    int fd = -1;
    ~Fd() { if (fd >= 0) ::close(fd); }
};

//- fsync a directory; some file systems refuse it (EINVAL): not an error
void syncDirectory(const fs::path& dir)
{
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

} // namespace


fs::path temporaryName(const fs::path& file)
{
    fs::path t = file;
    t += ".tmp";
    return t;
}


void writeFileAtomically(const fs::path& file, const void* data, std::size_t n, const std::string& shownAs,
                         std::optional<fs::perms> permissions)
{
    const std::string name = shownAs.empty() ? file.string() : shownAs;
    const fs::path tmp = temporaryName(file);
    // A leftover temporary (a killed run) or a link planted in the case:
    // removed, never followed.
    if (::unlink(tmp.c_str()) != 0 && errno != ENOENT)
        throw FatalError(name + ": cannot remove the old temporary '" + tmp.string()
                         + "': " + systemReason(errno));
    Fd out;
    out.fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (out.fd < 0)
        throw FatalError(name + ": cannot create '" + tmp.string() + "': " + systemReason(errno));
    if (permissions) ::fchmod(out.fd, static_cast<mode_t>(*permissions) & 07777);

    auto failed = [&](const std::string& what, int err) {
        ::close(out.fd);
        out.fd = -1;
        ::unlink(tmp.c_str());
        throw FatalError(name + ": " + what + " '" + tmp.string() + "' failed: " + systemReason(err));
    };
    const char* p = static_cast<const char*>(data);
    std::size_t left = n;
    while (left > 0)
    {
        const ssize_t w = ::write(out.fd, p, left);
        if (w < 0)
        {
            if (errno == EINTR) continue;
            failed("writing", errno);
        }
        if (w == 0) failed("writing", ENOSPC);
        p += w;
        left -= static_cast<std::size_t>(w);
    }
    if (::fsync(out.fd) != 0 && errno != EINVAL) failed("syncing", errno);
    const int fd = out.fd;
    out.fd = -1;
    if (::close(fd) != 0)
    {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw FatalError(name + ": closing '" + tmp.string() + "' failed: " + systemReason(err));
    }
    renameOver(tmp, file);
}


void syncFile(const fs::path& file, const fs::path& shownAs)
{
    const fs::path& name = shownAs.empty() ? file : shownAs;
    Fd f;
    f.fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (f.fd < 0) throw FatalError(name.string() + ": cannot open '" + file.string() + "': " + systemReason(errno));
    if (::fsync(f.fd) != 0 && errno != EINVAL)
        throw FatalError(name.string() + ": syncing '" + file.string() + "' failed: " + systemReason(errno));
}


void renameOver(const fs::path& tmp, const fs::path& file)
{
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec)
    {
        std::error_code ec2;
        fs::remove(tmp, ec2);
        throw FatalError(file.string() + ": cannot rename '" + tmp.string() + "' to it: " + ec.message());
    }
    syncDirectory(file.parent_path());
}

} // namespace sph
