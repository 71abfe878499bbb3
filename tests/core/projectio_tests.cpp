#include "project/projectio.h"

#include "io/atomicfile.h"
#include "projectdiff.h"

#include "testfiles.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

using namespace linea;
using linea::test::diffProjects;
namespace fs = std::filesystem;

namespace {

const fs::path kData = LINEA_TEST_DATA_DIR;

Quat turn(double angle, const Vec3 &axis)
{
    return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

Stroke frontStroke()
{
    Stroke s;
    s.points = {{640, 150}, {655.25, 300.125}, {650.1, 450.3}, {641, 620}};
    return s;
}

// Every field set, doubles that are hard to print (1/3, denormals, -0, huge, tiny).
Project everyField()
{
    Project p;
    p.character = "rigs/personnage_été/人物 \"v2\".fbx";
    p.humanoid = {{"head", "Head"}, {"left_hand", "mixamorig:LeftHand"}, {"root", "Hips"}};
    p.fps = 29.97;
    p.length = 300;
    p.floor = false;
    Keyframe a;
    a.frame = 0;
    a.interpolation = Interpolation::Linear;
    Stroke loa = frontStroke();
    loa.points.push_back({1.0 / 3.0, -0.0});
    loa.points.push_back({5e-324, 1.7976931348623157e308});
    loa.points.push_back({1e20, 123456789012345678.0});
    loa.result = StrokeResult{"head-left_foot", false, 0.0123456789, {"RightFoot", "RightToeBase"}};
    loa.pins = {{"mixamorig:LeftHand", Vec3(0.25, 1.0 / 3.0, -0.0)}, {"Head", Vec3(0, 1.7, 1e-300)}};
    Stroke secondary;
    secondary.kind = StrokeKind::Secondary;
    secondary.bodyLine = "left_hand-right_hand";
    secondary.viewport = {1920.5, 1080};
    secondary.camera.eye = {4, 1.2, 0.1};
    secondary.camera.target = {0, 0.9, 0};
    secondary.camera.up = {0, 1, 0.001};
    secondary.camera.fovDeg = 35.5;
    secondary.points = {{100, 200}, {300.5, 210.25}};
    secondary.result = StrokeResult{"left_hand-right_hand", true, 1e-17};
    a.strokes = {loa, secondary};
    a.basePose = PoseData{Vec3(0, 0.95, 0), {}};
    a.pose = PoseData{Vec3(0.1, 0.93, -0.05),
                      {{"Hips", turn(0.1, Vec3(0, 1, 0))},
                       {"Spine", turn(-0.7, Vec3(1, 0.2, 0))},
                       {"mixamorig:LeftHand", turn(2.5, Vec3(0.3, 0.3, 0.9))},
                       {"Tête", Quat::Identity()}}};
    a.pins = {{"LeftFoot", Vec3(0.1, 0.08, 0.02)}};
    a.contacts = {{"LeftFoot", Vec3(0.1, 0.08, 0.02)}, {"RightToeBase", Vec3(-0.1, 0.01, 0.15)}};
    Keyframe b;
    b.frame = 150;
    b.interpolation = Interpolation::Step;
    b.pose = PoseData{Vec3(0, 1, 0), {{"Hips", turn(3.0, Vec3(0, 0, 1))}}};
    Keyframe c;
    c.frame = 200;
    c.interpolation = Interpolation::EaseIn;
    Keyframe d;
    d.frame = 250;
    d.interpolation = Interpolation::EaseOut;
    Keyframe e;
    e.frame = 299;
    e.interpolation = Interpolation::EaseInOut;
    p.keyframes = {a, b, c, d, e};
    return p;
}

fs::path freshDir(const std::string &name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("linea_projectio_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST_CASE("a project with every field survives serialise and parse exactly")
{
    const Project p = everyField();
    REQUIRE(validateProject(p));
    const std::string text = serializeProject(p);
    const auto back = parseProject(text);
    REQUIRE(back.ok());
    CHECK(diffProjects(p, *back) == "");
    CHECK(std::signbit(back->keyframes[0].strokes[0].points[4].y()));
    CHECK(back->keyframes[0].strokes[1].kind == StrokeKind::Secondary);
    CHECK(back->keyframes[0].strokes[1].result->reversed);
    SECTION("and serialising it again gives the same bytes")
    {
        CHECK(serializeProject(*back) == text);
    }
}

TEST_CASE("the file lists fields in the documented order, one point per line")
{
    const std::string text = serializeProject(everyField());
    const char *order[] = {"\"format\"", "\"version\"",   "\"character\"", "\"humanoid\"",      "\"fps\"",
                           "\"length\"", "\"floor\"",     "\"keyframes\"", "\"frame\"",    "\"interpolation\"",
                           "\"strokes\"", "\"kind\"",     "\"body_line\"", "\"viewport\"", "\"camera\"",
                           "\"points\"", "\"pins\"",      "\"result\"",    "\"contacts\"", "\"base_pose\"",
                           "\"pose\"",   "\"pins\"",      "\"contacts\""};
    size_t at = 0;
    for (const char *key : order) {
        INFO(key);
        const size_t next = text.find(key, at);
        REQUIRE(next != std::string::npos);
        at = next;
    }
    CHECK(text.find("\n            [640, 150],\n") != std::string::npos);
    CHECK(text.find("\"viewport\": [1280, 720]") != std::string::npos);
    CHECK(text.find("\n      \"pins\": [\n        {\"joint\": \"LeftFoot\", \"position\": [0.1, 0.08, 0.02]}\n      ],\n") !=
          std::string::npos);
    CHECK(text.find("\"energy\": 0.0123456789, \"contacts\": [\"RightFoot\", \"RightToeBase\"]}") !=
          std::string::npos);
    CHECK(text.find("人物") != std::string::npos); // UTF-8 as is, not \u escapes
}

TEST_CASE("keyframes are sorted by frame, on loading and on writing")
{
    Project p;
    for (int f : {30, 5, 17}) {
        Keyframe k;
        k.frame = f;
        p.keyframes.push_back(k);
    }
    const auto back = parseProject(serializeProject(p));
    REQUIRE(back.ok());
    REQUIRE(back->keyframes.size() == 3);
    CHECK(back->keyframes[0].frame == 5);
    CHECK(back->keyframes[1].frame == 17);
    CHECK(back->keyframes[2].frame == 30);
    const std::string unsorted =
        R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
        "fps": 24, "length": 48, "keyframes": [{"frame": 40}, {"frame": 2}, {"frame": 20}]})";
    const auto loaded = parseProject(unsorted);
    REQUIRE(loaded.ok());
    CHECK(loaded->keyframes[0].frame == 2);
    CHECK(loaded->keyframes[2].frame == 40);
}

TEST_CASE("optional fields take their defaults and unknown fields are ignored")
{
    const std::string text = R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
        "fps": 24, "length": 48, "future_field": {"anything": [1, 2]},
        "keyframes": [{"frame": 3, "colour": "red", "strokes": [{"kind": "line_of_action", "pressure": [0.5],
          "viewport": [800, 600], "camera": {"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0],
          "fov_deg": 40, "near": 0.1}, "points": [[1, 2], [3, 4]]}]}, {"frame": 7}]})";
    const auto p = parseProject(text);
    REQUIRE(p.ok());
    CHECK(p->humanoid.empty());
    CHECK(p->floor);
    REQUIRE(p->keyframes.size() == 2);
    const Keyframe &k = p->keyframes[0];
    CHECK(k.interpolation == Interpolation::Smooth);
    CHECK_FALSE(k.basePose);
    CHECK_FALSE(k.pose);
    CHECK(k.pins.empty());
    CHECK(k.contacts.empty());
    CHECK(k.strokes[0].pins.empty());
    REQUIRE(k.strokes.size() == 1);
    CHECK(k.strokes[0].bodyLine == "auto");
    CHECK_FALSE(k.strokes[0].result);
    CHECK(k.strokes[0].viewport.width == 800);
    CHECK(p->keyframes[1].strokes.empty());
}

