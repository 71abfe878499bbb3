#include "io/atomicfile.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace linea;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string &name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("linea_atomic_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string readText(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeText(const fs::path &p, const std::string &text)
{
    std::ofstream(p, std::ios::binary) << text;
}

int entries(const fs::path &dir)
{
    int n = 0;
    for ([[maybe_unused]] const auto &e : fs::directory_iterator(dir))
        ++n;
    return n;
}

bool hasTempFiles(const fs::path &dir)
{
    for (const auto &e : fs::directory_iterator(dir))
        if (isAtomicTempName(e.path()))
            return true;
    return false;
}

// Runs f in a forked child and returns its exit code (or -signal), so that limits and a changed
// user id cannot leak into the test process.
template <typename F> int inChild(F f)
{
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(f());
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

} // namespace

TEST_CASE("an atomic write creates or replaces the file and leaves nothing else behind")
{
    const fs::path dir = freshDir("ok");
    const fs::path target = dir / "scene.linea";
    REQUIRE(writeFileAtomically(target, "first"));
    CHECK(readText(target) == "first");
    ::chmod(target.c_str(), 0640);
    REQUIRE(writeFileAtomically(target, std::string(100000, 'x')));
    CHECK(readText(target) == std::string(100000, 'x'));
    CHECK(entries(dir) == 1);
    struct stat st {
    };
    REQUIRE(::stat(target.c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0640); // a replaced file keeps its permissions
    REQUIRE(writeFileAtomically(target, ""));
    CHECK(fs::file_size(target) == 0);
    fs::remove_all(dir);
}

TEST_CASE("an atomic write through a symbolic link replaces the file it points to")
{
    const fs::path dir = freshDir("link");
    writeText(dir / "real.linea", "old");
    fs::create_symlink("real.linea", dir / "link.linea");
    REQUIRE(writeFileAtomically(dir / "link.linea", "new"));
    CHECK(fs::is_symlink(dir / "link.linea"));
    CHECK(readText(dir / "real.linea") == "new");
    fs::remove_all(dir);
}

TEST_CASE("an atomic write into a missing folder names the path and the reason")
{
    const fs::path dir = freshDir("missing");
    const fs::path target = dir / "no" / "such" / "scene.linea";
    const Status st = writeFileAtomically(target, "data");
    REQUIRE_FALSE(st);
    CHECK(st.message().find(target.string()) == 0);
    CHECK(st.message().find("No such file or directory") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("an atomic write over a folder fails and keeps the folder")
{
    const fs::path dir = freshDir("isdir");
    fs::create_directory(dir / "scene.linea");
    writeText(dir / "scene.linea" / "inside", "keep");
    const Status st = writeFileAtomically(dir / "scene.linea", "data");
    REQUIRE_FALSE(st);
    CHECK(st.message().find("Is a directory") != std::string::npos);
    CHECK(readText(dir / "scene.linea" / "inside") == "keep");
    CHECK_FALSE(hasTempFiles(dir));
    fs::remove_all(dir);
}

TEST_CASE("an atomic write that hits the file-size limit keeps the old file and removes its temp file")
{
    const fs::path dir = freshDir("fsize");
    const fs::path target = dir / "scene.linea";
    writeText(target, "the old project");
    const int code = inChild([&] {
        std::signal(SIGXFSZ, SIG_IGN); // write() then fails with EFBIG, as on a full disk
        rlimit limit{4096, 4096};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
            return 3;
        const Status st = writeFileAtomically(target, std::string(100000, 'n'));
        if (st)
            return 1;
        const bool named = st.message().find(target.string()) == 0 &&
                           st.message().find("File too large") != std::string::npos;
        return named ? 0 : 2;
    });
    CHECK(code == 0); // 1: the write claimed success, 2: the message lacks the path or reason
    CHECK(readText(target) == "the old project");
    CHECK_FALSE(hasTempFiles(dir));
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("an atomic write into a folder the user may not write fails and keeps the old file")
{
    const fs::path dir = freshDir("readonly");
    const fs::path target = dir / "scene.linea";
    writeText(target, "the old project");
    ::chmod(dir.c_str(), 0555);
    ::chmod(target.c_str(), 0644);
    // Permission bits do not stop root, so as root the write runs in a child that has dropped to
    // the "nobody" user first; if that is not allowed here, the case is skipped visibly.
    const bool root = ::geteuid() == 0;
    const int code = inChild([&] {
        if (root && (::setgid(65534) != 0 || ::setuid(65534) != 0))
            return 4;
        const Status st = writeFileAtomically(target, "new");
        if (st)
            return 1;
        return st.message().find("Permission denied") != std::string::npos ? 0 : 2;
    });
    if (code == 4) {
        WARN("running as root without permission to drop to uid 65534: read-only folder case skipped");
    } else {
        CHECK(code == 0);
        CHECK(readText(target) == "the old project");
        CHECK(entries(dir) == 1);
    }
    ::chmod(dir.c_str(), 0755);
    fs::remove_all(dir);
}

TEST_CASE("readFile returns the bytes or an error naming the file")
{
    const fs::path dir = freshDir("read");
    writeText(dir / "a.txt", std::string("a\0b", 3));
    const auto text = readFile(dir / "a.txt");
    REQUIRE(text.ok());
    CHECK(*text == std::string("a\0b", 3));
    const auto missing = readFile(dir / "b.txt");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.message().find((dir / "b.txt").string() + ": ") == 0);
    fs::remove_all(dir);
}
