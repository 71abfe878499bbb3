// The import runs in the linea-import program (core/character/importprocess.h, started by
// core/util/childprocess.h): its answer must cross back unchanged, and its death must come back
// as an error while this process carries on.
#include "character/character.h"
#include "character/characterwire.h"
#include "character/importprocess.h"
#include "util/childprocess.h"

#include "testfiles.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

using namespace linea;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;

void requireSameRig(const Character &a, const Character &b)
{
    CHECK(a.spec == b.spec);
    REQUIRE(a.skeleton.size() == b.skeleton.size());
    CHECK(a.skeleton.names == b.skeleton.names);
    CHECK(a.skeleton.parents == b.skeleton.parents);
    for (int j = 0; j < a.skeleton.size(); ++j) {
        CHECK(a.skeleton.restTranslations[j] == b.skeleton.restTranslations[j]);
        CHECK(a.skeleton.restRotations[j].coeffs() == b.skeleton.restRotations[j].coeffs());
    }
    REQUIRE(a.meshes.size() == b.meshes.size());
    for (size_t m = 0; m < a.meshes.size(); ++m) {
        CHECK(a.meshes[m].name == b.meshes[m].name);
        CHECK(a.meshes[m].closed == b.meshes[m].closed);
        CHECK(a.meshes[m].standIn == b.meshes[m].standIn);
        CHECK(a.meshes[m].positions == b.meshes[m].positions);
        CHECK(a.meshes[m].normals == b.meshes[m].normals);
        CHECK(a.meshes[m].colors == b.meshes[m].colors);
        CHECK(a.meshes[m].joints == b.meshes[m].joints);
        CHECK(a.meshes[m].weights == b.meshes[m].weights);
        CHECK(a.meshes[m].indices == b.meshes[m].indices);
    }
}

Expected<Character> fromMemory(const std::string &path, const std::string &hint)
{
    const std::string bytes = test::slurp(path);
    return importCharacterFromMemory(bytes.data(), bytes.size(), hint);
}

} // namespace

TEST_CASE("an imported rig crosses the process boundary bit for bit", "[import]")
{
    for (const auto &[file, hint] :
         {std::pair{"/FBX/animation_with_skeleton.fbx", "fbx"}, std::pair{"/BVH/01_01.bvh", "bvh"},
          std::pair{"/glTF2/simple_skin/simple_skin.gltf", "gltf"}}) {
        INFO(file);
        const auto inProcess = fromMemory(kModels + file, hint);
        REQUIRE(inProcess.ok());
        const auto decoded = decodeImportResult(encodeImportResult(inProcess));
        REQUIRE(decoded.ok());
        requireSameRig(*inProcess, *decoded);
        // The whole path, child process included, gives what an in-process import gives.
        auto isolated = importCharacter(kModels + file);
        REQUIRE(isolated.ok());
        isolated->spec = inProcess->spec;
        requireSameRig(*inProcess, *isolated);
        CHECK(isolated->humanoid.has_value() == inProcess->humanoid.has_value());
        CHECK(isolated->bodyLines.size() == inProcess->bodyLines.size());
        CHECK(isolated->height == inProcess->height);
    }
    const auto error = decodeImportResult(encodeImportResult(makeError("cannot import 'x': no skeleton")));
    REQUIRE_FALSE(error.ok());
    CHECK(error.message() == "cannot import 'x': no skeleton");
}

TEST_CASE("an answer cut short or altered is an error, never a crash or a huge allocation", "[import]")
{
    const auto rig = fromMemory(kModels + "/FBX/animation_with_skeleton.fbx", "fbx");
    REQUIRE(rig.ok());
    const std::string bytes = encodeImportResult(rig);
    for (size_t length = 0; length < bytes.size(); length += length < 400 ? 1 : 997) {
        INFO(length);
        CHECK_FALSE(decodeImportResult(std::string_view(bytes).substr(0, length)).ok());
    }
    CHECK_FALSE(decodeImportResult(bytes + "x").ok());
    // Every count field set to 2^62: refused before anything that size is allocated.
    std::string altered = bytes;
    for (size_t at = 9; at + 8 <= 400; ++at) {
        std::string copy = altered;
        const std::uint64_t huge = std::uint64_t(1) << 62;
        copy.replace(at, 8, reinterpret_cast<const char *>(&huge), 8);
        const auto decoded = decodeImportResult(copy);
        if (decoded.ok()) // a byte of a name or a coordinate: still a rig of the same shape
            CHECK(decoded->skeleton.size() == rig->skeleton.size());
    }
}

// Ordinary programs stand in for a linea-import that misbehaves.
ChildJobResult runShell(const std::string &script, const ChildJobOptions &options = {})
{
    return runChildProgram("/bin/sh", {"-c", script}, options);
}