TEST_CASE("rotations close to unit are normalised on loading")
{
    const std::string text = R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
        "fps": 24, "length": 48, "keyframes": [{"frame": 0, "pose": {"root": [0, 1, 0],
        "rotations": {"Hips": [0.9995, 0, 0, 0], "Spine": [0.70710678, 0.70710678, 0, 0]}}}]})";
    const auto p = parseProject(text);
    REQUIRE(p.ok());
    const auto &r = p->keyframes[0].pose->rotations;
    CHECK(r.at("Hips").w() == 1.0);
    CHECK(r.at("Spine").norm() == Approx(1.0).epsilon(1e-15));
    SECTION("and a second round trip changes nothing")
    {
        const std::string once = serializeProject(*p);
        const auto again = parseProject(once);
        REQUIRE(again.ok());
        CHECK(serializeProject(*again) == once);
    }
}

TEST_CASE("the example files load, and full.linea is in canonical form")
{
    const auto two = loadProject(kData / "two_keyframes.linea");
    REQUIRE(two.ok());
    CHECK(two->character == "builtin:mannequin");
    REQUIRE(two->keyframes.size() == 2);
    CHECK(two->keyframes[0].frame == 0);
    CHECK(two->keyframes[1].frame == 24);
    const Stroke &front = two->keyframes[0].strokes.at(0);
    const Stroke &side = two->keyframes[1].strokes.at(0);
    CHECK(front.camera.eye == Vec3(0, 1, 4));
    CHECK(side.camera.eye == Vec3(4, 1, 0));
    CHECK(front.viewport.width == 1280);
    CHECK(front.viewport.height == 720);
    CHECK(front.points.front().y() == Approx(150));
    CHECK(front.points.back().y() == Approx(620));

    const fs::path fullPath = kData / "full.linea";
    const auto full = loadProject(fullPath);
    REQUIRE(full.ok());
    CHECK(full->character == "rigs/personnage_été.bvh");
    CHECK(serializeProject(*full) == test::slurp(fullPath));
}

