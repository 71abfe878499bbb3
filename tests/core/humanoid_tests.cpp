#include "character/character.h"

#include <catch2/catch.hpp>

#include <functional>

using namespace linea;

namespace {

std::string jointName(const Skeleton &s, const HumanoidMap &m, Extremity e)
{
    return s.names[m.joint(e)];
}

/** The mannequin with every joint renamed by `rename` (which gets the MotionBuilder name). */
Skeleton renamed(const std::function<std::string(const std::string &)> &rename)
{
    Skeleton s = makeMannequin().skeleton;
    for (auto &name : s.names)
        name = rename(name);
    return s;
}

/** Meaningless names except for the ones in `table`. */
Skeleton withNames(const std::map<std::string, std::string> &table)
{
    int counter = 0;
    return renamed([&](const std::string &n) {
        auto it = table.find(n);
        return it != table.end() ? it->second : "j" + std::to_string(counter++);
    });
}

void checkMap(const Skeleton &s, const std::optional<HumanoidMap> &map, const std::string &root,
              const std::array<std::string, 5> &extremities)
{
    REQUIRE(map);
    CHECK(s.names[map->root] == root);
    for (int e = 0; e < kExtremityCount; ++e) {
        INFO(extremityId(static_cast<Extremity>(e)));
        CHECK(jointName(s, *map, static_cast<Extremity>(e)) == extremities[e]);
    }
}

const std::array<std::string, 5> kMotionBuilder{"Head", "LeftHand", "RightHand", "LeftFoot", "RightFoot"};

} // namespace

TEST_CASE("extremity ids follow conventions.md and round-trip")
{
    const char *ids[] = {"head", "left_hand", "right_hand", "left_foot", "right_foot"};
    for (int e = 0; e < kExtremityCount; ++e) {
        CHECK(std::string(extremityId(static_cast<Extremity>(e))) == ids[e]);
        CHECK(extremityFromId(ids[e]) == static_cast<Extremity>(e));
    }
    CHECK_FALSE(extremityFromId("tail"));
}

TEST_CASE("the mannequin's extremities are found by name")
{
    const Character c = makeMannequin();
    checkMap(c.skeleton, findHumanoid(c.skeleton), "Hips", kMotionBuilder);
    REQUIRE(c.humanoid);
    CHECK(c.humanoid->complete());
}

TEST_CASE("Mixamo names with the mixamorig: namespace are recognised")
{
    const Skeleton s = renamed([](const std::string &n) { return "mixamorig:" + n; });
    checkMap(s, findHumanoid(s), "mixamorig:Hips",
             {"mixamorig:Head", "mixamorig:LeftHand", "mixamorig:RightHand", "mixamorig:LeftFoot",
              "mixamorig:RightFoot"});
}

TEST_CASE("3ds Max Biped names are recognised")
{
    const Skeleton s = withNames({{"Hips", "Bip01 Pelvis"},
                                  {"Spine", "Bip01 Spine"},
                                  {"Head", "Bip01 Head"},
                                  {"HeadTop_End", "Bip01 HeadNub"},
                                  {"LeftHand", "Bip01 L Hand"},
                                  {"RightHand", "Bip01 R Hand"},
                                  {"LeftFoot", "Bip01 L Foot"},
                                  {"RightFoot", "Bip01 R Foot"},
                                  {"LeftToeBase", "Bip01 L Toe0"},
                                  {"LeftForeArm", "Bip01 L Forearm"},
                                  {"LeftUpLeg", "Bip01 L Thigh"}});
    checkMap(s, findHumanoid(s), "Bip01 Pelvis",
             {"Bip01 Head", "Bip01 L Hand", "Bip01 R Hand", "Bip01 L Foot", "Bip01 R Foot"});
}

