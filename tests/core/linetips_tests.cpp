// Line ends (issue 26): a body line ends at its extremity's own tip, and what the extremity
// carries (a face rig, eyes, fingers, toes) rides with it: no stroke on the line bends it.
#include "character/character.h"
#include "solve/bodylinechoice.h"
#include "solvetestutil.h"
#include "view/canvasoverlay.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace linea;
using namespace linea::test;

namespace {

std::vector<std::string> names(const Skeleton &s, const std::vector<int> &joints)
{
    std::vector<std::string> out;
    for (int j : joints)
        out.push_back(s.names[j]);
    return out;
}

/** The mannequin with a face rig and eyes on the head, and five three-bone fingers on the left hand. */
Character detailedMannequin()
{
    Character c = makeMannequin();
    Skeleton &s = c.skeleton;
    const int head = s.find("Head"), hand = s.find("LeftHand");
    const int face = s.addJoint("face", head, {0, 0.02, 0.04});
    for (const char *side : {"L", "R"}) {
        const double x = side[0] == 'L' ? 0.035 : -0.035;
        s.addJoint(std::string("eye.") + side, face, {x, 0.06, 0.06});
        const int brow = s.addJoint(std::string("brow.") + side, face, {x, 0.09, 0.07});
        s.addJoint(std::string("brow.") + side + ".001", brow, {x * 0.8, 0.02, 0.0});
    }
    const int jaw = s.addJoint("jaw", face, {0, -0.03, 0.03});
    s.addJoint("chin", jaw, {0, -0.03, 0.05});
    s.addJoint("forehead", face, {0, 0.15, 0.06});
    // The hand's end site becomes its fingers: a fan along the forearm's direction.
    const double k = std::sqrt(0.5);
    for (int f = 0; f < 5; ++f) {
        const double spread = 0.02 * (f - 2);
        int j = s.addJoint("finger" + std::to_string(f) + ".01", hand, {0.05 * k, -0.05 * k, spread});
        j = s.addJoint("finger" + std::to_string(f) + ".02", j, {0.04 * k, -0.04 * k, 0});
        s.addJoint("finger" + std::to_string(f) + ".03", j, {0.03 * k, -0.03 * k, 0});
    }
    c.meshes.clear();
    REQUIRE(finishCharacter(c).ok());
    return c;
}

} // namespace

TEST_CASE("a head carrying a face rig and a hand carrying fingers end at their own tips")
{
    const Character c = detailedMannequin();
    const Skeleton &s = c.skeleton;
    REQUIRE(c.humanoid);
    CHECK(s.names[c.humanoid->joint(Extremity::Head)] == "Head");
    CHECK(s.names[c.humanoid->joint(Extremity::LeftHand)] == "LeftHand");
    const BodyLine *line = c.findBodyLine("head-left_hand");
    REQUIRE(line);
    CHECK(names(s, line->joints).front() == "Head");
    CHECK(names(s, line->joints).back() == "LeftHand");
    const auto rest = restWorldTransforms(s);
    const auto points = linePoints(*line, rest);
    // The head's tip continues the neck up to the highest thing the head carries (its old end site).
    CHECK((points.front() - rest[s.find("HeadTop_End")].translation).norm() < 1e-9);
    // The hand's tip continues the forearm as far as the fingers reach along it.
    const Vec3 wrist = rest[s.find("LeftHand")].translation;
    const Vec3 along = (wrist - rest[s.find("LeftForeArm")].translation).normalized();
    CHECK((points.back() - wrist).normalized().dot(along) == Approx(1.0).margin(1e-9));
    CHECK((points.back() - wrist).norm() == Approx(0.18).margin(0.02));
    const auto riders = names(s, lineRiders(s, *line));
    for (const char *j :
         {"face", "eye.L", "brow.R.001", "chin", "finger2.03", "HeadTop_End", "LeftHand_End"}) {
        INFO(j);
        CHECK(std::count(riders.begin(), riders.end(), std::string(j)) == 1);
    }
}