TEST_CASE("every bad example file is refused with a message naming the field")
{
    struct Case {
        const char *file;
        const char *expected;
    };
    const Case cases[] = {
        {"point_not_a_number", "keyframes[2].strokes[0].points[5]: expected a number"},
        {"bad_interpolation", "keyframes[0].interpolation: expected one of smooth, linear, step"},
        {"negative_fps", "fps: expected a positive number"},
        {"missing_frame", "keyframes[1].frame: missing"},
        {"length_is_a_string", "length: expected an integer"},
        {"infinite_number", "keyframes[0].strokes[0].camera.fov_deg: expected a finite number"},
        {"infinite_point", "keyframes[0].strokes[0].points[0]: expected a finite number at [1]"},
        {"nan_token", "line 5, column"},
        {"truncated", "syntax error"},
        {"empty", "line 1, column 1"},
        {"wrong_format", "format: expected \"linea-project\""},
        {"missing_format", "format: missing"},
        {"newer_version", "version 2 is newer than this Linea understands (1); update Linea"},
        {"duplicate_frame", "keyframes[2].frame: 0 is already used by keyframes[0]"},
        {"frame_out_of_range", "keyframes[2].frame: 48 is outside [0, 48)"},
        {"negative_frame", "keyframes[0].frame: -1 is outside [0, 48)"},
        {"zero_viewport", "keyframes[1].strokes[0].viewport: expected a positive [width, height]"},
        {"fov_180", "keyframes[0].strokes[0].camera.fov_deg: expected a number in (0, 180)"},
        {"eye_is_target", "keyframes[0].strokes[0].camera: eye and target are the same point"},
        {"zero_quaternion", "keyframes[1].pose.rotations.Hips: expected a unit quaternion"},
        {"non_unit_quaternion", "keyframes[1].pose.rotations.Hips: expected a unit quaternion"},
        {"empty_character", "character: expected a non-empty string"},
        {"bad_stroke_kind", "keyframes[0].strokes[0].kind: expected one of line_of_action, secondary"},
        {"keyframes_not_array", "keyframes: expected an array"},
        {"top_level_array", "expected a JSON object at the top level"},
        {"pin_twice", "keyframes[0].pins[2].joint: \"LeftHand\" is already held by keyframes[0].pins[0]"},
        {"pin_position_not_finite", "keyframes[0].contacts[0].position: expected a finite number"},
    };
    size_t checked = 0;
    for (const Case &c : cases) {
        const fs::path path = kData / "bad" / (std::string(c.file) + ".linea");
        INFO(path.string());
        REQUIRE(fs::exists(path));
        const auto p = loadProject(path);
        REQUIRE_FALSE(p.ok());
        INFO(p.message());
        CHECK(p.message().rfind(path.string() + ": ", 0) == 0);
        CHECK(p.message().find(c.expected) != std::string::npos);
        CHECK(p.message().find('\n') == std::string::npos);
        ++checked;
    }
    // A new bad file without a row here would be silently untested.
    size_t files = 0;
    for (const auto &e : fs::directory_iterator(kData / "bad"))
        files += e.path().extension() == ".linea";
    CHECK(files == checked);
}