TEST_CASE("Blender side suffixes are recognised in their spellings")
{
    SECTION("hand.L / foot.R")
    {
        const Skeleton s = withNames({{"Hips", "pelvis"},
                                      {"Head", "head"},
                                      {"LeftHand", "hand.L"},
                                      {"RightHand", "hand.R"},
                                      {"LeftFoot", "foot.L"},
                                      {"RightFoot", "foot.R"}});
        checkMap(s, findHumanoid(s), "pelvis", {"head", "hand.L", "hand.R", "foot.L", "foot.R"});
    }
    SECTION("Hand_L / Foot_R")
    {
        const Skeleton s = withNames({{"Hips", "Hips"},
                                      {"Head", "Head"},
                                      {"LeftHand", "Hand_L"},
                                      {"RightHand", "Hand_R"},
                                      {"LeftFoot", "Foot_L"},
                                      {"RightFoot", "Foot_R"}});
        checkMap(s, findHumanoid(s), "Hips", {"Head", "Hand_L", "Hand_R", "Foot_L", "Foot_R"});
    }
    SECTION("B_Hand_Left / B_Foot_Right")
    {
        const Skeleton s = withNames({{"Hips", "B_Pelvis"},
                                      {"Head", "B_Head"},
                                      {"LeftHand", "B_Hand_Left"},
                                      {"RightHand", "B_Hand_Right"},
                                      {"LeftFoot", "B_Foot_Left"},
                                      {"RightFoot", "B_Foot_Right"}});
        checkMap(s, findHumanoid(s), "B_Pelvis",
                 {"B_Head", "B_Hand_Left", "B_Hand_Right", "B_Foot_Left", "B_Foot_Right"});
    }
}

TEST_CASE("Unreal mannequin names are recognised")
{
    const Skeleton s = withNames({{"Hips", "pelvis"},
                                  {"Spine", "spine_01"},
                                  {"Spine1", "spine_02"},
                                  {"Neck", "neck_01"},
                                  {"Head", "head"},
                                  {"LeftShoulder", "clavicle_l"},
                                  {"LeftArm", "upperarm_l"},
                                  {"LeftForeArm", "lowerarm_l"},
                                  {"LeftHand", "hand_l"},
                                  {"RightHand", "hand_r"},
                                  {"LeftUpLeg", "thigh_l"},
                                  {"LeftLeg", "calf_l"},
                                  {"LeftFoot", "foot_l"},
                                  {"RightFoot", "foot_r"},
                                  {"LeftToeBase", "ball_l"}});
    checkMap(s, findHumanoid(s), "pelvis", {"head", "hand_l", "hand_r", "foot_l", "foot_r"});
}

TEST_CASE("names win over the shape of the rig")
{
    // Sides swapped on purpose: the names say the joint at -X is the left hand, so it is.
    const Skeleton s = withNames({{"Hips", "Hips"},
                                  {"Head", "Head"},
                                  {"LeftHand", "RightHand"},
                                  {"RightHand", "LeftHand"},
                                  {"LeftFoot", "LeftFoot"},
                                  {"RightFoot", "RightFoot"}});
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(worldPositions(s, Pose::rest(s))[map->joint(Extremity::LeftHand)].x() < 0);
}

TEST_CASE("finger, toe and end-site names are not taken for hands, feet or the head")
{
    // Only decoys carry names: HeadTop_End, LeftHandIndex1, LeftToeBase, LHipJoint.
    const Skeleton s = withNames({{"HeadTop_End", "HeadTop_End"},
                                  {"LeftHand_End", "LeftHandIndex1"},
                                  {"LeftToeBase", "LeftToeBase"},
                                  {"LeftUpLeg", "LHipJoint"}});
    const auto map = findHumanoid(s); // the topology still finds the humanoid
    REQUIRE(map);
    CHECK(s.names[map->joint(Extremity::Head)] != "HeadTop_End");
    CHECK(s.names[map->joint(Extremity::LeftHand)] != "LeftHandIndex1");
    CHECK(s.names[map->joint(Extremity::LeftFoot)] != "LeftToeBase");
    CHECK(s.names[map->root] != "LHipJoint");
}

TEST_CASE("the topological fallback finds a humanoid with meaningless names")
{
    const Skeleton reference = makeMannequin().skeleton;
    const Skeleton s = withNames({});
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(map->root == reference.find("Hips"));
    CHECK(map->joint(Extremity::Head) == reference.find("Head"));
    CHECK(map->joint(Extremity::LeftHand) == reference.find("LeftHand"));
    CHECK(map->joint(Extremity::RightHand) == reference.find("RightHand"));
    CHECK(map->joint(Extremity::LeftFoot) == reference.find("LeftFoot"));
    CHECK(map->joint(Extremity::RightFoot) == reference.find("RightFoot"));
}

