// Breakdown keys (Edit > Insert Breakdown): the pose between the neighbouring keys at a favour,
// blended as playback blends, with the contacts both neighbours plant held.
#include "anim/breakdown.h"
#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "project/projectio.h"

#include "stancepose.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {

const Character &mannequin()
{
    static const Character c = makeMannequin();
    return c;
}

/** Key 0 at rest and key 20 at a raised arm and a moved root, both posed, contacts found. */
Project armRaise(Interpolation mode)
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    Project p;
    p.length = 30;
    Keyframe a, b;
    a.frame = 0;
    a.interpolation = mode;
    a.pose = toPoseData(s, Pose::rest(s));
    Pose raised = Pose::rest(s);
    raised.rotations[s.find("LeftArm")] = Quat(Eigen::AngleAxisd(1.4, Vec3::UnitZ()));
    raised.rotations[s.find("Spine")] = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
    raised.root += Vec3(0.2, 0, 0.3);
    b.frame = 20;
    b.pose = toPoseData(s, raised);
    p.keyframes = {a, b};
    return p;
}

double poseGap(const Skeleton &s, const Pose &a, const Pose &b)
{
    const auto wa = worldPositions(s, a), wb = worldPositions(s, b);
    double worst = 0;
    for (size_t j = 0; j < wa.size(); ++j)
        worst = std::max(worst, (wa[j] - wb[j]).norm());
    return worst;
}

} // namespace

TEST_CASE("a breakdown at 0, 50 and 100 % is the previous key, playback's halfway blend, the next key")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    const Project smooth = armRaise(Interpolation::Smooth);
    const Pose a = toPose(s, *smooth.keyframes[0].pose), b = toPose(s, *smooth.keyframes[1].pose);
    auto zero = breakdownPose(smooth, c, 7, 0.0);
    auto full = breakdownPose(smooth, c, 7, 1.0);
    REQUIRE(zero.ok());
    REQUIRE(full.ok());
    CHECK(poseGap(s, *zero, a) < 1e-12);
    CHECK(poseGap(s, *full, b) < 1e-12);
    // The same blend as a linear segment of playback at the same fraction, whatever the frame.
    const Project linear = armRaise(Interpolation::Linear);
    const auto baked = bakeProject(c, linear);
    REQUIRE(baked.ok());
    for (double favour : {0.3, 0.5, 0.75}) {
        auto pose = breakdownPose(smooth, c, 3, favour);
        REQUIRE(pose.ok());
        CHECK(poseGap(s, *pose, samplePose(*baked, 20 * favour)) < 1e-12);
    }
    auto half = breakdownPose(smooth, c, 10, 0.5);
    REQUIRE(half.ok());
    CHECK(half->root.x() == Approx(0.1));
    CHECK(half->root.z() == Approx(0.15));
    const Quat arm = half->rotations[s.find("LeftArm")];
    CHECK(std::abs(arm.dot(Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())))) == Approx(1));
}

TEST_CASE("a breakdown needs keys on both sides of its frame and a favour in 0 to 100 %")
{
    const Character &c = mannequin();
    Project p = armRaise(Interpolation::Smooth);
    p.length = 40;
    auto after = breakdownPose(p, c, 25, 0.5);
    REQUIRE_FALSE(after.ok());
    CHECK(after.message() == "no keys on both sides of frame 25 to break down between; add a key after it");
    p.keyframes.erase(p.keyframes.begin());
    auto before = insertBreakdown(p, c, 12, 0.5);
    REQUIRE_FALSE(before.ok());
    CHECK(before.message() == "no keys on both sides of frame 12 to break down between; add a key before it");
    CHECK(p.keyframes.size() == 1); // nothing changed
    p = armRaise(Interpolation::Smooth);
    CHECK_FALSE(breakdownPose(p, c, 10, 1.5).ok());
    CHECK_FALSE(breakdownPose(p, c, 10, std::nan("")).ok());
}

