#include "bvh_test_support.h"

#include "anim/motionimport.h"
#include "anim/posedata.h"
#include "character/character.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {
const std::string kBvhDir = std::string(LINEA_ASSIMP_MODELS) + "/BVH/";
}

TEST_CASE("CMU 01_03 imported onto the 01_01 character reproduces the clip's joint positions")
{
    auto character = importCharacter(kBvhDir + "01_01.bvh");
    REQUIRE(character.ok());
    auto clip = readBvh(kBvhDir + "01_03.bvh");
    REQUIRE(clip.ok());
    MotionImportOptions options;
    options.every = 10;
    options.firstKeyframe = 2;
    auto motion = motionToKeyframes(character->skeleton, *clip, options);
    REQUIRE(motion.ok());
    const int expected = (static_cast<int>(clip->frames.size()) + 9) / 10;
    REQUIRE(static_cast<int>(motion->keyframes.size()) == expected);
    CHECK(motion->keyframes.front().frame == 2);
    CHECK(motion->keyframes.back().frame == 2 + expected - 1);
    CHECK(std::abs(motion->fps - 12) < 1e-3);
    CHECK(motion->matchedJoints == character->skeleton.size()); // same skeleton, End Sites included

    // Our FK of each keyframe against the reader's FK of clip frame 10 k, joint by joint by name.
    const double tolerance = 1e-5 * character->height; // Assimp reads offsets as float
    double worst = 0;
    for (size_t k = 0; k < motion->keyframes.size(); ++k) {
        const Pose pose = toPose(character->skeleton, *motion->keyframes[k].pose);
        const auto ours = worldPositions(character->skeleton, pose);
        const auto theirs = worldPositions(clip->skeleton, clip->frames[k * 10]);
        for (int j = 0; j < character->skeleton.size(); ++j) {
            const int c = clip->skeleton.find(character->skeleton.names[j]);
            REQUIRE(c >= 0);
            worst = std::max(worst, (ours[j] - theirs[c]).norm());
        }
    }
    CHECK(worst < tolerance);
    CHECK(worst > 0); // float offsets: the comparison is real, not of a clip with itself
}

TEST_CASE("motion import retargets across rest orientations and leaves unknown joints at rest")
{
    // The clip's skeleton with every rest rotation turned: the same world motion must come out.
    auto clip = readBvh(kBvhDir + "01_01.bvh");
    REQUIRE(clip.ok());
    clip->frames.resize(40);
    Skeleton turned = clip->skeleton;
    const auto restWorld = restWorldTransforms(clip->skeleton);
    std::mt19937 rng(4);
    std::normal_distribution<double> n;
    std::vector<Quat> newWorld(turned.size());
    for (int j = 0; j < turned.size(); ++j) {
        newWorld[j] = Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
        const int p = turned.parents[j];
        const Quat parentWorld = p < 0 ? Quat::Identity() : newWorld[p];
        turned.restRotations[j] = (parentWorld.conjugate() * newWorld[j]).normalized();
        // Keep every rest position: express the offset in the new parent frame.
        turned.restTranslations[j] = p < 0
                                         ? clip->skeleton.restTranslations[j]
                                         : Vec3(newWorld[p].conjugate() *
                                                (restWorld[p].rotation * clip->skeleton.restTranslations[j]));
    }
    turned.addJoint("Prop", 0, Vec3(0, 1, 0)); // not in the clip
    auto motion = motionToKeyframes(turned, *clip, {});
    REQUIRE(motion.ok());
    REQUIRE(motion->keyframes.size() == 40);
    CHECK(motion->matchedJoints == turned.size() - 1);
    const double height = test::restHeight(clip->skeleton);
    for (size_t f = 0; f < 40; f += 13) {
        const Pose pose = toPose(turned, *motion->keyframes[f].pose);
        const auto ours = worldPositions(turned, pose);
        const auto theirs = worldPositions(clip->skeleton, clip->frames[f]);
        for (int j = 0; j < clip->skeleton.size(); ++j)
            CHECK((ours[j] - theirs[j]).norm() < 1e-9 * height);
        CHECK(pose.rotations.back().angularDistance(Quat::Identity()) < 1e-12);
    }
}

TEST_CASE("motion import rejects clips and options it cannot use")
{
    const Character m = makeMannequin();
    auto clip = readBvh(kBvhDir + "01_01.bvh");
    REQUIRE(clip.ok());
    Skeleton other;
    other.addJoint("Root", -1, Vec3::Zero());
    CHECK(motionToKeyframes(other, *clip).message().find("shares no joint names") != std::string::npos);
    MotionImportOptions every0;
    every0.every = 0;
    CHECK_FALSE(motionToKeyframes(m.skeleton, *clip, every0).ok());
    MotionImportOptions range;
    range.lastClipFrame = 100000;
    CHECK(motionToKeyframes(m.skeleton, *clip, range).message().find("outside the clip") !=
          std::string::npos);
    CHECK_FALSE(importBvhMotion(m.skeleton, kBvhDir + "missing.bvh").ok());
}
