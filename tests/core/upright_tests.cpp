// A humanoid that its file lays down stands up in Linea (docs/conventions.md, "World"; issue 13):
// BCN_Epileptic.X, a Z-up 3ds Max rig read as Assimp gives it, with its extremities given as a
// project's "humanoid" gives them.
#include "bvh_test_support.h"

#include "anim/motionimport.h"
#include "anim/posedata.h"
#include "character/character.h"
#include "character/upright.h"
#include "eval/tracing.h"
#include "project/projectio.h"
#include "skeleton/skinning.h"

#include "restheights.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace linea;
using namespace linea::test;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;
const std::string kEpileptic = kModels + "/X/BCN_Epileptic.X";

const std::map<std::string, std::string> kEpilepticExtremities = {
    {"root", "B_LowerPelvis"},      {"head", "B_Root_Neck_H"},     {"left_hand", "B_Hand_Left"},
    {"right_hand", "B_Hand_Right"}, {"left_foot", "B_Ankle_Left"}, {"right_foot", "B_Ankle_Right"}};

/** BCN as importCharacter gives it: no humanoid found, so as its file lays it (on its back). */
Character lyingEpileptic()
{
    auto c = importCharacter(kEpileptic);
    REQUIRE(c.ok());
    REQUIRE_FALSE(c->humanoid);
    return std::move(c).value();
}

/** BCN as a project with its "humanoid" map loads it. */
Character standingEpileptic()
{
    auto c = loadCharacter(kEpileptic, ".", kEpilepticExtremities);
    REQUIRE(c.ok());
    REQUIRE(c->humanoid);
    return std::move(c).value();
}


Vec3 restJoint(const Character &c, Extremity e)
{
    return worldPositions(c.skeleton, Pose::rest(c.skeleton))[c.humanoid->joint(e)];
}

/** The lying character's world point p where the standing one has it. */
Vec3 standUp(const Character &lying, const Character &standing, const Vec3 &p)
{
    return standing.uprightRotation * (p - Vec3(0, lying.floorOffset, 0)) + Vec3(0, standing.floorOffset, 0);
}

Pose bentPose(const Skeleton &s, unsigned seed)
{
    std::mt19937 rng(seed);
    return test::randomPose(s, rng, 0.4, 0.2);
}

} // namespace

TEST_CASE("BCN_Epileptic.X with its extremities given stands upright on the floor, its toes 1.6 % of its "
          "height up, facing +Z")
{
    const Character lying = lyingEpileptic();
    const Character c = standingEpileptic();
    INFO("lying: height " << lying.height << ", extent " << lying.restExtent << ", lowest joint "
                          << 100 * lowestJoint(lying) / lying.height << " %; standing: height " << c.height
                          << ", lowest joint " << 100 * lowestJoint(c) / c.height << " %, floor offset "
                          << c.floorOffset);
    // The file has it along -Z, its back down: a quarter turn about X stands it up.
    CHECK(c.uprightRotation.angularDistance(Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()))) < 1e-12);
    const Vec3 head = restJoint(c, Extremity::Head),
               hips = worldPositions(c.skeleton, Pose::rest(c.skeleton))[c.humanoid->root];
    const Vec3 feet = 0.5 * (restJoint(c, Extremity::LeftFoot) + restJoint(c, Extremity::RightFoot));
    CHECK(head.y() > hips.y());
    CHECK(hips.y() > feet.y());
    // Its head joint (B_Root_Neck_H) sits a quarter of its height ahead of its neck: up is 27 deg
    // forward of +Y, the rig upright.
    CHECK(restUp(c.skeleton, *c.humanoid).y() > 0.85);
    // Its standing height is the length it lay at, 1.91 to the top of its mesh (0.76 was its
    // thickness); its joints reach 1.80 (the eyebrows).
    CHECK(lying.height < 0.8);
    CHECK(c.height == Approx(lying.restExtent).epsilon(1e-6));
    CHECK(c.height > 1.6);
    CHECK(c.height < 2.0);
    CHECK(lowestVertex(c) == 0.0);
    CHECK(lowestJoint(c) / c.height >= -0.005);
    CHECK(lowestJoint(c) / c.height <= 0.03);
    // It faces +Z, as the mannequin does and the canvas's Front view looks: the facing from its
    // hands and feet, and its toes ahead of its ankles.
    const Vec3 facing = restFacing(c);
    CHECK(facing.z() > 0.99);
    const int toe = c.skeleton.find("B_Toe_Left");
    REQUIRE(toe >= 0);
    const Vec3 toeAhead =
        worldPositions(c.skeleton, Pose::rest(c.skeleton))[toe] - restJoint(c, Extremity::LeftFoot);
    CHECK(toeAhead.dot(facing) > 0);
}

