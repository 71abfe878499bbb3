#include "character/character.h"

#include "testfiles.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace linea;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;

/** World rest positions by joint name, straight from a BVH file's OFFSET lines (our own reader). */
std::map<std::string, Vec3> bvhOffsetSums(const std::string &path)
{
    std::istringstream in(test::slurp(path));
    std::map<std::string, Vec3> result;
    std::vector<std::pair<std::string, Vec3>> stack; // open blocks: name, world position
    std::string word, pending;
    while (in >> word) {
        if (word == "ROOT" || word == "JOINT") {
            in >> pending;
        } else if (word == "End") {
            in >> word; // "Site"
            pending = "EndSite_" + stack.back().first;
        } else if (word == "OFFSET") {
            Vec3 o;
            in >> o.x() >> o.y() >> o.z();
            const Vec3 world = (stack.empty() ? Vec3::Zero() : stack.back().second) + o;
            stack.emplace_back(pending, world);
            result[pending] = world;
        } else if (word == "}") {
            stack.pop_back();
        } else if (word == "MOTION") {
            break;
        }
    }
    return result;
}

std::string tempFile(const std::string &name, const std::string &content)
{
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

} // namespace

TEST_CASE("01_01.bvh imports with its rest pose at the OFFSET sums, raised to stand on the floor")
{
    const std::string path = kModels + "/BVH/01_01.bvh";
    const auto c = importCharacter(path);
    REQUIRE(c.ok());
    const Skeleton &s = c->skeleton;
    CHECK(s.names[0] == "Hips");
    // Not Assimp's stick figure: our bone stand-in, one spindle a bone, each rigid on its parent.
    REQUIRE(c->meshes.size() == 1);
    CHECK(c->meshes[0].name == "Bones");
    for (const auto &w : c->meshes[0].weights)
        CHECK(w[0] == 1.0f);
    const auto expected = bvhOffsetSums(path);
    REQUIRE(expected.size() == 38);
    CHECK(s.size() == 38);
    const auto rest = worldPositions(s, Pose::rest(s));
    // The hierarchy hangs its feet below the root at the origin; the whole rest pose is raised by
    // the lowest end site's depth (docs/conventions.md, "World").
    double lowest = 0;
    for (const auto &[name, world] : expected)
        lowest = std::min(lowest, world.y());
    CHECK(c->floorOffset == Approx(-lowest).margin(1e-4));
    for (const auto &[name, world] : expected) {
        INFO(name);
        const int j = s.find(name);
        REQUIRE(j >= 0);
        CHECK((rest[j] - world - Vec3(0, c->floorOffset, 0)).norm() < 1e-4);
    }
    CHECK(c->height > 15); // the file's own units, not metres
}

TEST_CASE("01_01.bvh is a humanoid with the CMU extremity joints")
{
    const auto c = importCharacter(kModels + "/BVH/01_01.bvh");
    REQUIRE(c.ok());
    REQUIRE(c->humanoid);
    const Skeleton &s = c->skeleton;
    CHECK(s.names[c->humanoid->root] == "Hips");
    CHECK(s.names[c->humanoid->joint(Extremity::Head)] == "Head");
    CHECK(s.names[c->humanoid->joint(Extremity::LeftHand)] == "LeftHand");
    CHECK(s.names[c->humanoid->joint(Extremity::RightHand)] == "RightHand");
    CHECK(s.names[c->humanoid->joint(Extremity::LeftFoot)] == "LeftFoot");
    CHECK(s.names[c->humanoid->joint(Extremity::RightFoot)] == "RightFoot");
    REQUIRE(c->bodyLines.size() == 10);
    // The hand carries its fingers and thumb: the line ends at the hand's own tip, along the
    // forearm as far as the fingers reach (issue 26), and they ride with it.
    const BodyLine *line = c->findBodyLine("head-left_hand");
    CHECK(s.names[line->joints.back()] == "LeftHand");
    CHECK(line->tips[1].joint == s.find("LeftHand"));
    const std::vector<int> riders = lineRiders(s, *line);
    CHECK(std::count(riders.begin(), riders.end(), s.find("EndSite_LFingers")) == 1);
    CHECK(s.names[c->findBodyLine("head-left_hand")->joints.front()] == "EndSite_Head");
}