TEST_CASE("the topological fallback tells left from right on a rig facing -Z")
{
    const Skeleton reference = makeMannequin().skeleton;
    Skeleton s = withNames({});
    s.restRotations[0] = Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitY())); // turned around: its left is on -X
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(worldPositions(s, Pose::rest(s))[map->joint(Extremity::LeftHand)].x() < 0);
    CHECK(map->joint(Extremity::LeftHand) == reference.find("LeftHand"));
    CHECK(map->joint(Extremity::LeftFoot) == reference.find("LeftFoot"));
}

TEST_CASE("partial names are completed by the topology")
{
    const Skeleton reference = makeMannequin().skeleton;
    const Skeleton s = withNames({{"Head", "Head"}, {"LeftHand", "LeftHand"}});
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(s.names[map->joint(Extremity::Head)] == "Head");
    CHECK(map->joint(Extremity::RightFoot) == reference.find("RightFoot"));
    CHECK(map->root == reference.find("Hips"));
}

TEST_CASE("non-humanoid rigs give no humanoid map")
{
    SECTION("two separate chains")
    {
        Skeleton s;
        int p = s.addJoint("a0", -1, {0, 0, 0});
        for (int i = 1; i < 5; ++i)
            p = s.addJoint("a" + std::to_string(i), p, {0, 1, 0});
        p = s.addJoint("b0", -1, {2, 0, 0});
        for (int i = 1; i < 5; ++i)
            p = s.addJoint("b" + std::to_string(i), p, {0, 1, 0});
        CHECK_FALSE(findHumanoid(s));
    }
    SECTION("a tail: one long chain")
    {
        Skeleton s;
        int p = s.addJoint("tail0", -1, {0, 1, 0});
        for (int i = 1; i < 10; ++i)
            p = s.addJoint("tail" + std::to_string(i), p, {0, 0, -0.2});
        CHECK_FALSE(findHumanoid(s));
    }
    SECTION("a quadruped with a tail")
    {
        Skeleton s;
        const int pelvis = s.addJoint("pelvis_q", -1, {0, 0.7, 0});
        const auto leg = [&](const std::string &name, int parent, double x) {
            int j = s.addJoint(name + "1", parent, {x, -0.05, 0});
            j = s.addJoint(name + "2", j, {0, -0.3, 0});
            j = s.addJoint(name + "3", j, {0, -0.3, 0.02});
            s.addJoint(name + "4", j, {0, -0.05, 0.08});
        };
        leg("hindA", pelvis, 0.12);
        leg("hindB", pelvis, -0.12);
        int tail = s.addJoint("tail1", pelvis, {0, 0.05, -0.2});
        tail = s.addJoint("tail2", tail, {0, 0.1, -0.25});
        const int back = s.addJoint("back", pelvis, {0, 0.05, 0.4});
        const int chest = s.addJoint("chest", back, {0, 0, 0.4});
        leg("frontA", chest, 0.12);
        leg("frontB", chest, -0.12);
        int neck = s.addJoint("neck", chest, {0, 0.25, 0.15});
        neck = s.addJoint("skull", neck, {0, 0.1, 0.2});
        s.addJoint("snout", neck, {0, 0, 0.2});
        REQUIRE(s.validate());
        CHECK_FALSE(findHumanoid(s));
    }
}

TEST_CASE("a humanoid override replaces the joints it names")
{
    const Skeleton s = makeMannequin().skeleton;
    const auto map =
        applyHumanoidOverride(s, findHumanoid(s), {{"left_hand", "LeftForeArm"}, {"root", "Spine"}});
    REQUIRE(map.ok());
    CHECK(s.names[map->joint(Extremity::LeftHand)] == "LeftForeArm");
    CHECK(s.names[map->root] == "Spine");
    CHECK(s.names[map->joint(Extremity::Head)] == "Head");
}