TEST_CASE("a child that crashes, hangs or fails is an error here, and this process carries on", "[import]")
{
    const auto fine = runShell("head -c 10000000 /dev/zero"); // > any pipe buffer
    REQUIRE(fine.outcome == ChildOutcome::Finished);
    CHECK(fine.bytes == std::string(10'000'000, '\0'));
    CHECK(fine.peakMemoryMb > 0);

    const auto crashed = runShell("kill -SEGV $$");
    CHECK(crashed.outcome == ChildOutcome::Crashed);
    CHECK(crashed.detail == "signal 11, Segmentation fault");

    const auto threw = runShell("echo partial; exit 3");
    CHECK(threw.outcome == ChildOutcome::Crashed);
    CHECK(threw.detail == "an unexpected exception");
    CHECK(threw.bytes.empty()); // what a failed program wrote is never taken for an answer

    const auto start = std::chrono::steady_clock::now();
    const auto hung = runShell("exec sleep 60", {.timeoutSeconds = 0.5});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(hung.outcome == ChildOutcome::TimedOut);
    CHECK(hung.detail == "0.5 s");
    CHECK(seconds < 30); // killed at the limit, not waited for

    const auto flood = runShell("exec cat /dev/zero", {.maxOutputBytes = 1 << 20});
    CHECK(flood.outcome == ChildOutcome::Crashed);
    CHECK(flood.detail == "more than 1 MB of output");
    CHECK(flood.bytes.empty());

    const auto missing = runChildProgram("/no/such/program", {});
    CHECK(missing.outcome == ChildOutcome::NotStarted);
    CHECK(missing.detail == "/no/such/program: No such file or directory");
}

TEST_CASE("the child gets no descriptor of ours but its output, and default signals", "[import]")
{
    // A descriptor this process opened without O_CLOEXEC (as a library might) stays out of it.
    const int opened = ::open("/dev/null", O_RDONLY);
    const int leaky = ::fcntl(opened, F_DUPFD, 50); // above any the child opens itself
    ::close(opened);
    REQUIRE(leaky >= 50);
    const auto fds = runShell("ls /proc/self/fd");
    ::close(leaky);
    REQUIRE(fds.outcome == ChildOutcome::Finished);
    std::istringstream listed(fds.bytes);
    std::vector<std::string> open;
    for (std::string fd; listed >> fd;)
        open.push_back(fd);
    INFO(fds.bytes);
    // 0, 1, 2 and the one ls opened to list the folder.
    CHECK(open.size() == 4);
    CHECK(std::find(open.begin(), open.end(), std::to_string(leaky)) == open.end());
    // An ignored SIGPIPE here does not leave the child ignoring it.
    const auto old = std::signal(SIGPIPE, SIG_IGN);
    const auto pipe = runShell("kill -PIPE $$");
    std::signal(SIGPIPE, old);
    CHECK(pipe.outcome == ChildOutcome::Crashed);
    CHECK(pipe.detail.rfind("signal 13", 0) == 0);
    CHECK(runShell("read line; echo \"[$line]\"").bytes == "[]\n"); // standard input is empty
}

TEST_CASE("linea-import is found, and a missing one is an error naming it", "[import]")
{
    const std::filesystem::path program = importProgram();
    CHECK(program == LINEA_IMPORT_EXE);
    CHECK(runChildProgram(program, {"--help"}).bytes.rfind("usage: linea-import", 0) == 0);
    CHECK(runChildProgram(program, {}).exitCode == 2);
    // Its answer for a file Assimp refuses is an error message, not a crash.
    const auto refused = runChildProgram(program, {"--", std::string(LINEA_TEST_DATA_DIR) + "/full.linea"});
    REQUIRE(refused.outcome == ChildOutcome::Finished);
    CHECK_FALSE(decodeImportResult(refused.bytes).ok());

    const std::string saved = std::getenv("LINEA_IMPORT");
    ::setenv("LINEA_IMPORT", "/no/such/linea-import", 1);
    const std::string file = kModels + "/BVH/01_01.bvh";
    const auto c = importCharacter(file);
    ::setenv("LINEA_IMPORT", saved.c_str(), 1);
    REQUIRE_FALSE(c.ok());
    CHECK(c.message() == "cannot import '" + file +
                             "': cannot start the import program /no/such/linea-import (/no/such/linea-import: No "
                             "such file or directory); it is installed beside Linea, or named by LINEA_IMPORT");
    CHECK(importCharacter(file).ok());
}

// Made here after Assimp issue #6608: an embedded image whose mimeType has no '/' makes Assimp
// 5.2.5's glTF2 importer dereference strchr(...) + 1 (`assimp info` on it: signal 11).
TEST_CASE("a rig file that crashes Assimp is refused with an error, and this process carries on", "[import]")
{
    const std::string file = std::string(LINEA_TEST_DATA_DIR) + "/rigs/assimp-segfault-embedded-image.gltf";
    const auto c = importCharacter(file);
    REQUIRE_FALSE(c.ok());
    CHECK(c.message().find("cannot import '" + file +
                           "': Assimp crashed reading it (signal 11, Segmentation fault)") == 0);
    CHECK(c.message().find('\n') == std::string::npos);
    const auto viaSpec = loadCharacter("rigs/assimp-segfault-embedded-image.gltf", LINEA_TEST_DATA_DIR);
    REQUIRE_FALSE(viaSpec.ok());
    CHECK(viaSpec.message().find("crashed") != std::string::npos);
    // And the next import in this process works.
    CHECK(importCharacter(kModels + "/BVH/01_01.bvh").ok());
}

TEST_CASE("a cancelled import stops at once and says so", "[import]")
{
    std::atomic<bool> cancel{false};
    std::thread canceller([&cancel] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancel = true;
    });
    const auto start = std::chrono::steady_clock::now();
    const auto stopped = runShell("exec sleep 60", {.cancel = &cancel});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    canceller.join();
    CHECK(stopped.outcome == ChildOutcome::Cancelled);
    CHECK(seconds < 30); // killed when asked, not after the minute the program would take

    // Already cancelled: importCharacter names the file and says cancelled, not crashed.
    const std::string file = kModels + "/BVH/01_01.bvh";
    const auto c = importCharacter(file, {.cancel = &cancel});
    REQUIRE_FALSE(c.ok());
    CHECK(c.message() == "cannot import '" + file + "': cancelled");
}
