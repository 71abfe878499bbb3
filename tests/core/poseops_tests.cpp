// Whole poses put on a key (paste, paste mirrored, mirror): the key's stroke history stays
// honest, its pins follow, and a frame without a key gets one.
#include "anim/keyframeops.h"
#include "anim/mirrorpose.h"
#include "anim/posedata.h"
#include "anim/poseops.h"
#include "anim/strokeops.h"
#include "character/character.h"
#include "project/projectio.h"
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

double gap(const Skeleton &s, const Pose &a, const Pose &b)
{
    const auto wa = worldPositions(s, a), wb = worldPositions(s, b);
    double worst = 0;
    for (size_t j = 0; j < wa.size(); ++j)
        worst = std::max(worst, (wa[j] - wb[j]).norm());
    return worst;
}

/** Keys at 0 (two strokes) and 12 (one stroke), solved. */
Project posedKeys(StrokeSolver &solver)
{
    const Character &c = mannequin();
    Project p;
    p.length = 48;
    Keyframe a, b;
    a.frame = 0;
    b.frame = 12;
    p.keyframes = {a, b};
    REQUIRE(appendStroke(p, c, 0, test::bentStroke(c, "head-left_foot", 0.12), solver).ok());
    REQUIRE(appendStroke(p, c, 0, test::bentStroke(c, "left_hand-right_hand", -0.25), solver).ok());
    REQUIRE(appendStroke(p, c, 12, test::bentStroke(c, "head-right_foot", -0.1), solver).ok());
    return p;
}

} // namespace

TEST_CASE("a pose pasted on a key with strokes becomes its base pose, its strokes kept as history")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    StrokeSolver solver;
    Project p = posedKeys(solver);
    const Keyframe before = p.keyframes[1];
    const Pose copied = keyframeFinalPose(p, s, 0);
    const Pose mirrored = mirrorPose(c, copied);

    auto index = setKeyframePose(p, c, 12, mirrored, PoseSource::PasteMirrored);
    REQUIRE(index.ok());
    Keyframe &key = p.keyframes[*index];
    CHECK(key.strokes.empty());
    REQUIRE(key.replaced.size() == 1);
    CHECK(key.replaced[0].replacedBy == "paste_mirrored");
    CHECK(key.replaced[0].strokes.size() == before.strokes.size());
    CHECK(gap(s, toPose(s, *key.replaced[0].basePose), toPose(s, *before.basePose)) == 0);
    CHECK(gap(s, toPose(s, *key.basePose), mirrored) < 1e-12);
    CHECK(gap(s, keyframeFinalPose(p, s, *index), mirrored) < 1e-12);

    // Replaying the key, or the whole project, gives the pose shown.
    REQUIRE(replayKeyframe(p, c, *index, solver).ok());
    CHECK(gap(s, keyframeFinalPose(p, s, *index), mirrored) < 1e-9);
    Project replayed = p;
    REQUIRE(solveKeyframes(replayed, c).ok());
    CHECK(gap(s, keyframeFinalPose(replayed, s, 1), mirrored) < 1e-9);

    // A stroke drawn next starts from the pasted pose, and still replays to what it solved.
    REQUIRE(appendStroke(p, c, 12, test::bentStroke(c, "left_hand-right_hand", 0.2, StrokeKind::Secondary),
                         solver)
                .ok());
    const Pose drawn = keyframeFinalPose(p, s, 1);
    CHECK(gap(s, drawn, mirrored) > 0.01);
    REQUIRE(replayKeyframe(p, c, 1, solver).ok());
    CHECK(gap(s, keyframeFinalPose(p, s, 1), drawn) < 1e-6);

    // Saved and reloaded with its history.
    const auto loaded = parseProject(serializeProject(p));
    REQUIRE(loaded.ok());
    REQUIRE(loaded->keyframes[1].replaced.size() == 1);
    CHECK(loaded->keyframes[1].replaced[0].strokes.size() == before.strokes.size());
    CHECK(serializeProject(*loaded) == serializeProject(p));
}

TEST_CASE("pasting on a frame without a key adds one that interpolates as the segment it splits")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    StrokeSolver solver;
    Project p = posedKeys(solver);
    p.keyframes[0].interpolation = Interpolation::Linear;
    const Pose copied = keyframeFinalPose(p, s, 0);
    auto index = setKeyframePose(p, c, 6, copied, PoseSource::Paste);
    REQUIRE(index.ok());
    CHECK(*index == 1);
    REQUIRE(p.keyframes.size() == 3);
    const Keyframe &key = p.keyframes[1];
    CHECK(key.frame == 6);
    CHECK(key.interpolation == Interpolation::Linear);
    CHECK(key.replaced.empty());
    CHECK_FALSE(key.breakdown);
    CHECK(gap(s, keyframeFinalPose(p, s, 1), copied) < 1e-12);
    CHECK(!key.contacts.empty()); // the copied pose stands on the floor

    CHECK_FALSE(setKeyframePose(p, c, 48, copied, PoseSource::Paste).ok()); // past the end
    Pose wrong = copied;
    wrong.rotations.pop_back();
    auto refused = setKeyframePose(p, c, 20, wrong, PoseSource::Paste);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.message().find("does not fit this character") != std::string::npos);
    CHECK(p.keyframes.size() == 3);
}

TEST_CASE("a mirror moves the key's pins to the partner joints, where the mirrored pose has them")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    StrokeSolver solver;
    Project p = posedKeys(solver);
    const Pose pose = keyframeFinalPose(p, s, 0);
    const int leftHand = s.find("LeftHand"), rightHand = s.find("RightHand");
    p.keyframes[0].pins = {{"LeftHand", worldPositions(s, pose)[leftHand]}};
    const MirrorMap map = mirrorMap(s, c.humanoid);
    const Pose mirrored = mirrorPose(s, map, pose);
    REQUIRE(setKeyframePose(p, c, 0, mirrored, PoseSource::Mirror, &map.partner).ok());
    REQUIRE(p.keyframes[0].pins.size() == 1);
    CHECK(p.keyframes[0].pins[0].joint == "RightHand");
    CHECK((p.keyframes[0].pins[0].position - worldPositions(s, mirrored)[rightHand]).norm() < 1e-12);
    CHECK(p.keyframes[0].replaced.at(0).replacedBy == "mirror");
}
