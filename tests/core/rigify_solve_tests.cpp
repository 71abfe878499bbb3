// Issue 26 on the rig most Blender users animate: Rigify's human, made by Blender in the test
// (LINEA_RIGZOO_DIR, the CTest fixture rigify_rigs). Tagged [rigify][.] like the import tests.
#include "../support/externaltools.h"
#include "character/character.h"
#include "solve/bodylinechoice.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>

using namespace linea;
using namespace linea::test;

namespace {

std::optional<Character> zooRig(const std::string &name)
{
    const std::filesystem::path path = std::filesystem::path(LINEA_RIGZOO_DIR) / name;
    if (!std::filesystem::exists(path)) {
        if (!test::findProgram("blender")) {
            WARN("Blender is not installed: skipping " << name << " (apt-get install blender)");
            return std::nullopt;
        }
        FAIL(path.string() << " is missing: the CTest fixture rigify_rigs makes it");
    }
    auto c = loadCharacter(path.string(), {});
    REQUIRE(c.ok());
    return std::move(c.value());
}

/** The camera of a front view of a character (1280 x 720), as the bench's. */
Camera frontOf(const Character &ch)
{
    const double h = ch.height;
    return lookAt({0, 0.5 * h, 2.4 * h}, {0, 0.5 * h, 0});
}

} // namespace

TEST_CASE("on Rigify's human, an S from the head to a foot on Auto poses the head-to-foot line and leaves "
          "the face on the head",
          "[rigify][.]")
{
    for (const char *file : {"rigify_human.fbx", "rigify_human.glb"}) {
        INFO(file);
        const auto rig = zooRig(file);
        if (!rig)
            return;
        const Character &ch = *rig;
        const Skeleton &sk = ch.skeleton;
        REQUIRE(ch.humanoid);
        const BodyLine *line = ch.findBodyLine("head-left_foot");
        REQUIRE(line);
        // The line ends at the head's own tip, not at a face bone; the face rides with the head.
        CHECK(sk.names[line->joints.front()] == "spine.006");
        CHECK(line->tips[0].joint == sk.find("spine.006"));
        const std::vector<int> riders = lineRiders(sk, *line);
        CHECK(riders.size() > 50);
        const Camera cam = frontOf(ch);
        const Vec3 axis = viewingPlaneAxis(cam);
        // An S: the spine one way, the neck and head back, the left leg out.
        const Pose target = viewPlanePose(sk, axis,
                                          {{"spine.001", 0.15},
                                           {"spine.002", 0.15},
                                           {"spine.003", 0.1},
                                           {"spine.004", -0.2},
                                           {"spine.005", -0.2},
                                           {"spine.006", -0.15},
                                           {"thigh.L", 0.25},
                                           {"shin.L", -0.1}});
        const auto points = drawThrough(linePixels(sk, target, *line, cam, testViewport()), {});
        StrokeSolver solver; // the app's: floor and contacts on
        Pose out;
        auto solved = solver.solve(ch, makeStroke(points, cam, testViewport()), Pose::rest(sk), "", out);
        REQUIRE(solved.ok());
        const std::string chosen = solved->result.bodyLine;
        CHECK(chosen.starts_with("head-"));
        CHECK(chosen.ends_with("_foot"));
        // No face bone turned on the head: each keeps its rest pose.
        for (int r : riders) {
            INFO(sk.names[r]);
            CHECK(out.rotations[r].angularDistance(Quat::Identity()) < 1e-9);
        }
        // Both feet stand on the floor (the lowest joint of each foot within 1 % of the height).
        const auto world = worldPositions(sk, out);
        for (const char *foot : {"foot.L", "foot.R"}) {
            double lowest = 1e30;
            const int f = sk.find(foot);
            for (int j = 0; j < sk.size(); ++j)
                for (int a = j; a >= 0; a = sk.parents[a])
                    if (a == f) {
                        lowest = std::min(lowest, world[j].y());
                        break;
                    }
            INFO(foot << " lowest joint " << lowest);
            CHECK(lowest < 0.02 * ch.height);
            CHECK(lowest > -0.005 * ch.height);
        }
        // The pose lies along the stroke: within 2 % of the line's drawn length on average.
        const auto got = linePixels(sk, out, *ch.findBodyLine(chosen), cam, testViewport());
        double sum = 0, length = 0;
        for (size_t i = 0; i + 1 < points.size(); ++i)
            length += (points[i + 1] - points[i]).norm();
        for (const Vec2 &p : got) {
            double best = 1e30;
            for (const Vec2 &q : points)
                best = std::min(best, (p - q).norm());
            sum += best;
        }
        CHECK(sum / double(got.size()) < 0.02 * length);
    }
}