TEST_CASE("a NaN token is a parse error with line and column, not a value")
{
    const auto p = parseProject("{\"format\": \"linea-project\",\n \"fps\": NaN}");
    REQUIRE_FALSE(p.ok());
    CHECK(p.message().find("line 2, column") != std::string::npos);
    CHECK(p.message().find("[json.exception") == std::string::npos);
}

TEST_CASE("other wrong types and missing fields name their field")
{
    const std::string head =
        R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin", )";
    const std::string stroke = R"("kind": "line_of_action", "viewport": [1280, 720],
        "camera": {"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40})";
    struct Case {
        std::string body, expected;
    };
    const Case cases[] = {
        {R"("fps": "24", "length": 48, "keyframes": [])", "fps: expected a number, got \"24\""},
        {R"("fps": 0, "length": 48, "keyframes": [])", "fps: expected a positive number, got 0"},
        {R"("fps": 24, "length": 0, "keyframes": [])", "length: expected a positive integer"},
        {R"("fps": 24, "length": 4.5, "keyframes": [])", "length: expected an integer, got 4.5"},
        {R"("fps": 24, "keyframes": [])", "length: missing"},
        {R"("length": 4, "keyframes": [])", "fps: missing"},
        {R"("fps": 24, "length": 4)", "keyframes: missing"},
        {R"("fps": 24, "length": 4, "humanoid": {"hed": "Head"}, "keyframes": [])",
         "humanoid.hed: expected one of"},
        {R"("fps": 24, "length": 4, "humanoid": {"head": 3}, "keyframes": [])",
         "humanoid.head: expected a string"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke + "}]}]",
         "keyframes[0].strokes[0].points: missing"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "points": [[1, 2], [3]]}]}])",
         "keyframes[0].strokes[0].points[1]: expected a number pair [x, y], got [3]"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "points": [], "result": {"body_line": "head-left_foot", "reversed": 0, "energy": 1}}]}])",
         "keyframes[0].strokes[0].result.reversed: expected true or false"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{"kind": "secondary",
             "viewport": [1, 1], "camera": {"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1], "fov_deg": 40},
             "points": []}]}])",
         "keyframes[0].strokes[0].camera.up: expected a number triple"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{"kind": "secondary",
             "viewport": [1, 1], "camera": {"eye": [0, 5, 0], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40},
             "points": []}]}])",
         "keyframes[0].strokes[0].camera.up: parallel to the viewing direction"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "body_line": "", "points": []}]}])",
         "keyframes[0].strokes[0].body_line: expected \"auto\" or a body-line id"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 1, "base_pose": {"rotations": {}}}])",
         "keyframes[0].base_pose.root: missing"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 1, "pose": {"root": [0, 0, 0],
             "rotations": {"mixamorig:Hips": [1, 0, 0]}}}])",
         "keyframes[0].pose.rotations[\"mixamorig:Hips\"]: expected a quaternion [w, x, y, z]"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": "1"}])",
         "keyframes[0].frame: expected an integer"},
        {R"("fps": 24, "length": 4, "keyframes": [3])", "keyframes[0]: expected an object"},
        {R"("fps": 24, "length": 18446744073709551615, "keyframes": [])", "length: expected an integer"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": -3000000000}])",
         "keyframes[0].frame: expected an integer"},
        {R"("fps": 1e400, "length": 4, "keyframes": []})",
         "fps: expected a finite number (1e400 does not fit"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "pose": {"root": [0, -1e999, 0]}}]})",
         "keyframes[0].pose.root: expected a finite number at [1]"},
        {R"("fps": 24, "length": 4, "floor": "yes", "keyframes": [])", "floor: expected true or false"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "pins": {"joint": "Head"}}])",
         "keyframes[0].pins: expected an array"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "pins": [{"position": [0, 1, 0]}]}])",
         "keyframes[0].pins[0].joint: missing"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "pins": [{"joint": "Head", "position": [0, 1]}]}])",
         "keyframes[0].pins[0].position: expected a number triple [x, y, z], got [0,1]"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "pins": [{"joint": "", "position": [0, 1, 0]}]}])",
         "keyframes[0].pins[0].joint: expected a joint name"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "contacts": [{"joint": "LeftFoot",
             "position": [0, 0, 0]}, {"joint": "LeftFoot", "position": [0, 0.1, 0]}]}])",
         "keyframes[0].contacts[1].joint: \"LeftFoot\" is already held by keyframes[0].contacts[0]"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "contacts": [{"joint": 7, "position": [0, 0, 0]}]}])",
         "keyframes[0].contacts[0].joint: expected a string, got 7"},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "points": [], "pins": [{"joint": "Head", "position": [0, "up", 0]}]}]}])",
         "keyframes[0].strokes[0].pins[0].position: expected a number at [1], got \"up\""},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "points": [], "result": {"body_line": "head-left_foot", "reversed": false, "energy": 1,
             "contacts": "RightFoot"}}]}])",
         "keyframes[0].strokes[0].result.contacts: expected an array, got \"RightFoot\""},
        {R"("fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{)" + stroke +
             R"(, "points": [], "result": {"body_line": "head-left_foot", "reversed": false, "energy": 1,
             "contacts": ["RightFoot", ""]}}]}])",
         "keyframes[0].strokes[0].result.contacts[1]: expected a joint name"},
    };
    for (const Case &c : cases) {
        const std::string text = c.body.rfind("\"format\"", 0) == 0 ? c.body : head + c.body + "}";
        INFO(text);
        const auto p = parseProject(text);
        REQUIRE_FALSE(p.ok());
        INFO(p.message());
        CHECK(p.message().find(c.expected) != std::string::npos);
    }
    const auto noChar = parseProject(R"({"format": "linea-project", "version": 1, "fps": 24, "length": 4,
        "keyframes": []})");
    REQUIRE_FALSE(noChar.ok());
    CHECK(noChar.message() == "character: missing");
    const auto oldVersion = parseProject(R"({"format": "linea-project", "version": 0})");
    REQUIRE_FALSE(oldVersion.ok());
    CHECK(oldVersion.message().find("version: expected 1") == 0);
}