TEST_CASE("standing a humanoid up is idempotent: finishing it again (a humanoid override) changes nothing")
{
    const Character once = standingEpileptic();
    Character twice = once;
    REQUIRE(finishCharacter(twice, kEpilepticExtremities).ok());
    CHECK(twice.uprightRotation.coeffs() == once.uprightRotation.coeffs());
    CHECK(twice.floorOffset == once.floorOffset);
    CHECK(twice.height == once.height);
    for (int j = 0; j < once.skeleton.size(); ++j) {
        CHECK(twice.skeleton.restTranslations[j] == once.skeleton.restTranslations[j]);
        CHECK(twice.skeleton.restRotations[j].coeffs() == once.skeleton.restRotations[j].coeffs());
    }
    REQUIRE(twice.meshes.size() == once.meshes.size());
    for (size_t m = 0; m < once.meshes.size(); ++m)
        CHECK(twice.meshes[m].positions == once.meshes[m].positions);
}

TEST_CASE("a posed standing-up humanoid skins its mesh as the lying one did, turned with its skeleton")
{
    const Character lying = lyingEpileptic(), c = standingEpileptic();
    REQUIRE(c.uprightRotation.angularDistance(Quat::Identity()) > 1.5); // turned: the check is real
    REQUIRE(lying.meshes.size() == c.meshes.size());
    for (unsigned seed : {1u, 2u, 3u}) {
        const Pose before = bentPose(lying.skeleton, seed);
        Pose after = before;
        after.root = standUp(lying, c, before.root);
        const auto jointsBefore = worldPositions(lying.skeleton, before),
                   jointsAfter = worldPositions(c.skeleton, after);
        for (int j = 0; j < c.skeleton.size(); ++j)
            CHECK((jointsAfter[j] - standUp(lying, c, jointsBefore[j])).norm() < 1e-9 * c.height);
        double worst = 0;
        for (size_t m = 0; m < c.meshes.size(); ++m) {
            const auto was = skinPositions(lying.meshes[m], skinningTransforms(lying.skeleton, before));
            const auto now = skinPositions(c.meshes[m], skinningTransforms(c.skeleton, after));
            for (size_t v = 0; v < was.size(); ++v)
                worst = std::max(worst,
                                 (now[v].cast<double>() - standUp(lying, c, was[v].cast<double>())).norm());
        }
        CHECK(worst < 1e-5 * c.height); // float vertices
    }
}

TEST_CASE("rigs that already stand (mannequin, CMU 01_01, Boxing_Toes) are not turned")
{
    for (const Character &c : {makeMannequin(), *importCharacter(kModels + "/BVH/01_01.bvh"),
                               *importCharacter(kModels + "/BVH/Boxing_Toes.bvh")}) {
        INFO(c.spec);
        REQUIRE(c.humanoid);
        CHECK(c.uprightRotation.coeffs() == Quat::Identity().coeffs());
        CHECK(restUp(c.skeleton, *c.humanoid).y() > 0.9);
    }
}

