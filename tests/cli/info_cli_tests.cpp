#include "clirunner.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

using linea::test::runCli;

namespace {

const std::string kData = LINEA_TEST_DATA_DIR;

int lines(const std::string &s)
{
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

} // namespace

TEST_CASE("info prints a JSON summary of the two-keyframe example")
{
    const auto run = runCli({"info", kData + "/two_keyframes.linea"});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.empty());
    const auto j = nlohmann::json::parse(run.out);
    CHECK(j["format"] == "linea-project");
    CHECK(j["version"] == 1);
    CHECK(j["character"] == "builtin:mannequin");
    CHECK(j["fps"] == 24);
    CHECK(j["length"] == 48);
    CHECK(j["floor"] == true);         // the default, for a file written before the field existed
    CHECK(j["shot_camera"].is_null()); // none set
    CHECK(j["keyframe_count"] == 2);
    CHECK(j["stroke_count"] == 2);
    REQUIRE(j["keyframes"].size() == 2);
    CHECK(j["keyframes"][0]["frame"] == 0);
    CHECK(j["keyframes"][1]["frame"] == 24);
    CHECK(j["keyframes"][1]["interpolation"] == "smooth");
    CHECK(j["keyframes"][0]["has_pose"] == false);
    CHECK(j["keyframes"][0]["body_lines"] == nlohmann::json::array({nullptr})); // not solved yet
}

TEST_CASE("info reports poses, base poses and the solved body lines")
{
    const auto run = runCli({"info", kData + "/full.linea"});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    const auto j = nlohmann::json::parse(run.out);
    CHECK(j["character"] == "rigs/personnage_été.bvh");
    CHECK(j["fps"] == 30);
    CHECK(j["keyframe_count"] == 3);
    CHECK(j["stroke_count"] == 2);
    const auto &k0 = j["keyframes"][0];
    CHECK(k0["interpolation"] == "linear");
    CHECK(k0["strokes"] == 2);
    CHECK(k0["has_pose"] == true);
    CHECK(k0["has_base_pose"] == true);
    CHECK(k0["body_lines"] == nlohmann::json::array({"head-left_foot", "left_hand-right_hand"}));
    CHECK(j["keyframes"][1]["has_pose"] == true);
    CHECK(j["keyframes"][1]["has_base_pose"] == false);
    CHECK(j["keyframes"][2]["strokes"] == 0);
    CHECK(j["floor"] == false);
    CHECK(k0["pins"] == nlohmann::json::array({"LeftHand"}));
    CHECK(k0["contacts"] == nlohmann::json::array({"LeftFoot", "RightFoot"}));
    CHECK(j["keyframes"][1]["contacts"].empty());
    CHECK(k0["breakdown"] == false);
    CHECK(j["keyframes"][1]["breakdown"] == true);
    CHECK(k0["replaced_strokes"] == 0);
    CHECK(j["keyframes"][1]["replaced_strokes"] == 1); // a pose pasted mirrored over one stroke
}

TEST_CASE("info prints the shot camera as the file stores it", "[shot]")
{
    const auto run = runCli({"info", kData + "/full.linea"});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    const auto j = nlohmann::json::parse(run.out);
    const auto &shot = j["shot_camera"];
    REQUIRE(shot.is_object());
    CHECK(shot["eye"] == nlohmann::json::array({2.5, 1.25, 3.5}));
    CHECK(shot["target"] == nlohmann::json::array({0, 0.875, 0}));
    CHECK(shot["up"] == nlohmann::json::array({0, 1, 0}));
    CHECK(shot["fov_deg"] == 35);
    CHECK(shot["viewport"] == nlohmann::json::array({1600, 900}));
    // In the file's order: after floor, before the counts.
    CHECK(run.out.find("\"floor\"") < run.out.find("\"shot_camera\""));
    CHECK(run.out.find("\"shot_camera\"") < run.out.find("\"keyframe_count\""));
}

TEST_CASE("info --help prints usage and exits 0")
{
    const auto run = runCli({"info", "--help"});
    CHECK(run.exitCode == 0);
    CHECK(run.out.find("usage: linea-cli info") != std::string::npos);
}

TEST_CASE("info on a missing file is one error line naming it, exit 2, nothing on stdout")
{
    const std::string missing = kData + "/no_such.linea";
    const auto run = runCli({"info", missing});
    CHECK(run.exitCode == 2);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("error: " + missing + ": ", 0) == 0);
    CHECK(lines(run.err) == 1);
}

TEST_CASE("info on an invalid project is one error line naming the field, exit 2")
{
    const std::string bad = kData + "/bad/bad_interpolation.linea";
    const auto run = runCli({"info", bad});
    CHECK(run.exitCode == 2);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("error: " + bad + ": ", 0) == 0);
    CHECK(run.err.find("keyframes[0].interpolation: expected one of smooth, linear, step") !=
          std::string::npos);
    CHECK(lines(run.err) == 1);
    const auto truncated = runCli({"info", kData + "/bad/truncated.linea"});
    CHECK(truncated.exitCode == 2);
    CHECK(truncated.out.empty());
    CHECK(truncated.err.find("line ") != std::string::npos);
    CHECK(lines(truncated.err) == 1);
}

TEST_CASE("info without a file, or with two, or with an unknown option, exits 2")
{
    for (const std::vector<std::string> &args : {std::vector<std::string>{"info"},
                                                 {"info", "a.linea", "b.linea"},
                                                 {"info", "--frobnicate", "a.linea"}}) {
        const auto run = runCli(args);
        CHECK(run.exitCode == 2);
        CHECK(run.out.empty());
        CHECK(run.err.rfind("error: ", 0) == 0);
        CHECK(lines(run.err) == 1);
    }
}