TEST_CASE("a humanoid override can make a rig without recognisable names a humanoid")
{
    Skeleton s;
    const int root = s.addJoint("r", -1, {0, 1, 0});
    for (const char *name : {"a", "b", "c", "d", "e"})
        s.addJoint(name, root, {0.1, 0, 0});
    REQUIRE_FALSE(findHumanoid(s));
    const auto map = applyHumanoidOverride(s, std::nullopt,
                                           {{"root", "r"},
                                            {"head", "a"},
                                            {"left_hand", "b"},
                                            {"right_hand", "c"},
                                            {"left_foot", "d"},
                                            {"right_foot", "e"}});
    REQUIRE(map.ok());
    CHECK(map->complete());
    CHECK(map->joint(Extremity::RightFoot) == s.find("e"));
}

TEST_CASE("a humanoid override names unknown keys and joints in its error")
{
    const Skeleton s = makeMannequin().skeleton;
    const auto found = findHumanoid(s);
    SECTION("unknown key")
    {
        const auto map = applyHumanoidOverride(s, found, {{"tail", "Hips"}});
        REQUIRE_FALSE(map.ok());
        CHECK(map.message().find("'tail'") != std::string::npos);
    }
    SECTION("unknown joint")
    {
        const auto map = applyHumanoidOverride(s, found, {{"head", "Skull"}});
        REQUIRE_FALSE(map.ok());
        CHECK(map.message().find("'Skull'") != std::string::npos);
        CHECK(map.message().find("head") != std::string::npos);
    }
    SECTION("both at once")
    {
        const auto map = applyHumanoidOverride(s, found, {{"tail", "Hips"}, {"head", "Skull"}});
        REQUIRE_FALSE(map.ok());
        CHECK(map.message().find("'tail'") != std::string::npos);
        CHECK(map.message().find("'Skull'") != std::string::npos);
    }
    SECTION("an extremity below another")
    {
        const auto map = applyHumanoidOverride(s, found, {{"left_hand", "Head"}});
        REQUIRE_FALSE(map.ok());
    }
    SECTION("incomplete on a rig the names do not cover")
    {
        Skeleton other;
        other.addJoint("x", -1, {0, 0, 0});
        other.addJoint("y", 0, {0, 1, 0});
        const auto map = applyHumanoidOverride(other, std::nullopt, {{"head", "y"}});
        REQUIRE_FALSE(map.ok());
        CHECK(map.message().find("left_hand") != std::string::npos);
    }
}

TEST_CASE("loadCharacter applies the project's humanoid override")
{
    const auto c = loadCharacter("builtin:mannequin", ".", {{"head", "Neck"}});
    REQUIRE(c.ok());
    CHECK(c->skeleton.names[c->humanoid->joint(Extremity::Head)] == "Neck");
    const auto bad = loadCharacter("builtin:mannequin", ".", {{"nose", "Head"}});
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.message().find("'nose'") != std::string::npos);
}

