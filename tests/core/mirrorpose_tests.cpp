// Mirroring poses left <-> right (Edit > Mirror Pose, Paste Mirrored): the joint pairs of the
// common naming conventions and of the humanoid map, the sagittal plane, and the pose itself.
#include "anim/mirrorpose.h"
#include "character/character.h"
#include "skeleton/mirrormap.h"

#include "testcharacter.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

using namespace linea;

namespace {

const Character &mannequin()
{
    static const Character c = makeMannequin();
    return c;
}

/** Every joint turned by a random rotation of up to ~0.6 rad, the root moved. */
Pose randomPose(const Skeleton &s, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Pose pose = Pose::rest(s);
    for (Quat &q : pose.rotations)
        q = Quat(Eigen::AngleAxisd(0.6 * std::abs(u(rng)), Vec3(u(rng), u(rng), u(rng)).normalized()));
    pose.root += Vec3(0.3 * u(rng), 0.1 * u(rng), 0.4 * u(rng));
    return pose;
}

Vec3 reflect(const MirrorMap &m, const Vec3 &p)
{
    const Vec3 d = p - m.origin;
    return m.origin + d - 2 * m.normal.dot(d) * m.normal;
}

/** Largest distance between the mirrored pose's joints and the reflections of the partners'. */
double mirrorError(const Skeleton &s, const MirrorMap &m, const Pose &pose, const Pose &mirrored)
{
    const auto a = worldPositions(s, pose), b = worldPositions(s, mirrored);
    double worst = 0;
    for (int j = 0; j < s.size(); ++j)
        worst = std::max(worst, (b[m.partner[j]] - reflect(m, a[j])).norm());
    return worst;
}

/** The mannequin with every joint renamed "j<N>": only the humanoid map (topology) pairs it. */
Skeleton unnamed(const Skeleton &s)
{
    Skeleton out = s;
    for (int j = 0; j < out.size(); ++j)
        out.names[j] = "j" + std::to_string(j);
    return out;
}

} // namespace

TEST_CASE("mirrored joint names swap the side word of every naming convention")
{
    CHECK(mirroredJointName("LeftHand") == "RightHand");
    CHECK(mirroredJointName("RightUpLeg") == "LeftUpLeg");
    CHECK(mirroredJointName("mixamorig:LeftForeArm") == "mixamorig:RightForeArm");
    CHECK(mirroredJointName("Bip01 L Thigh") == "Bip01 R Thigh");
    CHECK(mirroredJointName("L_arm") == "R_arm");
    CHECK(mirroredJointName("hand.L") == "hand.R");
    CHECK(mirroredJointName("thigh_r") == "thigh_l");
    CHECK(mirroredJointName("B_Hand_Left") == "B_Hand_Right");
    CHECK(mirroredJointName("LEFT_FOOT") == "RIGHT_FOOT");
    CHECK(mirroredJointName("Spine1").empty());
    CHECK(mirroredJointName("Head").empty());
}

TEST_CASE("the mannequin mirrors its ten side joints pairwise in the plane x = 0")
{
    const Character &c = mannequin();
    const MirrorMap m = mirrorMap(c.skeleton, c.humanoid);
    CHECK(m.pairCount() == 10);
    const Skeleton &s = c.skeleton;
    CHECK(m.partner[s.find("LeftHand")] == s.find("RightHand"));
    CHECK(m.partner[s.find("RightToe_End")] == s.find("LeftToe_End"));
    CHECK(m.partner[s.find("Spine1")] == s.find("Spine1"));
    CHECK(std::abs(m.normal.x()) == Approx(1));
    CHECK(m.origin.x() == Approx(0).margin(1e-12));
}