TEST_CASE("Boxing_Toes.bvh is a humanoid with wrist and ankle extremities")
{
    const auto c = importCharacter(kModels + "/BVH/Boxing_Toes.bvh");
    REQUIRE(c.ok());
    REQUIRE(c->humanoid);
    const Skeleton &s = c->skeleton;
    CHECK(s.names[c->humanoid->root] == "Hips");
    CHECK(s.names[c->humanoid->joint(Extremity::Head)] == "Head");
    CHECK(s.names[c->humanoid->joint(Extremity::LeftHand)] == "LeftWrist");
    CHECK(s.names[c->humanoid->joint(Extremity::RightHand)] == "RightWrist");
    CHECK(s.names[c->humanoid->joint(Extremity::LeftFoot)] == "LeftAnkle");
    CHECK(s.names[c->humanoid->joint(Extremity::RightFoot)] == "RightAnkle");
    const auto rest = worldPositions(s, Pose::rest(s));
    CHECK(rest[c->humanoid->joint(Extremity::LeftHand)].x() > 0); // CMU-style: the left is +X
}

TEST_CASE("the topological fallback agrees with the names on 01_01.bvh")
{
    const auto c = importCharacter(kModels + "/BVH/01_01.bvh");
    REQUIRE(c.ok());
    Skeleton s = c->skeleton;
    for (int j = 0; j < s.size(); ++j)
        s.names[j] = "n" + std::to_string(j);
    const auto map = findHumanoid(s);
    REQUIRE(map);
    CHECK(map->root == c->humanoid->root);
    for (int e = 0; e < kExtremityCount; ++e)
        CHECK(map->extremities[e] == c->humanoid->extremities[e]);
}

TEST_CASE("animation_with_skeleton.fbx is two separate chains with leaf-to-leaf lines")
{
    const auto c = importCharacter(kModels + "/FBX/animation_with_skeleton.fbx");
    REQUIRE(c.ok());
    const Skeleton &s = c->skeleton;
    CHECK_FALSE(c->humanoid);
    int roots = 0;
    for (int p : s.parents)
        roots += p < 0 ? 1 : 0;
    CHECK(roots == 2);
    CHECK(s.find("Armature") < 0);  // the armature node is baked into the roots, not a joint
    CHECK(s.find("Bone.001") >= 0); // a weightless bone between two bones stays a joint
    REQUIRE(c->bodyLines.size() == 2);
    CHECK(c->bodyLines[0].id == "Bone-Bone.006_end");
    CHECK(c->bodyLines[1].id == "Bone.007-Bone.013_end");
    CHECK(c->bodyLines[0].joints.size() == 8);
    for (const Quat &q : s.restRotations)
        CHECK(std::abs(q.norm() - 1) < 1e-9);
    REQUIRE(c->meshes.size() == 1);
    CHECK(c->meshes[0].vertexCount() > 0);
}

TEST_CASE("animation_with_skeleton.fbx's bind pose lies inside its skinned mesh")
{
    const auto c = importCharacter(kModels + "/FBX/animation_with_skeleton.fbx");
    REQUIRE(c.ok());
    Eigen::AlignedBox3d box;
    for (const Vec3f &p : c->meshes[0].positions)
        box.extend(p.cast<double>());
    const Eigen::AlignedBox3d padded(box.min() - 0.1 * box.sizes(), box.max() + 0.1 * box.sizes());
    const auto rest = worldPositions(c->skeleton, Pose::rest(c->skeleton));
    for (int j = 0; j < c->skeleton.size(); ++j) {
        INFO(c->skeleton.names[j] << " at " << rest[j].transpose());
        if (c->skeleton.names[j].find("_end") == std::string::npos)
            CHECK(padded.contains(rest[j]));
    }
}