namespace {

/** World rest position of a joint. */
Vec3 restAt(const Skeleton &s, int joint)
{
    return worldPositions(s, Pose::rest(s))[joint];
}

/** Adds a joint at a world rest position (rest rotations are identity on the mannequin). */
int addAt(Skeleton &s, const std::string &name, int parent, const Vec3 &world)
{
    return s.addJoint(name, parent, world - restAt(s, parent));
}

/** A twist leaf halfway along each upper arm, forearm, thigh and calf. */
void addTwistLeaves(Skeleton &s, const std::function<std::string(const std::string &)> &name)
{
    for (const char *side : {"Left", "Right"})
        for (const auto &[bone, child] : std::vector<std::pair<std::string, std::string>>{
                 {"Arm", "ForeArm"}, {"ForeArm", "Hand"}, {"UpLeg", "Leg"}, {"Leg", "Foot"}}) {
            const int j = s.find(name(side + bone)), c = s.find(name(side + child));
            addAt(s, name(side + bone) + "Twist", j, 0.5 * (restAt(s, j) + restAt(s, c)));
        }
}

/** Rigify's face on the head: a "face" joint on it, eyes, jaw, and a brow chain above the head top. */
void addRigifyFace(Skeleton &s, int head, bool faceRoot)
{
    const Vec3 at = restAt(s, head);
    const int face = faceRoot ? addAt(s, "face", head, at) : head;
    addAt(s, "eye.L", face, at + Vec3(0.03, 0.08, 0.09));
    addAt(s, "eye.R", face, at + Vec3(-0.03, 0.08, 0.09));
    const int jaw = addAt(s, "jaw", face, at + Vec3(0, -0.02, 0.05));
    addAt(s, "chin", jaw, at + Vec3(0, -0.05, 0.1));
    int brow = addAt(s, "forehead.R", face, at + Vec3(-0.02, 0.16, 0.1));
    brow = addAt(s, "temple.R", brow, at + Vec3(-0.07, 0.12, 0.05));
    brow = addAt(s, "brow.T.R", brow, at + Vec3(-0.05, 0.2, 0.08));
    addAt(s, "brow.T.R.003", brow, at + Vec3(-0.01, 0.24, 0.1)); // above HeadTop_End
}

std::string rigifyName(const std::string &n)
{
    static const std::map<std::string, std::string> table{
        {"Hips", "spine"},           {"Spine", "spine.001"},        {"Spine1", "spine.002"},
        {"Neck", "spine.003"},       {"Head", "spine.004"},         {"HeadTop_End", "spine.004_end"},
        {"LeftShoulder", "shoulder.L"}, {"LeftArm", "upper_arm.L"}, {"LeftForeArm", "forearm.L"},
        {"LeftHand", "hand.L"},      {"LeftHand_End", "hand.L_end"}, {"LeftUpLeg", "thigh.L"},
        {"LeftLeg", "shin.L"},       {"LeftFoot", "foot.L"},        {"LeftToeBase", "toe.L"},
        {"LeftToe_End", "toe.L_end"}};
    if (auto it = table.find(n); it != table.end())
        return it->second;
    std::string right = n;
    if (right.rfind("Right", 0) == 0)
        if (auto it = table.find("Left" + right.substr(5)); it != table.end())
            return it->second.substr(0, it->second.find(".L")) + ".R" + it->second.substr(it->second.find(".L") + 2);
    return n;
}

/** The skeleton under a new joint 0 on the floor (Unreal's and Rigify's "root"). */
Skeleton underFloorRoot(const Skeleton &s, const std::string &rootName)
{
    Skeleton out;
    out.addJoint(rootName, -1, Vec3::Zero());
    for (int j = 0; j < s.size(); ++j)
        out.addJoint(s.names[j], s.parents[j] + 1, s.restTranslations[j], s.restRotations[j]);
    return out;
}

} // namespace

TEST_CASE("a Rigify metarig's head is the top of its spine chain, under the face")
{
    Skeleton s = renamed(rigifyName);
    addRigifyFace(s, s.find("spine.004"), true);
    checkMap(s, findHumanoid(s), "spine", {"spine.004", "hand.L", "hand.R", "foot.L", "foot.R"});
}

TEST_CASE("a generated Rigify rig poses its deform bones, not its controls or mechanism")
{
    Skeleton s = underFloorRoot(renamed([](const std::string &n) { return "DEF-" + rigifyName(n); }), "root");
    const auto control = [&](const std::string &name, const std::string &at) {
        addAt(s, name, 0, restAt(s, s.find(at)));
    };
    control("head", "DEF-spine.004");
    control("hips", "DEF-spine");
    control("torso", "DEF-spine");
    control("hand_ik.L", "DEF-hand.L");
    control("hand_fk.L", "DEF-hand.L");
    control("foot_ik.L", "DEF-foot.L");
    control("MCH-foot.L", "DEF-foot.L");
    control("ORG-hand.L", "DEF-hand.L");
    addRigifyFace(s, s.find("DEF-spine.004"), false);
    checkMap(s, findHumanoid(s), "DEF-spine",
             {"DEF-spine.004", "DEF-hand.L", "DEF-hand.R", "DEF-foot.L", "DEF-foot.R"});
}