TEST_CASE("loading a missing file names it and the reason")
{
    const fs::path missing = kData / "no_such_project.linea";
    const auto p = loadProject(missing);
    REQUIRE_FALSE(p.ok());
    CHECK(p.message().rfind(missing.string() + ": ", 0) == 0);
    CHECK(p.message().find("No such file or directory") != std::string::npos);
    const auto dir = loadProject(kData);
    REQUIRE_FALSE(dir.ok());
    CHECK(dir.message().find("Is a directory") != std::string::npos);
}

TEST_CASE("saveProject writes a file that loads back, and refuses an invalid project")
{
    const fs::path dir = freshDir("save");
    const fs::path path = dir / "scene.linea";
    const Project p = everyField();
    REQUIRE(saveProject(p, path));
    const auto back = loadProject(path);
    REQUIRE(back.ok());
    CHECK(diffProjects(p, *back) == "");

    Project broken = p;
    broken.keyframes[1].strokes.push_back(frontStroke());
    broken.keyframes[1].strokes[0].camera.fovDeg = 0;
    const Status st = saveProject(broken, path);
    REQUIRE_FALSE(st);
    CHECK(st.message().find("keyframes[1].strokes[0].camera.fov_deg") != std::string::npos);
    CHECK(test::slurp(path) == serializeProject(p));
    fs::remove_all(dir);
}

