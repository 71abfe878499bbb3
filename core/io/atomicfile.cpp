#include "io/atomicfile.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace linea {

namespace {

constexpr std::string_view kTempMarker = ".linea-tmp-";

std::string reason(int err)
{
    return std::strerror(err);
}

std::string quoted(const std::filesystem::path &p)
{
    return p.string();
}

std::filesystem::path folderOf(const std::filesystem::path &target)
{
    const auto parent = target.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// Hidden, beside the target, unique per process and call, so concurrent saves never collide.
std::filesystem::path tempNameFor(const std::filesystem::path &target, unsigned attempt)
{
    static std::atomic<unsigned> counter{0};
    // Capped so the temporary name stays under NAME_MAX even for a very long file name.
    const std::string name = "." + target.filename().string().substr(0, 200) + std::string(kTempMarker) +
                             std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                             std::to_string(attempt);
    return folderOf(target) / name;
}

bool writeAll(int fd, std::string_view data, int &err)
{
    const char *p = data.data();
    size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            err = errno;
            return false;
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

// Makes the rename itself durable. Some file systems cannot fsync a folder (EINVAL): that is
// not a failure of the save.
int syncFolder(const std::filesystem::path &folder)
{
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return errno;
    int err = 0;
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS)
        err = errno;
    ::close(fd);
    return err;
}

int openTemp(const std::filesystem::path &target, std::filesystem::path &tempPath)
{
    for (unsigned attempt = 0; attempt < 100; ++attempt) {
        tempPath = tempNameFor(target, attempt);
        const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}

// Writes, flushes and closes fd; returns 0 or the errno of the step it names.
int fillTemp(int fd, std::string_view data, const struct stat *keepMode, std::string &step)
{
    int err = 0;
    if (keepMode && ::fchmod(fd, keepMode->st_mode & 07777) != 0) {
        err = errno;
        step = "cannot copy the old file's permissions";
    } else if (!writeAll(fd, data, err)) {
        step = "cannot write";
    } else if (::fsync(fd) != 0) {
        err = errno;
        step = "cannot flush to disk";
    }
    if (::close(fd) != 0 && err == 0) {
        err = errno;
        step = "cannot close";
    }
    return err;
}

Error failure(const std::filesystem::path &target, const std::string &step, int err)
{
    return makeError(quoted(target) + ": cannot save: " + step + ": " + reason(err));
}

} // namespace

Status writeFileAtomically(const std::filesystem::path &requested, std::string_view data)
{
    // Saving through a symbolic link replaces the file it points to, not the link.
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::is_symlink(requested, ec)
                                             ? std::filesystem::weakly_canonical(requested, ec)
                                             : requested;
    struct stat existing {
    };
    const bool replacing = ::stat(target.c_str(), &existing) == 0;
    if (replacing && S_ISDIR(existing.st_mode))
        return makeError(quoted(target) + ": cannot save over a folder: " + reason(EISDIR));

    std::filesystem::path tempPath;
    const int fd = openTemp(target, tempPath);
    if (fd < 0)
        return failure(target, "cannot create a file in " + quoted(folderOf(target)), errno);

    std::string step;
    int err = fillTemp(fd, data, replacing ? &existing : nullptr, step);
    if (err == 0 && ::rename(tempPath.c_str(), target.c_str()) != 0) {
        err = errno;
        step = "cannot replace the file";
    }
    if (err != 0) {
        ::unlink(tempPath.c_str());
        return failure(target, step, err);
    }
    if (const int syncErr = syncFolder(folderOf(target)); syncErr != 0)
        return failure(target, "written, but cannot flush its folder", syncErr);
    return {};
}

Expected<std::string> readFile(const std::filesystem::path &path, std::size_t maxBytes)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return makeError(quoted(path) + ": cannot open: " + reason(errno));
    struct stat st {
    };
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        return makeError(quoted(path) + ": cannot open: " + reason(EISDIR));
    }
    std::string data;
    if (st.st_size > 0)
        data.reserve(std::min(static_cast<size_t>(st.st_size), maxBytes + 1));
    char buffer[1 << 16];
    while (data.size() <= maxBytes) {
        const ssize_t n = ::read(fd, buffer, std::min(sizeof buffer, maxBytes + 1 - data.size()));
        if (n == 0)
            break;
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const int err = errno;
            ::close(fd);
            return makeError(quoted(path) + ": cannot read: " + reason(err));
        }
        data.append(buffer, static_cast<size_t>(n));
    }
    ::close(fd);
    return data;
}

bool isAtomicTempName(const std::filesystem::path &path)
{
    return path.filename().string().find(kTempMarker) != std::string::npos;
}

} // namespace linea
