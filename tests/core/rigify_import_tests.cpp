// Rigs nobody here made: Blender's own Rigify metarigs, skinned and exported with Blender's
// defaults by tests/blender/make_rigs.py into LINEA_RIGZOO_DIR (the CTest fixture rigify_rigs,
// issue 26's rig zoo). Tagged [rigify][.]: hidden from discovery, run by the one CTest test
// that requires the fixture (tests/CMakeLists.txt).
#include "../support/externaltools.h"
#include "character/character.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

using namespace linea;

namespace {

/** The file in the rig zoo; nullopt (with a warning) when Blender, which makes it, is missing. */
std::optional<std::filesystem::path> zooFile(const std::string &name)
{
    const std::filesystem::path path = std::filesystem::path(LINEA_RIGZOO_DIR) / name;
    if (std::filesystem::exists(path))
        return path;
    if (!test::findProgram("blender")) {
        WARN("Blender is not installed: skipping " << name << " (apt-get install blender)");
        return std::nullopt;
    }
    FAIL(path.string() << " is missing: the CTest fixture rigify_rigs makes it "
                          "(ctest -R 'Blender makes the Rigify rigs')");
    return std::nullopt;
}

/** Lowest and highest y over the rest joints and every mesh vertex. */
std::pair<double, double> restSpan(const Character &c)
{
    double low = 1e30, high = -1e30;
    for (const Vec3 &p : worldPositions(c.skeleton, Pose::rest(c.skeleton))) {
        low = std::min(low, p.y());
        high = std::max(high, p.y());
    }
    for (const SkinnedMesh &m : c.meshes)
        for (const Vec3f &p : m.positions) {
            low = std::min(low, double(p.y()));
            high = std::max(high, double(p.y()));
        }
    return {low, high};
}

/** A skinned surface from the file, not Linea's stand-in, every vertex weighted to a joint. */
void checkSkinnedBody(const Character &c)
{
    const auto body = std::find_if(c.meshes.begin(), c.meshes.end(),
                                   [](const SkinnedMesh &m) { return !m.standIn && m.vertexCount() > 0; });
    REQUIRE(body != c.meshes.end());
    REQUIRE(body->weights.size() == body->vertexCount());
    REQUIRE(body->joints.size() == body->vertexCount());
    int bare = 0, blended = 0, badJoint = 0;
    for (size_t v = 0; v < body->vertexCount(); ++v) {
        const auto &w = body->weights[v];
        const float sum = w[0] + w[1] + w[2] + w[3];
        if (!(sum > 0.99f && sum < 1.01f))
            ++bare;
        if (w[1] > 0.01f)
            ++blended;
        for (int k = 0; k < 4; ++k)
            if (w[k] > 0 && !(body->joints[v][k] >= 0 && body->joints[v][k] < c.skeleton.size()))
                ++badJoint;
    }
    CHECK(bare == 0);
    CHECK(badJoint == 0);
    // Blender's automatic weights blend across joints: most vertices have a second bone.
    CHECK(blended > int(body->vertexCount()) / 2);
}

/** The file's rest pose in metres: the character's y times its unit (glTF: 1, FBX: its scale). */
double metres(const Character &c, double y)
{
    return y * (c.metresPerUnit > 0 ? c.metresPerUnit : 1.0);
}

void checkHumanStandsUp(const Character &c)
{
    // Blender's metarig stands at the origin, Z up; the body make_rigs.py puts around it goes
    // from 1.6 cm under the floor (the heels' cylinders) to 1.981 m (the head's): lifted onto
    // the floor, 1.997 m tall, in metres in the .glb and in centimetres in the FBX.
    CHECK(c.uprightRotation.angularDistance(Quat::Identity()) < 1e-6);
    const auto [low, high] = restSpan(c);
    CHECK(metres(c, low) == Approx(0).margin(0.002));
    CHECK(metres(c, high) == Approx(1.997).margin(0.01));
    CHECK(metres(c, c.height) == Approx(1.997).margin(0.01));
}

/** The Rigify names of a metarig's root and extremities (issue 26, item 2). */
void checkRigifyHumanoid(const Character &c)
{
    REQUIRE(c.humanoid.has_value());
    const Skeleton &s = c.skeleton;
    const auto name = [&](int j) { return j >= 0 ? s.names[j] : std::string("(none)"); };
    CHECK(name(c.humanoid->root) == "spine");
    CHECK(name(c.humanoid->joint(Extremity::Head)) == "spine.006");
    CHECK(name(c.humanoid->joint(Extremity::LeftHand)) == "hand.L");
    CHECK(name(c.humanoid->joint(Extremity::RightHand)) == "hand.R");
    CHECK(name(c.humanoid->joint(Extremity::LeftFoot)) == "foot.L");
    CHECK(name(c.humanoid->joint(Extremity::RightFoot)) == "foot.R");
    CHECK(c.bodyLines.size() == 10);
}

/**
 * Imports a zoo file and checks what every rig of it shares. The metarigs' bones: human 159,
 * basic human 29, wolf 190, cat 174, horse 70; Blender's FBX adds a "_end" leaf bone at each
 * chain's tip (its "Add Leaf Bones" default: human 198 joints, basic human 40), a .glb none.
 */
std::optional<Character> importZooRig(const std::string &name, int minJoints, int maxJoints)
{
    const auto path = zooFile(name);
    if (!path)
        return std::nullopt;
    auto c = importCharacter(*path);
    INFO(name << ": " << (c.ok() ? std::string("imported") : c.error().message));
    REQUIRE(c.ok());
    const Skeleton &s = c->skeleton;
    INFO(name << ": " << s.size() << " joints");
    CHECK(s.size() >= minJoints);
    CHECK(s.size() <= maxJoints);
    checkSkinnedBody(*c);
    return std::move(*c);
}

} // namespace

