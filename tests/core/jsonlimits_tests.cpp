// Depth and size limits of project reading (docs/robustness.md): nesting past the limit is refused
// by both JSON readers with a position, before anything walks the document recursively; a
// 100,000-keyframe project and a 1,000,000-point stroke are read; larger inputs are refused.
#include "anim/sampler.h"
#include "character/character.h"
#include "project/jsonlimits.h"
#include "project/projectdom.h"
#include "project/projectio.h"
#include "project/projectreaderjson.h"
#include "solve/strokehistory.h"
#include "stroke/strokeprep.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace linea;

namespace {

std::string nested(int levels, const std::string &open = "[", const std::string &close = "]",
                   const std::string &inside = "")
{
    std::string s;
    s.reserve(levels * (open.size() + close.size()) + inside.size());
    for (int i = 0; i < levels; ++i)
        s += open;
    s += inside;
    for (int i = 0; i < levels; ++i)
        s += close;
    return s;
}

void checkTooDeep(const std::string &text)
{
    CHECK_FALSE(projectjson::parseFast(text));
    const auto dom = projectdom::parse(text);
    REQUIRE_FALSE(dom.ok());
    CHECK(dom.message().find("nested deeper than 200 levels") != std::string::npos);
    const auto project = parseProject(text);
    REQUIRE_FALSE(project.ok());
    CHECK(project.message() == dom.message());
    CHECK(project.message().find('\n') == std::string::npos);
}

} // namespace

TEST_CASE("100,000 nested arrays or objects, closed or not, are refused with the place they go too deep",
          "[badinput][limits]")
{
    // The crash of issue 16: this parsed, and the message for its wrong type overflowed the stack.
    checkTooDeep(nested(100000));
    checkTooDeep(nested(100000, "{\"a\":", "}", "1"));
    checkTooDeep(nested(100000).substr(0, 100000)); // unterminated
    checkTooDeep(nested(50000, "[{\"k\":", "}]", "null"));
    // Deep inside a field of a real project.
    checkTooDeep("{\"format\": \"linea-project\", \"version\": 1, \"keyframes\": " + nested(100000) + "}");
    const auto where = projectdom::parse("[\n" + nested(300));
    REQUIRE_FALSE(where.ok());
    CHECK(where.message().rfind("parse error at line 2, column 200: ", 0) == 0);
    // Brackets inside strings are not nesting.
    const auto quoted = projectdom::parse("[\"" + std::string(1000, '[') + "\"]");
    CHECK(quoted.ok());
}

TEST_CASE("both JSON readers accept nesting up to the limit and refuse one level more", "[badinput][limits]")
{
    const int limit = jsonlimits::kMaxNesting;
    for (const auto &[open, close, inside] : {std::tuple{"[", "]", ""}, std::tuple{"{\"a\":", "}", "0"}}) {
        const std::string deepest = nested(limit, open, close, inside);
        const auto fast = projectjson::parseFast(deepest);
        const auto reference = projectdom::parse(deepest);
        REQUIRE(fast);
        REQUIRE(reference.ok());
        CHECK(*fast == *reference);
        // Refused as a project for its shape, with a short message: nothing recursed 200 deep.
        const auto project = parseProject(deepest);
        REQUIRE_FALSE(project.ok());
        CHECK(project.message().size() < 200);
        checkTooDeep(nested(limit + 1, open, close, inside));
    }
}

TEST_CASE("a large top-level value of the wrong type is described, not printed", "[badinput][limits]")
{
    std::string many = "[";
    for (int i = 0; i < 1'000'000; ++i)
        many += i ? ",1" : "1";
    many += "]";
    const auto project = parseProject(many);
    REQUIRE_FALSE(project.ok());
    CHECK(project.message() == "expected a JSON object at the top level, got an array of 1000000 items");
}