TEST_CASE("2,000 keyframes of 5 strokes of 60 points save and load back in under 200 MB", "[perf]")
{
    Project p;
    p.length = 2000;
    std::uint64_t seed = 42;
    auto next = [&seed] { // a fixed LCG: full-precision doubles, the worst case for printing
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(seed >> 11) / static_cast<double>(1ull << 53);
    };
    p.keyframes.resize(2000);
    for (int k = 0; k < 2000; ++k) {
        p.keyframes[k].frame = k;
        p.keyframes[k].strokes.resize(5, frontStroke());
        for (Stroke &s : p.keyframes[k].strokes) {
            s.points.resize(60);
            for (Vec2 &pt : s.points)
                pt = Vec2(next() * 1280, next() * 720);
            s.result = StrokeResult{"head-left_foot", false, next()};
        }
        p.keyframes[k].pose = PoseData{Vec3(0, 1, 0), {{"Hips", turn(next(), Vec3(0, 1, 0))}}};
    }
    const fs::path dir = freshDir("perf");
    const fs::path path = dir / "big.linea";
    // Times are reported, not checked (a loaded machine measures its neighbours): the bench
    // quotes them (linea-cli bench: project_load_ms_2000, project_save_ms_2000).
    using Clock = std::chrono::steady_clock;
    auto cpuMs = [] {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
    };
    const auto t0 = Clock::now();
    const double c0 = cpuMs();
    REQUIRE(saveProject(p, path));
    const auto t1 = Clock::now();
    const double c1 = cpuMs();
    const auto back = loadProject(path);
    const auto t2 = Clock::now();
    const double c2 = cpuMs();
    REQUIRE(back.ok());
    CHECK(diffProjects(p, *back) == "");
    const double saveMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double loadMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peakMb = usage.ru_maxrss / 1024.0;
    WARN("2000x5x60: file " << fs::file_size(path) / 1e6 << " MB; save " << saveMs << " ms wall, " << c1 - c0
                            << " ms CPU; load " << loadMs << " ms wall, " << c2 - c1
                            << " ms CPU; process peak " << peakMb << " MB");
    // Speed is the bench's (linea-cli bench: project_load_ms_2000, ...); memory is bounded here.
    CHECK(peakMb < 200);
    fs::remove_all(dir);
}

TEST_CASE("point lists of the wrong shape are reported at the point, whatever came before")
{
    const std::string head = R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
        "fps": 24, "length": 4, "keyframes": [{"frame": 0, "strokes": [{"kind": "line_of_action",
        "viewport": [1280, 720], "camera": {"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0],
        "fov_deg": 40}, "points": )";
    const std::string tail = "}]}]}";
    struct Case {
        const char *points, *expected;
    };
    const Case cases[] = {
        {"[[1, 2], [3, 4, 5]]",
         "keyframes[0].strokes[0].points[1]: expected a number pair [x, y], got [3,4,5]"},
        {"[[1, 2], \"x\"]", "keyframes[0].strokes[0].points[1]: expected a number pair [x, y], got \"x\""},
        {"[[1, 2], [3, [4]]]", "keyframes[0].strokes[0].points[1]: expected a number at [1], got [4]"},
        {"[[1.5, 2], [3, 4], [5, null]]",
         "keyframes[0].strokes[0].points[2]: expected a number at [1], got null"},
        {"[[1, 2], {\"x\": 1}]",
         "keyframes[0].strokes[0].points[1]: expected a number pair [x, y], got {\"x\":1}"},
        {"[7]", "keyframes[0].strokes[0].points[0]: expected a number pair [x, y], got 7"},
        {"[[1, 2], []]", "keyframes[0].strokes[0].points[1]: expected a number pair [x, y], got []"},
        {"5", "keyframes[0].strokes[0].points: expected an array, got 5"},
        {"[[1, 2], [3, true]]", "keyframes[0].strokes[0].points[1]: expected a number at [1], got true"},
    };
    for (const Case &c : cases) {
        const auto p = parseProject(head + c.points + tail);
        INFO(c.points);
        REQUIRE_FALSE(p.ok());
        CHECK(p.message() == c.expected);
    }
    const auto good = parseProject(head + "[[1, 2], [-0.0, 3e2], [4.25, -5]]" + tail);
    REQUIRE(good.ok());
    const auto &pts = good->keyframes[0].strokes[0].points;
    REQUIRE(pts.size() == 3);
    CHECK(pts[1] == Vec2(0, 300));
    CHECK(std::signbit(pts[1].x()));
    CHECK(pts[2] == Vec2(4.25, -5));
}