TEST_CASE("the feet both neighbours plant stay planted in a breakdown and on both sides of it")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    Project p = test::restThenStance(c, kMannequinSpec);
    p.keyframes[0].pose = toPoseData(s, Pose::rest(s));
    for (Keyframe &k : p.keyframes)
        k.contacts = plantedContacts(c, toPose(s, *k.pose), kContactTolerance);
    const auto restWorld = worldPositions(s, Pose::rest(s));
    const int leftFoot = s.find("LeftFoot"), rightToe = s.find("RightToeBase");

    auto index = insertBreakdown(p, c, 9, 0.3);
    REQUIRE(index.ok());
    const Keyframe &key = p.keyframes[*index];
    CHECK(key.frame == 9);
    CHECK(key.breakdown);
    CHECK(key.strokes.empty());
    REQUIRE(key.basePose);
    const Pose pose = toPose(s, *key.pose);
    const auto world = worldPositions(s, pose);
    CHECK((world[leftFoot] - restWorld[leftFoot]).norm() < 1e-6);
    CHECK((world[rightToe] - restWorld[rightToe]).norm() < 1e-6);
    // The hips moved 30 % of the way; the feet did not.
    const Pose stance = toPose(s, *p.keyframes[2].pose);
    CHECK((pose.root - (0.7 * Pose::rest(s).root + 0.3 * stance.root)).norm() < 1e-9);
    // Playback with the breakdown keeps the feet locked over both segments.
    const auto baked = bakeProject(c, p);
    REQUIRE(baked.ok());
    int locks[2] = {0, 0};
    for (const LimbLock &lock : baked->limbLocks())
        ++locks[lock.segment];
    CHECK(locks[0] == 2);
    CHECK(locks[1] == 2);
    for (double f : {4.0, 9.0, 15.5, 22.0})
        CHECK((worldPositions(s, samplePose(*baked, f))[leftFoot] - restWorld[leftFoot]).norm() < 1e-6);
}

TEST_CASE("a breakdown key is saved and reloaded as one, and files without the flag load without it")
{
    const Character &c = mannequin();
    Project p = armRaise(Interpolation::EaseIn);
    REQUIRE(insertBreakdown(p, c, 6, 0.25).ok());
    const Keyframe &key = p.keyframes[1];
    CHECK(key.interpolation == Interpolation::EaseIn); // the segment it splits keeps its mode
    const std::string text = serializeProject(p);
    CHECK(text.find("\"breakdown\": true") != std::string::npos);
    const auto loaded = parseProject(text);
    REQUIRE(loaded.ok());
    CHECK(loaded->keyframes[1].breakdown);
    CHECK_FALSE(loaded->keyframes[0].breakdown);
    CHECK(serializeProject(*loaded) == text);

    const auto refused =
        parseProject(R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
        "fps": 24, "length": 10, "keyframes": [{"frame": 0, "breakdown": "yes"}]})");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.message().find("keyframes[0].breakdown") != std::string::npos);
}

TEST_CASE("a key is marked a breakdown and back without its pose changing")
{
    Project p = armRaise(Interpolation::Smooth);
    const Keyframe before = p.keyframes[1];
    auto old = setKeyframeBreakdown(p, 20, true);
    REQUIRE(old.ok());
    CHECK_FALSE(*old);
    CHECK(p.keyframes[1].breakdown);
    CHECK(p.keyframes[1].pose->root == before.pose->root);
    CHECK(*setKeyframeBreakdown(p, 20, false));
    CHECK_FALSE(p.keyframes[1].breakdown);
    auto none = setKeyframeBreakdown(p, 5, true);
    REQUIRE_FALSE(none.ok());
    CHECK(none.message() == "there is no keyframe at frame 5");
}

TEST_CASE("a breakdown between the jump's crouch and take-off stands on the floor, as playback shows it")
{
    // Keys 0 (crouch) and 8 (take-off, a foot pointing down): their plain blend halfway puts the
    // toes under the floor; with the project's floor on the breakdown lifts them, as the sampler does.
    const Character c = makeMannequin();
    auto project = loadProject(LINEA_SOURCE_DIR "/resources/examples/jump.linea");
    REQUIRE(project.ok());
    REQUIRE(project->floor);
    const std::vector<double> standing = footStandingHeights(c);
    auto sink = [&](const Pose &pose) {
        const auto w = worldPositions(c.skeleton, pose);
        double worst = 0;
        for (const Limb &limb : humanoidLimbs(c))
            if (limb.extremity == Extremity::LeftFoot || limb.extremity == Extremity::RightFoot)
                for (int j : limb.joints)
                    worst = std::max(worst, standing[size_t(j)] - w[size_t(j)].y());
        return worst;
    };
    auto grounded = breakdownPose(*project, c, 4, 0.5);
    REQUIRE(grounded.ok());
    project->floor = false;
    auto through = breakdownPose(*project, c, 4, 0.5);
    REQUIRE(through.ok());
    INFO("sink with the floor " << sink(*grounded) << " m, without " << sink(*through) << " m");
    CHECK(sink(*through) > 0.03);
    CHECK(sink(*grounded) < 2e-4 * c.height);
}