TEST_CASE("Unreal's mannequin: pelvis under a root on the floor, twist leaves beside the limbs")
{
    Skeleton s = withNames({{"Hips", "pelvis"},       {"Head", "head"},       {"LeftHand", "hand_l"},
                            {"RightHand", "hand_r"},  {"LeftFoot", "foot_l"}, {"RightFoot", "foot_r"},
                            {"LeftToeBase", "ball_l"}, {"LeftArm", "upperarm_l"}, {"LeftForeArm", "lowerarm_l"}});
    s = underFloorRoot(s, "root");
    const Skeleton named = underFloorRoot(makeMannequin().skeleton, "root");
    Skeleton twisted = s;
    addTwistLeaves(twisted, [&](const std::string &n) { return twisted.names[named.find(n)]; });
    for (int j = s.size(); j < twisted.size(); ++j) // "upperarm_l" + "Twist" -> "upperarm_twist_01_l"
        twisted.names[j] = "limb" + std::to_string(j) + "_twist_01_l";
    checkMap(twisted, findHumanoid(twisted), "pelvis", {"head", "hand_l", "hand_r", "foot_l", "foot_r"});
}

TEST_CASE("Character Creator, VRoid, Daz, MakeHuman and CAT names are recognised")
{
    using Names = std::map<std::string, std::string>;
    const auto check = [](const Names &table, const std::string &root) {
        const Skeleton s = withNames(table);
        checkMap(s, findHumanoid(s), root,
                 {table.at("Head"), table.at("LeftHand"), table.at("RightHand"), table.at("LeftFoot"),
                  table.at("RightFoot")});
    };
    SECTION("CC_Base_")
    check({{"Hips", "CC_Base_Hip"}, {"Head", "CC_Base_Head"}, {"LeftHand", "CC_Base_L_Hand"},
           {"RightHand", "CC_Base_R_Hand"}, {"LeftFoot", "CC_Base_L_Foot"}, {"RightFoot", "CC_Base_R_Foot"},
           {"LeftArm", "CC_Base_L_Upperarm"}, {"LeftHand_End", "CC_Base_L_UpperarmTwist01"}},
          "CC_Base_Hip");
    SECTION("J_Bip_, with J_Sec_ and J_Adj_ secondaries")
    check({{"Hips", "J_Bip_C_Hips"}, {"Head", "J_Bip_C_Head"}, {"LeftHand", "J_Bip_L_Hand"},
           {"RightHand", "J_Bip_R_Hand"}, {"LeftFoot", "J_Bip_L_Foot"}, {"RightFoot", "J_Bip_R_Foot"},
           {"HeadTop_End", "J_Sec_Hair1_01"}, {"LeftHand_End", "J_Adj_L_Hand"}},
          "J_Bip_C_Hips");
    SECTION("Daz Genesis")
    check({{"Hips", "hip"}, {"Head", "head"}, {"LeftHand", "lHand"}, {"RightHand", "rHand"},
           {"LeftFoot", "lFoot"}, {"RightFoot", "rFoot"}, {"LeftArm", "lShldrBend"},
           {"LeftForeArm", "lForearmBend"}, {"LeftHand_End", "lForearmTwist"}},
          "hip");
    SECTION("MakeHuman")
    check({{"Hips", "root"}, {"Head", "head"}, {"LeftHand", "wrist.L"}, {"RightHand", "wrist.R"},
           {"LeftFoot", "foot.L"}, {"RightFoot", "foot.R"}},
          "root");
    SECTION("CAT, every joint under the rig's own name")
    {
        const Skeleton s = renamed([](const std::string &n) {
            static const std::map<std::string, std::string> cat{
                {"Hips", "Pelvis"},         {"Head", "Head"},           {"LeftHand", "LArmPalm"},
                {"RightHand", "RArmPalm"},  {"LeftFoot", "LLegAnkle"},  {"RightFoot", "RLegAnkle"},
                {"LeftArm", "LArm1"},       {"LeftForeArm", "LArm2"},   {"LeftUpLeg", "LLeg1"}};
            auto it = cat.find(n);
            return "Base Human" + (it != cat.end() ? it->second : n + "Bone");
        });
        checkMap(s, findHumanoid(s), "Base HumanPelvis",
                 {"Base HumanHead", "Base HumanLArmPalm", "Base HumanRArmPalm", "Base HumanLLegAnkle",
                  "Base HumanRLegAnkle"});
    }
}