TEST_CASE("a text of more JSON values than the limit is refused by both readers, having built little",
          "[badinput][limits]")
{
    CHECK(jsonlimits::kMaxValues == 16777216);
    const long long limit = 1000; // the same code as at 16,777,216, faster
    // The outer array is a value too: n numbers in it are n + 1 values.
    auto numbers = [](long long n) {
        std::string s = "[";
        for (long long i = 0; i < n; ++i)
            s += i ? ",0" : "0";
        return s + "]";
    };
    // Every value counts, a point list's pairs and numbers too (the fast reader packs those): the
    // prefix holds 9, the object, keyframes, a keyframe, strokes, a stroke, points, a pair, 1, 2.
    const std::string inProject = R"({"keyframes": [{"strokes": [{"points": [[1,2]]}]}], "a": )";
    for (const std::string &prefix : {std::string(), inProject}) {
        INFO(prefix);
        const long long before = prefix.empty() ? 0 : 9;
        const std::string exact = prefix + numbers(limit - before - 1) + (prefix.empty() ? "" : "}");
        const auto fast = projectjson::parseFast(exact, limit);
        const auto reference = projectdom::parse(exact, limit);
        REQUIRE(fast);
        REQUIRE(reference.ok());
        CHECK(*fast == *reference);
        const std::string over = prefix + numbers(limit - before) + (prefix.empty() ? "" : "}");
        CHECK_FALSE(projectjson::parseFast(over, limit));
        const auto refused = projectdom::parse(over, limit);
        REQUIRE_FALSE(refused.ok());
        CHECK(refused.message().rfind("too large: more than 1000 JSON values", 0) == 0);
    }
}

TEST_CASE("a project file larger than the limit is refused without being read", "[badinput][limits]")
{
    const auto file = std::filesystem::temp_directory_path() / ("linea_huge_" + std::to_string(::getpid()) + ".linea");
    std::ofstream(file) << "{";
    // Sparse: 513 MB long, no disk used, and nothing of it is read.
    std::filesystem::resize_file(file, (513ull << 20));
    const auto p = loadProject(file);
    std::filesystem::remove(file);
    REQUIRE_FALSE(p.ok());
    CHECK(p.message() == file.string() + ": too large: 513 MB; Linea reads project files up to 512 MB");
}

namespace {

Stroke strokeOf(size_t n)
{
    Stroke s;
    s.points.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const double t = double(i) / double(n - 1);
        s.points.emplace_back(640 + 120 * std::sin(3 * t), 150 + 400 * t);
    }
    return s;
}

} // namespace

TEST_CASE("a stroke of 1,000,000 points is read and solved, and one more point is refused", "[badinput][limits]")
{
    Project project;
    project.keyframes.emplace_back();
    project.keyframes[0].strokes.push_back(strokeOf(kMaxStrokePoints));
    const std::string text = serializeProject(project);
    auto read = parseProject(text);
    REQUIRE(read.ok());
    REQUIRE(read->keyframes[0].strokes[0].points.size() == kMaxStrokePoints);
    REQUIRE(solveKeyframes(*read, makeMannequin()).ok());
    CHECK(read->keyframes[0].pose.has_value());

    project.keyframes[0].strokes[0].points.emplace_back(700, 600);
    const auto refused = parseProject(serializeProject(project));
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.message() == "keyframes[0].strokes[0].points: 1000001 points; Linea reads strokes of up to 1000000");
    const auto prepared = prepareStroke(project.keyframes[0].strokes[0].points);
    REQUIRE_FALSE(prepared.ok());
    CHECK(prepared.message() == "stroke has 1000001 points; Linea takes strokes of up to 1000000");
}

TEST_CASE("a project of 100,000 posed keyframes is saved, read, baked and sampled", "[limits]")
{
    const Character mannequin = makeMannequin();
    Project project;
    project.length = 100000;
    project.keyframes.resize(100000);
    for (int k = 0; k < 100000; ++k) {
        Keyframe &key = project.keyframes[k];
        key.frame = k;
        key.interpolation = Interpolation::Linear;
        key.pose = PoseData{};
        key.pose->root = Vec3(0.001 * k, 0.9, 0);
        for (int j : {1, 5, 9}) // a few joints: the keyframe count is what is tested
            key.pose->rotations.emplace(mannequin.skeleton.names[j], Quat(Eigen::AngleAxisd(0.0001 * k, Vec3::UnitY())));
    }
    const std::string text = serializeProject(project);
    INFO(text.size() / 1e6 << " MB");
    const auto read = parseProject(text);
    REQUIRE(read.ok());
    REQUIRE(read->keyframes.size() == 100000);
    const auto baked = bakeProject(mannequin.skeleton, *read);
    REQUIRE(baked.ok());
    CHECK(baked->keyCount() == 100000);
    CHECK(samplePose(*baked, 99999.5).root.x() == Approx(99.999));
    CHECK(samplePose(*baked, 50000.25).root.x() == Approx(50.00025));
}
