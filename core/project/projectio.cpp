// loadProject and saveProject: parseProject / serializeProject plus the file system.
#include "project/projectio.h"

#include "io/atomicfile.h"
#include "project/jsonlimits.h"
#include "project/projectdom.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace linea {

namespace {

// Parses a regular file in place through a populated read-only mapping: for a 35 MB project
// this avoids copying it and taking a page fault per 4 KB of a freshly allocated buffer.
// Returns nullopt when the file cannot be mapped (empty, a pipe, ...), to fall back to reading.
std::optional<Expected<Project>> parseMapped(const std::filesystem::path &path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return std::nullopt;
    struct stat st {};
    void *data = MAP_FAILED;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
        if (Status size = projectdom::checkSize(static_cast<std::uint64_t>(st.st_size)); !size) {
            ::close(fd);
            return Expected<Project>(size.error()); // not mapped, not read
        }
    if (S_ISREG(st.st_mode) && st.st_size > 0)
        data = ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (data == MAP_FAILED)
        return std::nullopt;
    Expected<Project> project = parseProject(std::string_view(static_cast<const char *>(data), st.st_size));
    ::munmap(data, static_cast<size_t>(st.st_size));
    return project;
}

} // namespace

Expected<Project> loadProject(const std::filesystem::path &path)
{
    std::optional<Expected<Project>> project = parseMapped(path);
    if (!project) {
        // At most one byte past the limit: enough for parseProject to refuse it as too large.
        const Expected<std::string> text = readFile(path, jsonlimits::kMaxTextBytes);
        if (!text)
            return text.error(); // already starts with the path
        project = parseProject(*text);
    }
    if (!*project)
        return makeError(path.string() + ": " + project->message());
    return std::move(*project);
}

Status saveProject(const Project &project, const std::filesystem::path &path)
{
    if (Status valid = validateProject(project); !valid)
        return makeError(path.string() + ": not saved: " + valid.message());
    return writeFileAtomically(path, serializeProject(project));
}

} // namespace linea