TEST_CASE("Rigify's human metarig made by Blender imports from FBX as a standing humanoid", "[rigify][.]")
{
    const auto c = importZooRig("rigify_human.fbx", 159, 198);
    if (!c)
        return;
    checkHumanStandsUp(*c);
    checkRigifyHumanoid(*c);
}

TEST_CASE("Rigify's human metarig made by Blender imports from glTF as a standing humanoid", "[rigify][.]")
{
    const auto c = importZooRig("rigify_human.glb", 159, 165);
    if (!c)
        return;
    checkHumanStandsUp(*c);
    checkRigifyHumanoid(*c);
}

TEST_CASE("Rigify's basic human metarig made by Blender imports from FBX as a standing humanoid",
          "[rigify][.]")
{
    const auto c = importZooRig("rigify_basic_human.fbx", 29, 40);
    if (!c)
        return;
    checkHumanStandsUp(*c);
    checkRigifyHumanoid(*c);
}

TEST_CASE("Rigify's basic human metarig made by Blender imports from glTF as a standing humanoid",
          "[rigify][.]")
{
    const auto c = importZooRig("rigify_basic_human.glb", 29, 32);
    if (!c)
        return;
    checkHumanStandsUp(*c);
    checkRigifyHumanoid(*c);
}

TEST_CASE("Rigify's wolf, cat and horse metarigs made by Blender import skinned from glTF", "[rigify][.]")
{
    // Issue 30 (animals) asks more of them; today: every bone imports and the body is skinned.
    importZooRig("rigify_wolf.glb", 190, 195);
    importZooRig("rigify_cat.glb", 174, 179);
    importZooRig("rigify_horse.glb", 70, 75);
}

TEST_CASE("Finishing an imported Rigify rig again changes nothing", "[rigify][.]")
{
    // finishCharacter says it is idempotent (loadCharacter finishes an import again). Found on
    // the wolf: the first finish takes it for a humanoid lying down and stands it up on its
    // hind legs; the second, on the stood-up skeleton, finds no humanoid and keeps the turn.
    for (const char *name :
         {"rigify_human.fbx", "rigify_human.glb", "rigify_basic_human.fbx", "rigify_basic_human.glb",
          "rigify_wolf.glb", "rigify_cat.glb", "rigify_horse.glb"}) {
        const auto path = zooFile(name);
        if (!path)
            continue;
        const auto c = importCharacter(*path);
        REQUIRE(c.ok());
        Character again = *c;
        REQUIRE(finishCharacter(again).ok());
        INFO(name);
        CHECK(again.humanoid.has_value() == c->humanoid.has_value());
        if (again.humanoid && c->humanoid) {
            CHECK(again.humanoid->root == c->humanoid->root);
            CHECK(again.humanoid->extremities == c->humanoid->extremities);
        }
        CHECK(again.uprightRotation.angularDistance(c->uprightRotation) < 1e-9);
        CHECK(again.floorOffset == Approx(c->floorOffset));
        CHECK(again.height == Approx(c->height));
    }
}
