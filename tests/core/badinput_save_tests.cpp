// Every way Linea writes a file (project save, BVH, FBX and GLB export) into a missing folder, a
// read-only folder and a full disk: the error names the file and the reason, and the previous
// file is left as it was (docs/robustness.md).
#include "anim/posedata.h"
#include "character/character.h"
#include "io/atomicfile.h"
#include "io/bvhwriter.h"
#include "io/fbxwriter.h"
#include "io/gltfwriter.h"
#include "project/projectio.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace linea;
namespace fs = std::filesystem;

namespace {

struct SaveTarget {
    const char *file; ///< the name written, whose extension picks the format
    std::function<Status(const fs::path &)> save;
};

const Character &mannequin()
{
    static const Character c = makeMannequin();
    return c;
}

std::vector<Pose> threeFrames()
{
    std::vector<Pose> poses(3, Pose::rest(mannequin().skeleton));
    for (int i = 0; i < 3; ++i)
        poses[i].rotations[1] = Quat(Eigen::AngleAxisd(0.2 * i, Vec3::UnitY()));
    return poses;
}

std::vector<SaveTarget> targets()
{
    static const std::vector<Pose> poses = threeFrames();
    // Loaded here, not in the save: the read-only case saves as another user.
    static const Expected<Project> project = loadProject(fs::path(LINEA_TEST_DATA_DIR) / "two_keyframes.linea");
    REQUIRE(project.ok());
    return {
        {"scene.linea", [](const fs::path &p) { return saveProject(*project, p); }},
        {"take.bvh",
         [](const fs::path &p) {
             return writeBvhFile(p, mannequin().skeleton, 3, [](int i, Pose &out) { out = poses[i]; });
         }},
        {"take.fbx", [](const fs::path &p) { return writeFbx({&mannequin(), poses, 24}, p); }},
        {"take.glb", [](const fs::path &p) { return writeGlb({&mannequin(), poses, 24}, p); }},
    };
}

fs::path freshDir(const std::string &name)
{
    const fs::path dir = fs::temp_directory_path() / ("linea_badsave_" + std::to_string(::getpid()) + "_" + name);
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

std::vector<std::string> listing(const fs::path &dir)
{
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Runs f in a forked child (limits and a changed user stay there); returns its exit code.
int inChild(const std::function<int()> &f)
{
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(f());
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// 0: refused with the path and the reason in the message; 1: claimed success; 2: bad message.
int refusedNaming(const Status &st, const fs::path &path, const char *reason)
{
    if (st)
        return 1;
    return st.message().find(path.string()) != std::string::npos &&
                   st.message().find(reason) != std::string::npos
               ? 0
               : 2;
}

} // namespace

TEST_CASE("every save and export into a missing folder names the folder and writes nothing", "[badinput]")
{
    const fs::path dir = freshDir("missing");
    for (const SaveTarget &t : targets()) {
        INFO(t.file);
        const fs::path path = dir / "no" / "such" / t.file;
        CHECK(refusedNaming(t.save(path), path, "No such file or directory") == 0);
        CHECK(listing(dir).empty());
    }
    fs::remove_all(dir);
}

TEST_CASE("every save and export into a read-only folder is refused and keeps the previous file", "[badinput]")
{
    const fs::path dir = freshDir("readonly");
    const bool root = ::geteuid() == 0;
    for (const SaveTarget &t : targets()) {
        INFO(t.file);
        const fs::path path = dir / t.file;
        std::ofstream(path, std::ios::binary) << "the previous file";
        ::chmod(path.c_str(), 0644);
        ::chmod(dir.c_str(), 0555);
        // Permission bits do not stop root: as root the save runs as "nobody" in a child.
        const int code = inChild([&] {
            if (root && (::setgid(65534) != 0 || ::setuid(65534) != 0))
                return 4;
            return refusedNaming(t.save(path), path, "Permission denied");
        });
        ::chmod(dir.c_str(), 0755);
        if (code == 4) {
            WARN("running as root without permission to drop to uid 65534: read-only case skipped");
            break;
        }
        CHECK(code == 0);
        CHECK(readText(path) == "the previous file");
        CHECK(listing(dir) == std::vector<std::string>{t.file});
        fs::remove(path);
    }
    fs::remove_all(dir);
}

TEST_CASE("every save and export on a full disk (file-size limit) keeps the previous file", "[badinput]")
{
    const fs::path dir = freshDir("full");
    for (const SaveTarget &t : targets()) {
        INFO(t.file);
        const fs::path path = dir / t.file;
        std::ofstream(path, std::ios::binary) << "the previous file";
        const int code = inChild([&] {
            std::signal(SIGXFSZ, SIG_IGN); // write() then fails with EFBIG, as on a full disk
            const rlimit limit{512, 512};  // every file written here is larger
            if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
                return 3;
            return refusedNaming(t.save(path), path, "File too large");
        });
        CHECK(code == 0);
        CHECK(readText(path) == "the previous file");
        CHECK(listing(dir) == std::vector<std::string>{t.file});
        fs::remove(path);
    }
    fs::remove_all(dir);
}

TEST_CASE("a save over a previous file that succeeds replaces it whole", "[badinput]")
{
    const fs::path dir = freshDir("ok");
    for (const SaveTarget &t : targets()) {
        INFO(t.file);
        const fs::path path = dir / t.file;
        std::ofstream(path, std::ios::binary) << "the previous file";
        REQUIRE(t.save(path));
        CHECK(fs::file_size(path) > 512); // so the file-size limit above really cuts each one short
        CHECK(listing(dir) == std::vector<std::string>{t.file});
        fs::remove(path);
    }
    fs::remove_all(dir);
}
