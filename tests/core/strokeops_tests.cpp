#include "anim/characterchange.h"
#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "anim/strokeops.h"
#include "character/character.h"
#include "solve/strokehistory.h"

#include "bentstroke.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {

const Character &mannequin()
{
    static const Character c = makeMannequin();
    return c;
}

/** A front-view stroke through the mannequin's `lineId` bent by `bend` radians at every joint. */
Stroke strokeThrough(const std::string &lineId, double bend, StrokeKind kind = StrokeKind::LineOfAction)
{
    return test::bentStroke(mannequin(), lineId, bend, kind);
}

Project twoKeys()
{
    Project p;
    Keyframe a, b;
    a.frame = 0;
    b.frame = 12;
    p.keyframes = {a, b};
    return p;
}

double poseDistance(const PoseData &a, const PoseData &b)
{
    double d = (a.root - b.root).norm();
    for (const auto &[name, q] : a.rotations) {
        auto it = b.rotations.find(name);
        d = std::max(d, it == b.rotations.end() ? 1.0 : 1.0 - std::abs(q.dot(it->second)));
    }
    return d;
}

} // namespace

TEST_CASE("appending a stroke solves it from the keyframe's pose and records where it started")
{
    Project p = twoKeys();
    StrokeSolver solver;
    const auto first = appendStroke(p, mannequin(), 0, strokeThrough("head-left_foot", 0.15), solver);
    REQUIRE(first.ok());
    const Keyframe &key = p.keyframes[0];
    REQUIRE(key.strokes.size() == 1);
    REQUIRE(key.strokes[0].result);
    CHECK(key.strokes[0].result->bodyLine == "head-left_foot");
    REQUIRE(key.basePose);
    REQUIRE(key.pose);
    CHECK(poseDistance(*key.basePose, toPoseData(mannequin().skeleton, Pose::rest(mannequin().skeleton))) < 1e-12);
    CHECK(poseDistance(*key.pose, *key.basePose) > 1e-3);

    SECTION("a second stroke refines the first's pose, exactly as a replay of the history does")
    {
        REQUIRE(appendStroke(p, mannequin(), 0, strokeThrough("left_hand-right_hand", -0.2), solver).ok());
        Project replayed = p;
        REQUIRE(solveKeyframes(replayed, mannequin()).ok());
        CHECK(poseDistance(*p.keyframes[0].pose, *replayed.keyframes[0].pose) < 1e-9);
    }
    SECTION("removing the last stroke gives back the pose of the strokes that remain")
    {
        const PoseData afterFirst = *p.keyframes[0].pose;
        REQUIRE(appendStroke(p, mannequin(), 0, strokeThrough("left_hand-right_hand", -0.2), solver).ok());
        CHECK(poseDistance(*p.keyframes[0].pose, afterFirst) > 1e-3);
        const auto removed = removeLastStroke(p, mannequin(), 0, solver);
        REQUIRE(removed.ok());
        CHECK(removed->bodyLine == "left_hand-right_hand");
        CHECK(p.keyframes[0].strokes.size() == 1);
        CHECK(poseDistance(*p.keyframes[0].pose, afterFirst) < 1e-9);
    }
}

TEST_CASE("editing one keyframe never moves another")
{
    Project p = twoKeys();
    StrokeSolver solver;
    REQUIRE(appendStroke(p, mannequin(), 0, strokeThrough("head-left_foot", 0.15), solver).ok());
    REQUIRE(appendStroke(p, mannequin(), 12, strokeThrough("head-right_foot", -0.1), solver).ok());
    // The second keyframe started from the first's pose and keeps that start.
    CHECK(poseDistance(*p.keyframes[1].basePose, *p.keyframes[0].pose) < 1e-12);
    const Keyframe second = p.keyframes[1];
    REQUIRE(appendStroke(p, mannequin(), 0, strokeThrough("head-left_foot", 0.3), solver).ok());
    CHECK(poseDistance(*p.keyframes[1].basePose, *second.basePose) < 1e-12);
    CHECK(poseDistance(*p.keyframes[1].pose, *second.pose) < 1e-12);
}

TEST_CASE("a refused stroke or a missing keyframe changes nothing")
{
    Project p = twoKeys();
    StrokeSolver solver;
    Stroke dot = strokeThrough("head-left_foot", 0.1);
    dot.points.resize(1);
    const auto refused = appendStroke(p, mannequin(), 0, dot, solver);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.message().find("1 point") != std::string::npos);
    CHECK(p.keyframes[0].strokes.empty());
    CHECK_FALSE(p.keyframes[0].pose);
    CHECK_FALSE(appendStroke(p, mannequin(), 5, strokeThrough("head-left_foot", 0.1), solver).ok());
    CHECK_FALSE(removeLastStroke(p, mannequin(), 0, solver).ok());
}

TEST_CASE("the same strokes pose another character after a character change")
{
    Project p = twoKeys();
    StrokeSolver solver;
    REQUIRE(appendStroke(p, mannequin(), 0, strokeThrough("head-left_foot", 0.15), solver).ok());
    REQUIRE(appendStroke(p, mannequin(), 12, strokeThrough("head-right_foot", -0.1), solver).ok());
    p.humanoid = {{"head", "Head"}};
    const std::string spec = std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh";
    auto cmu = loadCharacter(spec, ".");
    REQUIRE(cmu.ok());
    const auto change = changeCharacter(p, &mannequin(), *cmu, spec);
    REQUIRE(change.ok());
    CHECK_FALSE(change->sameSkeleton); // another rig: solved again
    CHECK(p.character == spec);
    CHECK(p.humanoid.empty());
    for (const Keyframe &key : p.keyframes) {
        REQUIRE(key.pose);
        CHECK(key.pose->rotations.count("LHipJoint") == 1); // a CMU joint the mannequin lacks
        REQUIRE(key.strokes[0].result);
        CHECK(cmu->findBodyLine(key.strokes[0].result->bodyLine) != nullptr);
    }
}

TEST_CASE("the first stroke on a keyframe that already has a pose starts from that pose")
{
    Project p = twoKeys();
    const Skeleton &sk = mannequin().skeleton;
    Pose mocap = Pose::rest(sk);
    mocap.root += Vec3(0.3, 0, 0);
    mocap.rotations[sk.find("LeftArm")] = Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX()));
    p.keyframes[1].pose = toPoseData(sk, mocap); // e.g. a keyframe imported from motion capture
    StrokeSolver solver;
    REQUIRE(appendStroke(p, mannequin(), 12, strokeThrough("head-right_foot", -0.1), solver).ok());
    REQUIRE(p.keyframes[1].basePose);
    CHECK(poseDistance(*p.keyframes[1].basePose, toPoseData(sk, mocap)) < 1e-12);
    // The arm is off the drawn line: it keeps the imported rotation.
    const Pose solved = toPose(sk, *p.keyframes[1].pose);
    CHECK(std::abs(solved.rotations[sk.find("LeftArm")].dot(mocap.rotations[sk.find("LeftArm")])) > 1 - 1e-9);
    const auto removed = removeLastStroke(p, mannequin(), 12, solver);
    REQUIRE(removed.ok());
    CHECK(poseDistance(*p.keyframes[1].pose, toPoseData(sk, mocap)) < 1e-12);
}
