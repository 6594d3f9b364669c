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

//- 0644 less the process's umask (what open(..., 0644) would give; mkstemp
//  makes 0600). The umask is read once (umask() sets it while reading).
mode_t defaultMode()
{
    static const mode_t mode = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return static_cast<mode_t>(0644 & ~mask);
    }();
    return mode;
}

//- fsync a directory (best effort: the rename is done; some file systems
//  refuse a directory fsync, EINVAL)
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
    // a temporary of its own (mkstemp: a new file, O_EXCL, never through a link planted in
    // the case; two writers of the same file cannot take each other's temporary)
    std::string tmpl = temporaryName(file).string() + ".XXXXXX";
    Fd out;
    out.fd = ::mkstemp(tmpl.data());
    if (out.fd < 0)
        throw FatalError(name + ": cannot create a temporary '" + tmpl + "': " + systemReason(errno));
    const fs::path tmp = tmpl;
    ::fcntl(out.fd, F_SETFD, FD_CLOEXEC);
    ::fchmod(out.fd, permissions ? static_cast<mode_t>(*permissions) & 07777 : defaultMode());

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