TEST_CASE("Daz's pelvis carries only the legs: the root is the hip above it and the spine")
{
    Skeleton s;
    const int hip = s.addJoint("hip", -1, {0, 1, 0});
    const int pelvis = s.addJoint("pelvis", hip, {0, 0, 0});
    for (const char *side : {"l", "r"}) {
        const double x = side[0] == 'l' ? 0.1 : -0.1;
        int j = s.addJoint(std::string(side) + "ThighBend", pelvis, {x, -0.05, 0});
        j = s.addJoint(std::string(side) + "Shin", j, {0, -0.45, 0});
        j = s.addJoint(std::string(side) + "Foot", j, {0, -0.42, 0});
        s.addJoint(std::string(side) + "Toe", j, {0, -0.06, 0.12});
    }
    int spine = s.addJoint("abdomenLower", hip, {0, 0.15, 0});
    spine = s.addJoint("chestUpper", spine, {0, 0.3, 0});
    for (const char *side : {"l", "r"}) {
        const double x = side[0] == 'l' ? 1 : -1;
        int j = s.addJoint(std::string(side) + "ShldrBend", spine, {x * 0.18, 0, 0});
        j = s.addJoint(std::string(side) + "ForearmBend", j, {x * 0.28, 0, 0});
        j = s.addJoint(std::string(side) + "Hand", j, {x * 0.26, 0, 0});
        s.addJoint(std::string(side) + "Mid1", j, {x * 0.1, 0, 0});
    }
    const int neck = s.addJoint("neckLower", spine, {0, 0.1, 0});
    s.addJoint("head_end", s.addJoint("head", neck, {0, 0.1, 0}), {0, 0.2, 0});
    checkMap(s, findHumanoid(s), "hip", {"head", "lHand", "rHand", "lFoot", "rFoot"});
}

TEST_CASE("twist, roll, end and nub names are never extremities")
{
    // The only names are helpers, on the joints the extremities would be: the shape finds the rest.
    const Skeleton s = withNames({{"LeftHand", "hand_twist_01_l"},
                                  {"RightHand", "RightHandRoll"},
                                  {"Head", "Head_End"},
                                  {"LeftFoot", "Bip01 L FootNub"},
                                  {"RightFoot", "foot_r_end"}});
    const Skeleton reference = makeMannequin().skeleton;
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(map->joint(Extremity::LeftHand) == reference.find("LeftHand")); // by shape, not by name
    CHECK(map->joint(Extremity::Head) == reference.find("Head"));
}

TEST_CASE("by shape, twist leaves on the arms and legs do not make them branch")
{
    // Before: a twist leaf on the upper arm made it the hand, as on a j0..j33 rig from an exporter.
    const Skeleton reference = makeMannequin().skeleton;
    Skeleton s = withNames({});
    addTwistLeaves(s, [&](const std::string &n) { return s.names[reference.find(n)]; });
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(map->joint(Extremity::LeftHand) == reference.find("LeftHand"));
    CHECK(map->joint(Extremity::RightHand) == reference.find("RightHand"));
    CHECK(map->joint(Extremity::LeftFoot) == reference.find("LeftFoot"));
    CHECK(map->joint(Extremity::RightFoot) == reference.find("RightFoot"));
}

TEST_CASE("by shape, a head with face bones is the top of the neck, not a face bone")
{
    const Skeleton reference = makeMannequin().skeleton;
    for (bool faceRoot : {false, true}) {
        INFO("a face joint on the head: " << faceRoot);
        Skeleton s = withNames({});
        addRigifyFace(s, reference.find("Head"), faceRoot);
        for (int j = reference.size(); j < s.size(); ++j)
            s.names[j] = "j" + std::to_string(j);
        const auto map = findHumanoid(s);
        REQUIRE(map);
        CHECK(map->joint(Extremity::Head) == reference.find("Head"));
        CHECK(map->joint(Extremity::LeftHand) == reference.find("LeftHand"));
    }
}
