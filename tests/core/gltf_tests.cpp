#include "io/gltfwriter.h"
#include "../support/externaltools.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace linea;
namespace fs = std::filesystem;

namespace {

Character twoBoneArm()
{
    Character c;
    Skeleton &s = c.skeleton;
    s.addJoint("Root", -1, {0.0, 1.0, 0.0}, Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX())));
    s.addJoint("Elbow", 0, {0.0, 0.4, 0.1}, Quat(Eigen::AngleAxisd(-0.3, Vec3(0, 1, 1).normalized())));
    s.addJoint("Hand", 1, {0.05, 0.3, 0.0});
    SkinnedMesh mesh;
    mesh.name = "ArmMesh";
    const auto rest = restWorldTransforms(s);
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
            mesh.positions.push_back((rest[j].translation + Vec3(0.02 * k, 0, 0.02 * (k == 1))).cast<float>());
            mesh.normals.push_back(Vec3f(0, 0, 1));
            mesh.joints.push_back({std::min(j, 1), 0, 0, 0});
            mesh.weights.push_back({1.f, 0.f, 0.f, 0.f});
        }
    for (std::uint32_t j = 0; j < 3; ++j)
        mesh.indices.insert(mesh.indices.end(), {3 * j, 3 * j + 1, 3 * j + 2});
    c.meshes.push_back(mesh);
    c.height = 0.7;
    return c;
}

std::vector<Pose> frames(const Skeleton &s, int n)
{
    std::vector<Pose> out;
    for (int f = 0; f < n; ++f) {
        Pose p = Pose::rest(s);
        p.root += Vec3(0.01 * f, 0, 0);
        p.rotations[0] = Quat(Eigen::AngleAxisd(0.05 * f, Vec3::UnitY()));
        p.rotations[1] = Quat(Eigen::AngleAxisd(0.08 * f, Vec3::UnitZ()));
        out.push_back(p);
    }
    return out;
}

fs::path tempPath(const std::string &name)
{
    return fs::temp_directory_path() / ("linea_gltf_" + std::to_string(::getpid()) + "_" + name);
}

} // namespace

TEST_CASE("a GLB export re-imports through Assimp with its joints, skin and keys")
{
    const Character c = twoBoneArm();
    const auto poses = frames(c.skeleton, 20);
    const fs::path file = tempPath("arm.glb");
    REQUIRE(writeGlb({&c, poses, 24}, file).ok());
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(file.string(), 0);
    INFO(importer.GetErrorString());
    REQUIRE(scene != nullptr);
    for (const auto &name : c.skeleton.names)
        CHECK(scene->mRootNode->FindNode(name.c_str()) != nullptr);
    REQUIRE(scene->mNumAnimations == 1);
    const aiAnimation *anim = scene->mAnimations[0];
    CHECK(anim->mNumChannels == 3);
    for (unsigned i = 0; i < anim->mNumChannels; ++i)
        CHECK(anim->mChannels[i]->mNumRotationKeys == poses.size());
    REQUIRE(scene->mNumMeshes == 1);
    CHECK(scene->mMeshes[0]->mNumBones == 3);
    fs::remove(file);
}

TEST_CASE("a GLB export into a missing folder is a clear error")
{
    const Character c = twoBoneArm();
    const auto poses = frames(c.skeleton, 2);
    const auto status = writeGlb({&c, poses, 24}, "/nonexistent-folder/arm.glb");
    REQUIRE_FALSE(status.ok());
    CHECK(status.message().find("nonexistent-folder") != std::string::npos);
}

TEST_CASE("Blender imports our GLB with the joints where our FK puts them")
{
    const auto blender = linea::test::findProgram("blender");
    if (!blender) {
        WARN("skipped: Blender is not installed (apt-get install blender python3-numpy); CI installs it");
        return;
    }
    const Character c = twoBoneArm();
    const auto poses = frames(c.skeleton, 25);
    const fs::path file = tempPath("blender.glb"), expected = tempPath("blender.json");
    REQUIRE(writeGlb({&c, poses, 24}, file).ok());
    nlohmann::json j;
    j["height"] = c.height;
    j["fps"] = 24;
    j["skinned"] = true;
    j["joints"] = c.skeleton.names;
    for (int f : {0, 7, 24}) {
        nlohmann::json positions = nlohmann::json::array();
        for (const Vec3 &p : worldPositions(c.skeleton, poses[f]))
            positions.push_back({p.x(), p.y(), p.z()});
        j["frames"][std::to_string(f)] = positions;
    }
    std::ofstream(expected) << j.dump();
    const auto run = linea::test::runBlenderScript(
        *blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_gltf.py", {file.string(), expected.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("check_gltf: ok") != std::string::npos);
    fs::remove(file);
    fs::remove(expected);
}