TEST_CASE("a stroke on a line whose ends carry a face rig and fingers poses the line as on the plain "
          "mannequin and bends none of them",
          "[solver]")
{
    const Character plain = makeMannequin(), detailed = detailedMannequin();
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    // The detailed line's tips stand where the plain line's end sites do: the same line.
    const Pose target = viewPlanePose(plain.skeleton, axis,
                                      {{"Spine", 0.2},
                                       {"Spine1", 0.25},
                                       {"Neck", 0.2},
                                       {"Head", 0.3},
                                       {"LeftShoulder", 0.1},
                                       {"LeftArm", 0.7},
                                       {"LeftForeArm", 0.4},
                                       {"LeftHand", 0.5}});
    const auto points = drawThrough(
        linePixels(plain.skeleton, target, *plain.findBodyLine("head-left_hand"), cam, testViewport()), {});
    StrokeSolver solver(lineOnly());
    Pose fromPlain, fromDetailed;
    for (const char *line : {"head-left_hand", "auto"}) {
        INFO(line);
        auto a = solver.solve(plain, makeStroke(points, cam, testViewport(), line),
                              Pose::rest(plain.skeleton), "", fromPlain);
        auto b = solver.solve(detailed, makeStroke(points, cam, testViewport(), line),
                              Pose::rest(detailed.skeleton), "", fromDetailed);
        REQUIRE(a.ok());
        REQUIRE(b.ok());
        CHECK(b->result.bodyLine == "head-left_hand");
        CHECK(b->result.bodyLine == a->result.bodyLine);
        const auto wa = worldPositions(plain.skeleton, fromPlain),
                   wb = worldPositions(detailed.skeleton, fromDetailed);
        double worst = 0;
        for (int j = 0; j < plain.skeleton.size(); ++j)
            worst = std::max(worst, (wa[j] - wb[detailed.skeleton.find(plain.skeleton.names[j])]).norm());
        CHECK(worst < 1e-6 * plain.height);
        // Every joint the head and the hand carry kept its local rotation.
        const Skeleton &s = detailed.skeleton;
        for (int r : lineRiders(s, *detailed.findBodyLine("head-left_hand"))) {
            INFO(s.names[r]);
            CHECK(fromDetailed.rotations[r].angularDistance(Quat::Identity()) < 1e-9);
        }
    }
}

TEST_CASE("the canvas draws a body line out to its tips, where the pose on screen puts them")
{
    const Character c = detailedMannequin();
    const Skeleton &s = c.skeleton;
    const Camera cam = frontCamera();
    const Viewport vp = testViewport();
    const Pose pose = viewPlanePose(s, viewingPlaneAxis(cam), {{"Neck", 0.4}, {"LeftForeArm", 0.6}});
    const auto world = worldTransforms(s, pose);
    const auto rest = restWorldTransforms(s);
    std::vector<Vec3> joints;
    std::vector<RigidTransform> skinning;
    for (int j = 0; j < s.size(); ++j) {
        joints.push_back(world[j].translation);
        RigidTransform k;
        k.rotation = world[j].rotation * rest[j].rotation.conjugate();
        k.translation = world[j].translation - k.rotation * rest[j].translation;
        skinning.push_back(k);
    }
    CanvasOverlayInput in;
    in.character = &c;
    in.joints = joints;
    in.camera = cam;
    in.viewport = vp;
    in.hoveredLine = "head-left_hand";
    const BodyLine &line = *c.findBodyLine("head-left_hand");
    const Vec2 headTip = projectToPixels(cam, vp, line.tips[0].position(world[line.tips[0].joint]));
    const Vec2 handTip = projectToPixels(cam, vp, line.tips[1].position(world[line.tips[1].joint]));
    auto nearest = [](const std::vector<OverlayVertex> &v, const Vec2 &p) {
        double best = 1e30;
        for (const OverlayVertex &x : v)
            best = std::min(best, (Vec2(x.x, x.y) - p).norm());
        return best;
    };
    const auto withoutTips = buildCanvasOverlay(in);
    in.skinning = skinning;
    const auto withTips = buildCanvasOverlay(in);
    // Without the pose's transforms the line stops at the head and the hand joints, a head's
    // length short; with them it reaches both tips.
    CHECK(nearest(withoutTips, headTip) > 10);
    CHECK(nearest(withTips, headTip) < 4);
    CHECK(nearest(withTips, handTip) < 4);
}
