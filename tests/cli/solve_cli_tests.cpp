#include "clirunner.h"

#include "character/character.h"
#include "project/projectio.h"
#include "stroke/strokeprep.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace linea;
using linea::test::runCli;

namespace {

// Mean distance from a solved line's projected joints to its stroke polyline, pixels.
double followError(const Character &ch, const Stroke &stroke, const PoseData &poseData)
{
    Pose pose = Pose::rest(ch.skeleton);
    pose.root = poseData.root;
    for (const auto &[name, q] : poseData.rotations)
        if (const int j = ch.skeleton.find(name); j >= 0)
            pose.rotations[j] = q;
    const BodyLine *line = ch.findBodyLine(stroke.result->bodyLine);
    REQUIRE(line);
    const auto world = worldPositions(ch.skeleton, pose);
    double sum = 0;
    for (int j : line->joints)
        sum += distanceToPolyline(projectToPixels(stroke.camera, stroke.viewport, world[j]), stroke.points);
    return sum / line->joints.size();
}

} // namespace

TEST_CASE("linea-cli solve replays a front stroke then a side stroke and each line follows its stroke")
{
    const std::filesystem::path in = std::filesystem::path(LINEA_TEST_DATA_DIR) / "solve" / "front_side.linea";
    const auto out = std::filesystem::temp_directory_path() / "linea_solve_front_side.linea";
    std::filesystem::remove(out);
    const auto run = runCli({"solve", in.string(), "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    auto solved = loadProject(out);
    REQUIRE(solved.ok());
    const Character ch = makeMannequin();
    REQUIRE(solved->keyframes.size() == 1);
    const Keyframe &key = solved->keyframes[0];
    REQUIRE(key.strokes.size() == 2);
    REQUIRE(key.pose);
    REQUIRE(key.basePose);
    for (const Stroke &s : key.strokes)
        REQUIRE(s.result);
    // The last stroke's line follows it in the final pose; the front stroke's line, drawn in the
    // front view, still follows it after the side stroke (only view-plane rotations, §5).
    CHECK(followError(ch, key.strokes[1], *key.pose) < 12.0);
    CHECK(followError(ch, key.strokes[0], *key.pose) < 25.0);
    std::filesystem::remove(out);
}

TEST_CASE("linea-cli solve --trace prints energies and bad input writes nothing")
{
    const std::filesystem::path in = std::filesystem::path(LINEA_TEST_DATA_DIR) / "solve" / "front_side.linea";
    const auto out = std::filesystem::temp_directory_path() / "linea_solve_trace.linea";
    auto run = runCli({"solve", in.string(), "-o", out.string(), "--trace"});
    CHECK(run.exitCode == 0);
    CHECK(run.err.find("energy") != std::string::npos);
    std::filesystem::remove(out);

    const std::filesystem::path bad = std::filesystem::path(LINEA_TEST_DATA_DIR) / "solve" / "one_point.linea";
    run = runCli({"solve", bad.string(), "-o", out.string()});
    CHECK(run.exitCode == 2);
    CHECK(run.err.rfind("error: ", 0) == 0);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(run.err.find("draw a longer line") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));

    run = runCli({"solve", "/nonexistent/x.linea", "-o", out.string()});
    CHECK(run.exitCode == 2);
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK(runCli({"solve", "--help"}).exitCode == 0);
}