TEST_CASE("the upright turn is a quarter turn for a lying humanoid, a half turn about its facing for one on "
          "its head")
{
    const auto near = [](const Quat &a, const Quat &b) { return a.angularDistance(b) < 1e-12; };
    CHECK(near(uprightTurn(Vec3(0.3, 0.8, 0.2).normalized(), Vec3::UnitZ()), Quat::Identity()));
    CHECK(near(uprightTurn(Vec3(0, 0.2, 1).normalized(), Vec3::UnitY()),
               Quat(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()))));
    CHECK(
        (uprightTurn(Vec3(-1, 0.3, 0).normalized(), Vec3::UnitZ()) * Vec3(-1, 0, 0) - Vec3::UnitY()).norm() <
        1e-12);
    const Quat flip = uprightTurn(Vec3(0.1, -1, 0).normalized(), Vec3(0.2, 0, -1));
    CHECK((flip * Vec3(0, -1, 0) - Vec3::UnitY()).norm() < 1e-12);
    CHECK((flip * Vec3(0, 0, -1) - Vec3(0, 0, -1)).norm() < 1e-12); // still faces -Z
    CHECK(near(uprightTurn(Vec3::Zero(), Vec3::UnitZ()), Quat::Identity()));
}

TEST_CASE("a clip recorded in the axes of BCN's file plays upright on the stood-up rig, one Linea wrote for "
          "it as it is")
{
    const Character lying = lyingEpileptic(), c = standingEpileptic();
    // The clip: the file's skeleton and axes (a 3ds Max export would have them), bent frames.
    BvhClip clip;
    clip.skeleton = lying.skeleton;
    clip.frameTime = 1.0 / 30;
    for (unsigned seed = 10; seed < 16; ++seed)
        clip.frames.push_back(bentPose(lying.skeleton, seed));
    auto motion = motionToKeyframes(c.skeleton, clip);
    REQUIRE(motion.ok());
    CHECK(motion->turn.angularDistance(c.uprightRotation) < 1e-12);
    for (size_t f = 0; f < clip.frames.size(); ++f) {
        const Pose pose = toPose(c.skeleton, *motion->keyframes[f].pose);
        const auto ours = worldPositions(c.skeleton, pose),
                   theirs = worldPositions(clip.skeleton, clip.frames[f]);
        // Rotations and the recorded root positions alike, turned into the rig's axes.
        for (int j = 0; j < c.skeleton.size(); ++j)
            CHECK((ours[j] - c.uprightRotation * theirs[j]).norm() < 1e-9 * c.height);
        const Vec3 feet = 0.5 * (ours[c.humanoid->joint(Extremity::LeftFoot)] +
                                 ours[c.humanoid->joint(Extremity::RightFoot)]);
        CHECK(ours[c.humanoid->joint(Extremity::Head)].y() - feet.y() > 0.7 * c.height);
    }

    // A clip of the standing rig (what Linea's own export of it holds) is not turned.
    BvhClip standing = clip;
    standing.skeleton = c.skeleton;
    for (Pose &p : standing.frames)
        p.root = standUp(lying, c, p.root);
    auto same = motionToKeyframes(c.skeleton, standing);
    REQUIRE(same.ok());
    CHECK(same->turn.coeffs() == Quat::Identity().coeffs());
    const Pose pose = toPose(c.skeleton, *same->keyframes[0].pose);
    const auto ours = worldPositions(c.skeleton, pose),
               theirs = worldPositions(c.skeleton, standing.frames[0]);
    for (int j = 0; j < c.skeleton.size(); ++j)
        CHECK((ours[j] - theirs[j]).norm() < 1e-9 * c.height);
}

TEST_CASE("a project on the stood-up BCN saves and loads its poses unchanged")
{
    const Character c = standingEpileptic();
    Project p;
    p.character = kEpileptic;
    p.humanoid = kEpilepticExtremities;
    p.fps = 24;
    p.length = 10;
    Keyframe k;
    k.frame = 3;
    const Pose posed = bentPose(c.skeleton, 7);
    k.pose = toPoseData(c.skeleton, posed);
    p.keyframes.push_back(k);
    auto read = parseProject(serializeProject(p));
    REQUIRE(read.ok());
    auto again = loadCharacter(read->character, ".", read->humanoid);
    REQUIRE(again.ok());
    const auto was = worldPositions(c.skeleton, posed);
    const auto now = worldPositions(again->skeleton, toPose(again->skeleton, *read->keyframes[0].pose));
    for (int j = 0; j < c.skeleton.size(); ++j)
        CHECK((now[j] - was[j]).norm() < 1e-9 * c.height);
    CHECK(again->uprightRotation.coeffs() == c.uprightRotation.coeffs());
}
