// Bad input on every reading path (docs/robustness.md): project files, rig files, BVH motion and
// strokes. Each is refused with one line naming the file or field and the problem, or (strokes)
// solved to a finite pose; nothing crashes and nothing on disk changes.
#include "anim/motionimport.h"
#include "character/character.h"
#include "project/projectdom.h"
#include "project/projectio.h"
#include "project/projectreaderjson.h"
#include "solve/strokehistory.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <unistd.h>

using namespace linea;
namespace fs = std::filesystem;

namespace {

const fs::path kData = LINEA_TEST_DATA_DIR;
const fs::path kFuzzCorpus = fs::path(LINEA_SOURCE_DIR) / "tests" / "fuzz" / "corpus";

std::string readText(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path writeTemp(const std::string &name, const std::string &bytes)
{
    const fs::path p = fs::temp_directory_path() / ("linea_badinput_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

std::vector<fs::path> filesIn(const fs::path &dir)
{
    std::vector<fs::path> files;
    for (const auto &e : fs::directory_iterator(dir))
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Garbage that has broken other JSON, BVH and model readers: binary noise, deep nesting,
// an unterminated string, a number too long for any buffer.
std::vector<std::pair<std::string, std::string>> garbage()
{
    std::mt19937 rng(7);
    std::string noise(4096, '\0');
    for (char &c : noise)
        c = static_cast<char>(rng());
    return {{"noise", noise},
            {"deep_arrays", std::string(100000, '[')},
            {"deep_objects", [] {
                 std::string s;
                 for (int i = 0; i < 50000; ++i)
                     s += "{\"a\":";
                 return s;
             }()},
            {"open_string", "{\"format\": \"linea-project" + std::string(10000, 'x')},
            {"long_number", "{\"fps\": 1" + std::string(100000, '0') + "}"},
            {"nul_bytes", std::string(64, '\0')}};
}

bool oneLine(const std::string &message)
{
    return !message.empty() && message.find('\n') == std::string::npos;
}

} // namespace

TEST_CASE("a bad project file is refused naming the file and the problem, and the file is unchanged",
          "[badinput]")
{
    for (const fs::path &file : filesIn(kData / "bad")) {
        INFO(file);
        const std::string before = readText(file);
        const auto p = loadProject(file);
        REQUIRE_FALSE(p.ok());
        CHECK(p.message().rfind(file.string() + ": ", 0) == 0);
        CHECK(oneLine(p.message()));
        CHECK(readText(file) == before);
    }
    for (const auto &[name, bytes] : garbage()) {
        INFO(name);
        const fs::path file = writeTemp(name + ".linea", bytes);
        const auto p = loadProject(file);
        REQUIRE_FALSE(p.ok());
        CHECK(p.message().rfind(file.string() + ": ", 0) == 0);
        CHECK(oneLine(p.message()));
        fs::remove(file);
    }
    const auto dir = loadProject(kData);
    REQUIRE_FALSE(dir.ok());
    CHECK(dir.message().find(kData.string()) == 0);
}

TEST_CASE("the fast project reader and the reference parser agree on every example and seed", "[badinput]")
{
    std::vector<fs::path> files = filesIn(kData / "bad");
    for (const fs::path &f : filesIn(kFuzzCorpus / "project"))
        files.push_back(f);
    files.push_back(kData / "full.linea");
    files.push_back(kData / "two_keyframes.linea");
    int fastOnes = 0;
    for (const fs::path &file : files) {
        INFO(file);
        const std::string text = readText(file);
        const auto fast = projectjson::parseFast(text);
        const auto reference = projectdom::parse(text);
        if (fast) {
            ++fastOnes;
            REQUIRE(reference.ok());
            CHECK(*fast == *reference);
            CHECK(fast->dump() == reference->dump());
        }
    }
    CHECK(fastOnes >= 10); // the well-formed ones really take the fast path
    // Texts the fast path must leave to the reference parser, which accepts or refuses them itself.
    for (const char *text : {"\xEF\xBB\xBF{}", "{\"a\": \"\\u00e9\"}", "{\"a\": 1e999}", "{\"a\": 1e-400}",
                             "[01]", "[1.]", "[-]", "{\"a\": tru}", "{} x", "", "[\"\x01\"]", "[\"\xC0\xAF\"]"})
        CHECK_FALSE(projectjson::parseFast(text));
    // Numbers are typed as nlohmann types them, including 64-bit overflow and "-0".
    const auto numbers = projectjson::parseFast(R"([1, -1, 18446744073709551615, 18446744073709551616, -0, 0.5])");
    REQUIRE(numbers);
    CHECK(*numbers == *projectdom::parse(R"([1, -1, 18446744073709551615, 18446744073709551616, -0, 0.5])"));
    CHECK((*numbers)[2].is_number_unsigned());
    CHECK((*numbers)[3].is_number_float());
    CHECK((*numbers)[4].is_number_integer());
}

TEST_CASE("a bad rig file is refused naming the file, whatever its bytes", "[badinput]")
{
    for (const auto &[name, bytes] : garbage())
        for (const char *ext : {".fbx", ".glb", ".gltf", ".bvh", ".dae", ".x"}) {
            INFO(name << ext);
            const fs::path file = writeTemp(name + ext, bytes);
            const auto c = importCharacter(file);
            CHECK_FALSE(c.ok());
            CHECK(c.message().find(file.string()) != std::string::npos);
            CHECK(oneLine(c.message()));
            fs::remove(file);
        }
    const auto missing = loadCharacter("no_such_rig.fbx", kData);
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.message().find("no_such_rig.fbx") != std::string::npos);
}

TEST_CASE("a bad BVH motion file is refused naming the file and the line", "[badinput]")
{
    const Skeleton &skeleton = makeMannequin().skeleton;
    for (const auto &[name, bytes] : garbage()) {
        INFO(name);
        const fs::path file = writeTemp(name + ".bvh", bytes);
        const auto motion = importBvhMotion(skeleton, file);
        REQUIRE_FALSE(motion.ok());
        CHECK(motion.message().rfind(file.filename().string() + ": BVH line ", 0) == 0);
        CHECK(oneLine(motion.message()));
        fs::remove(file);
    }
    // Every fuzz seed either reads as a clip of finite poses or is refused with a message.
    for (const fs::path &file : filesIn(kFuzzCorpus / "bvh")) {
        INFO(file);
        const auto clip = readBvh(file);
        if (!clip) {
            CHECK(oneLine(clip.message()));
            continue;
        }
        for (const Pose &pose : clip->frames)
            CHECK(pose.isFinite());
    }
}

namespace {

// Solves one stroke on the mannequin: refused with a message, or a finite pose of unit rotations.
void checkStroke(const std::vector<Vec2> &points, const std::string &bodyLine = "auto")
{
    static const Character mannequin = makeMannequin();
    Project project;
    project.keyframes.emplace_back();
    project.keyframes[0].strokes.emplace_back();
    project.keyframes[0].strokes[0].points = points;
    project.keyframes[0].strokes[0].bodyLine = bodyLine;
    const Status status = solveKeyframes(project, mannequin);
    if (!status) {
        CHECK(oneLine(status.message()));
        CHECK(status.message().rfind("keyframes[0].strokes[0]: ", 0) == 0);
        return;
    }
    const auto &pose = project.keyframes[0].pose;
    REQUIRE(pose);
    CHECK(pose->root.allFinite());
    for (const auto &[name, q] : pose->rotations) {
        INFO(name);
        CHECK(q.coeffs().allFinite());
        CHECK(std::abs(q.norm() - 1.0) < 1e-6);
    }
}

std::vector<Vec2> curve(size_t n, double scale = 1.0)
{
    std::vector<Vec2> points;
    for (size_t i = 0; i < n; ++i) {
        const double t = double(i) / std::max<size_t>(1, n - 1);
        points.emplace_back(scale * (640 + 120 * std::sin(3 * t)), scale * (150 + 400 * t));
    }
    return points;
}

} // namespace

TEST_CASE("strokes of 0 to 100,000 points with NaN, infinite, huge and tiny coordinates never crash",
          "[badinput]")
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (size_t n : {0, 1, 2, 3, 60, 1000, 100000}) {
        INFO(n << " points");
        checkStroke(curve(n));
    }
    for (double scale : {1e300, 1e-300, 1e-320, 1e150, 1e-9}) {
        INFO("scaled by " << scale);
        checkStroke(curve(60, scale));
        checkStroke(curve(60, scale), "head-left_foot");
    }
    for (Vec2 bad : {Vec2(nan, 1), Vec2(1, inf), Vec2(-inf, -inf), Vec2(1e308, -1e308)}) {
        INFO(bad.transpose());
        std::vector<Vec2> points = curve(60);
        points[30] = bad;
        checkStroke(points);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pixel(-2000, 4000);
    for (int i = 0; i < 20; ++i) {
        std::vector<Vec2> points(5 + rng() % 200);
        for (Vec2 &p : points)
            p = Vec2(pixel(rng), pixel(rng));
        checkStroke(points);
    }
}

TEST_CASE("a stroke refused for non-finite points says so", "[badinput]")
{
    static const Character mannequin = makeMannequin();
    Project project;
    project.keyframes.emplace_back();
    project.keyframes[0].strokes.emplace_back();
    project.keyframes[0].strokes[0].points = curve(60);
    project.keyframes[0].strokes[0].points[7].x() = std::numeric_limits<double>::quiet_NaN();
    const Status status = solveKeyframes(project, mannequin);
    REQUIRE_FALSE(status.ok());
    CHECK(status.message().find("finite") != std::string::npos);
}

TEST_CASE("a BVH whose Frames: line promises far more frames than the file holds is refused", "[badinput]")
{
    // Found by fuzz_bvh: 66 million frames declared on a 143-byte file made the reader reserve
    // 3 GB before reading a number. It must fail on the missing numbers, having allocated little
    // (the fuzz run's 2.5 GB malloc limit replays this file from tests/fuzz/corpus/bvh).
    const auto clip = parseBvh("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
                               "MOTION\nFrames: 000000000066366212\nFrame Time: 5.1\n");
    REQUIRE_FALSE(clip);
    CHECK(clip.message().find("ends in frame 0 of 66366212") != std::string::npos);
}