TEST_CASE("glued side names (CMU's lhumerus, rfemur) pair when both sides exist")
{
    Skeleton s;
    const int root = s.addJoint("root", -1, Vec3(0, 1, 0));
    for (const char *side : {"l", "r"}) {
        const double x = side[0] == 'l' ? 0.2 : -0.2;
        const int femur = s.addJoint(std::string(side) + "femur", root, Vec3(x, -0.1, 0));
        s.addJoint(std::string(side) + "tibia", femur, Vec3(0, -0.4, 0));
    }
    s.addJoint("lowerback", root, Vec3(0, 0.2, 0)); // "l" + "owerback": no "rowerback", stays alone
    const MirrorMap m = mirrorMap(s, std::nullopt);
    CHECK(m.partner[s.find("lfemur")] == s.find("rfemur"));
    CHECK(m.partner[s.find("rtibia")] == s.find("ltibia"));
    CHECK(m.partner[s.find("lowerback")] == s.find("lowerback"));
    CHECK(m.pairCount() == 2);
}

TEST_CASE("a pose mirrored twice equals the original")
{
    const Character &c = mannequin();
    const MirrorMap m = mirrorMap(c.skeleton, c.humanoid);
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const Pose pose = randomPose(c.skeleton, seed);
        const Pose twice = mirrorPose(c.skeleton, m, mirrorPose(c.skeleton, m, pose));
        CHECK((twice.root - pose.root).norm() < 1e-12);
        for (int j = 0; j < c.skeleton.size(); ++j)
            CHECK(std::abs(twice.rotations[j].dot(pose.rotations[j])) == Approx(1).epsilon(1e-12));
        CHECK(mirrorError(c.skeleton, m, pose, mirrorPose(c.skeleton, m, pose)) < 1e-9);
    }
}

TEST_CASE("mirroring a raised left arm raises the right arm and puts the left at rest")
{
    const Character &c = mannequin();
    const Skeleton &s = c.skeleton;
    Pose pose = Pose::rest(s);
    pose.rotations[s.find("LeftArm")] = Quat(Eigen::AngleAxisd(1.2, Vec3::UnitZ()));     // up, to the side
    pose.rotations[s.find("LeftForeArm")] = Quat(Eigen::AngleAxisd(0.8, Vec3::UnitY())); // forward
    pose.root.x() += 0.1; // weight on the left leg
    const Pose mirrored = mirrorPose(c, pose);
    const auto before = worldPositions(s, pose), after = worldPositions(s, mirrored);
    const auto rest = worldPositions(s, Pose::rest(s));
    const int leftHand = s.find("LeftHand"), rightHand = s.find("RightHand");
    // The right hand is where the left was, with x negated; the left hand hangs at rest again
    // (the root moved to -0.1, so it is 0.1 to the right of its rest place).
    CHECK(
        (after[rightHand] - Vec3(-before[leftHand].x(), before[leftHand].y(), before[leftHand].z())).norm() <
        1e-9);
    CHECK((after[leftHand] - (rest[leftHand] + Vec3(-0.1, 0, 0))).norm() < 1e-9);
    CHECK(mirrored.root.x() == Approx(-0.1));
    CHECK(after[rightHand].y() > rest[rightHand].y() + 0.3);
    // The right arm's joints got the left's rotations mirrored: about Z turns the other way.
    const Quat q = mirrored.rotations[s.find("RightArm")];
    CHECK(std::abs(q.dot(Quat(Eigen::AngleAxisd(-1.2, Vec3::UnitZ())))) == Approx(1));
}

TEST_CASE("a rig named without sides mirrors through its humanoid map")
{
    const Skeleton s = unnamed(mannequin().skeleton);
    const auto humanoid = findHumanoid(s);
    REQUIRE(humanoid);
    const MirrorMap m = mirrorMap(s, humanoid);
    CHECK(m.pairCount() == 10); // shoulder, arm, forearm, hand, hand end; hip, knee, ankle, toe, toe end
    CHECK(m.partner[mannequin().skeleton.find("LeftShoulder")] == mannequin().skeleton.find("RightShoulder"));
    const Pose pose = randomPose(s, 7);
    CHECK(mirrorError(s, m, pose, mirrorPose(s, m, pose)) < 1e-9);
}