TEST_CASE("simple_skin.gltf imports a skinned mesh with normalised weights")
{
    const auto c = importCharacter(kModels + "/glTF2/simple_skin/simple_skin.gltf");
    REQUIRE(c.ok());
    CHECK(c->skeleton.size() == 2);
    REQUIRE(c->meshes.size() == 1);
    const SkinnedMesh &m = c->meshes[0];
    CHECK(m.vertexCount() == 10);
    CHECK(m.indices.size() == 8 * 3);
    REQUIRE(m.weights.size() == m.vertexCount());
    REQUIRE(m.normals.size() == m.vertexCount());
    bool twoJoints = false;
    for (size_t v = 0; v < m.vertexCount(); ++v) {
        float sum = 0;
        int used = 0;
        for (int k = 0; k < 4; ++k) {
            sum += m.weights[v][k];
            used += m.weights[v][k] > 0 ? 1 : 0;
            CHECK(m.joints[v][k] >= 0);
            CHECK(m.joints[v][k] < c->skeleton.size());
        }
        CHECK(sum == Approx(1).margin(1e-5));
        CHECK(std::abs(m.normals[v].norm() - 1) < 1e-4f);
        twoJoints |= used == 2;
    }
    CHECK(twoJoints); // the middle of the strip blends both joints
    CHECK_FALSE(c->humanoid);
    REQUIRE(c->bodyLines.size() == 1);
}

TEST_CASE("importing from memory gives the same rig as from the file")
{
    const std::string bytes = test::slurp(kModels + "/BVH/Boxing_Toes.bvh");
    const auto fromMemory = importCharacterFromMemory(bytes.data(), bytes.size(), "bvh");
    const auto fromFile = importCharacter(kModels + "/BVH/Boxing_Toes.bvh");
    REQUIRE(fromMemory.ok());
    REQUIRE(fromFile.ok());
    CHECK(fromMemory->skeleton.names == fromFile->skeleton.names);
    CHECK(fromMemory->humanoid.has_value());
}

TEST_CASE("a file without a skeleton is an error naming the file")
{
    const auto c = importCharacter(kModels + "/FBX/box.fbx");
    REQUIRE_FALSE(c.ok());
    CHECK(c.message().find("box.fbx") != std::string::npos);
    CHECK(c.message().find("no skeleton") != std::string::npos);
}

TEST_CASE("a missing file is an error naming the file")
{
    const auto c = importCharacter("/no/such/dir/rig.fbx");
    REQUIRE_FALSE(c.ok());
    CHECK(c.message().find("/no/such/dir/rig.fbx") != std::string::npos);
    CHECK(c.message().find("no such file") != std::string::npos);
}

TEST_CASE("a truncated BVH is an error naming the file and the problem")
{
    const std::string full = test::slurp(kModels + "/BVH/01_01.bvh");
    const std::string path = tempFile("linea_truncated_01_01.bvh", full.substr(0, 3000));
    const auto c = importCharacter(path);
    std::filesystem::remove(path);
    REQUIRE_FALSE(c.ok());
    CHECK(c.message().find("linea_truncated_01_01.bvh") != std::string::npos);
    CHECK(c.message().find("cannot import") != std::string::npos);
    CHECK(c.message().find('\n') == std::string::npos);
}

TEST_CASE("a corrupt FBX and an empty file are errors, not crashes")
{
    const std::string fbx = test::slurp(kModels + "/FBX/animation_with_skeleton.fbx");
    const std::string corrupt = tempFile("linea_corrupt.fbx", fbx.substr(0, 5000));
    const std::string empty = tempFile("linea_empty.gltf", "");
    const auto a = importCharacter(corrupt);
    const auto b = importCharacter(empty);
    std::filesystem::remove(corrupt);
    std::filesystem::remove(empty);
    REQUIRE_FALSE(a.ok());
    CHECK(a.message().find("linea_corrupt.fbx") != std::string::npos);
    REQUIRE_FALSE(b.ok());
    CHECK(b.message().find("empty") != std::string::npos);
}

TEST_CASE("loadCharacter resolves builtin specs and paths relative to the base directory")
{
    const auto builtin = loadCharacter("builtin:mannequin", "/nowhere");
    REQUIRE(builtin.ok());
    CHECK(builtin->humanoid.has_value());
    const auto relative = loadCharacter("BVH/01_01.bvh", kModels);
    REQUIRE(relative.ok());
    CHECK(relative->spec == "BVH/01_01.bvh");
    CHECK(relative->bodyLines.size() == 10);
    const auto unknown = loadCharacter("builtin:robot", ".");
    REQUIRE_FALSE(unknown.ok());
    CHECK(unknown.message().find("builtin:robot") != std::string::npos);
    const auto missing = loadCharacter("nope.bvh", "/tmp");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.message().find("nope.bvh") != std::string::npos);
}