TEST_CASE("the plane follows the character's rest facing, and mirrored joint axes do not matter")
{
    // The box figure turned to face +X (its left on -Z), and its right side's joint frames
    // turned half a turn about the bone (as Maya's mirrored joints are): positions still mirror.
    const Character box = test::makeBoxFigure();
    Skeleton s = box.skeleton;
    const Quat turn(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
    s.restRotations[0] = turn;
    for (int j = 1; j < s.size(); ++j)
        if (s.names[j].rfind("right_", 0) == 0 && s.parents[j] == 0) {
            const Quat flip(Eigen::AngleAxisd(M_PI, Vec3::UnitY()));
            s.restRotations[j] = flip;
            for (int k = j + 1; k < s.size(); ++k)
                if (s.parents[k] == j) { // the child stays where it was, in its own frame
                    s.restTranslations[k] = flip.conjugate() * s.restTranslations[k];
                    s.restRotations[k] = flip.conjugate() * s.restRotations[k];
                }
        }
    const MirrorMap m = mirrorMap(s, findHumanoid(s));
    CHECK(m.pairCount() >= 6);
    CHECK(std::abs(m.normal.z()) == Approx(1));
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const Pose pose = randomPose(s, seed);
        CHECK(mirrorError(s, m, pose, mirrorPose(s, m, pose)) < 1e-9);
    }
}

TEST_CASE("the CMU and Boxing BVH rigs from assimp-testmodels mirror pair by pair")
{
    struct Rig {
        const char *file;
        int pairs;
    };
    // 01_01: LHipJoint / RHipJoint, Left… / Right…, LFingers / RFingers, LThumb / RThumb, and the
    // end sites the import adds under them; Boxing_Toes: LeftCollar … RightToes and end sites.
    for (const Rig rig : {Rig{"01_01.bvh", 12}, Rig{"Boxing_Toes.bvh", 8}}) {
        const std::string path = std::string(LINEA_ASSIMP_MODELS) + "/BVH/" + rig.file;
        if (!std::filesystem::exists(path)) {
            WARN("skipped: " << path << " is missing (Debian package assimp-testmodels)");
            continue;
        }
        auto c = importCharacter(path);
        REQUIRE(c.ok());
        const Skeleton &s = c->skeleton;
        const MirrorMap m = mirrorMap(s, c->humanoid);
        INFO(rig.file << ": " << m.pairCount() << " pairs of " << s.size() << " joints");
        CHECK(m.pairCount() >= rig.pairs);
        for (int j = 0; j < s.size(); ++j)
            CHECK(m.partner[m.partner[j]] == j);
        const int lh = c->humanoid->joint(Extremity::LeftHand), rh = c->humanoid->joint(Extremity::RightHand);
        CHECK(m.partner[lh] == rh);
        CHECK(std::abs(m.normal.y()) < 1e-12);
        const Pose pose = randomPose(s, 3);
        const Pose once = mirrorPose(s, m, pose), twice = mirrorPose(s, m, once);
        CHECK((twice.root - pose.root).norm() < 1e-9 * c->height);
        for (int j = 0; j < s.size(); ++j)
            CHECK(std::abs(twice.rotations[j].dot(pose.rotations[j])) == Approx(1).epsilon(1e-12));
        // The captured rest poses are not exactly symmetric (CMU's left and right offsets differ
        // by up to 1.7 % of its height): the mirror is as good as they are.
        const Pose rest = Pose::rest(s);
        const double restAsymmetry = mirrorError(s, m, rest, rest);
        INFO("rest asymmetry " << restAsymmetry / c->height << " of the height");
        CHECK(mirrorError(s, m, pose, once) <= 2 * restAsymmetry + 1e-9 * c->height);
    }
}
