#include "character/character.h"
#include "io/euler.h"
#include "io/fbxnode.h"
#include "io/fbxwriter.h"
#include "../support/externaltools.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <set>

using namespace linea;
namespace fs = std::filesystem;

namespace {

const fs::path kBlenderAddon = "/usr/share/blender/scripts/addons/io_scene_fbx";

/** A small arm with non-axis-aligned rest rotations and a skinned box, so nothing is trivially identity. */
Character bentArm()
{
    Character c;
    c.spec = "test:bent-arm";
    Skeleton &s = c.skeleton;
    s.addJoint("Root", -1, {0.1, 1.0, 0.0}, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())));
    s.addJoint("Upper", 0, {0.0, 0.3, 0.0}, Quat(Eigen::AngleAxisd(-0.5, Vec3(1, 1, 0).normalized())));
    s.addJoint("Lower", 1, {0.0, 0.25, 0.05}, Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX())));
    s.addJoint("Tip", 2, {0.0, 0.2, 0.0});
    SkinnedMesh mesh;
    mesh.name = "ArmMesh";
    const auto rest = restWorldTransforms(s);
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 4; ++k) {
            const Vec3 p = rest[j].translation + Vec3(0.03 * ((k & 1) ? 1 : -1), 0.01 * j, 0.03 * ((k & 2) ? 1 : -1));
            mesh.positions.push_back(p.cast<float>());
            mesh.normals.push_back(Vec3f(0, 1, 0));
            mesh.joints.push_back({j, std::min(j + 1, 3), 0, 0});
            mesh.weights.push_back({0.75f, 0.25f, 0.f, 0.f});
        }
    for (std::uint32_t j = 0; j < 2; ++j)
        for (std::uint32_t k = 0; k < 2; ++k) {
            const std::uint32_t a = j * 4 + k, b = a + 4;
            mesh.indices.insert(mesh.indices.end(), {a, a + 2, b, b, a + 2, b + 2});
        }
    c.meshes.push_back(mesh);
    c.height = 0.75;
    return c;
}

std::vector<Pose> wavingFrames(const Skeleton &s, int count)
{
    std::vector<Pose> frames;
    for (int f = 0; f < count; ++f) {
        Pose p = Pose::rest(s);
        const double t = f / double(count);
        p.root += Vec3(0.2 * t, 0.05 * std::sin(6 * t), -0.1 * t);
        p.rotations[0] = Quat(Eigen::AngleAxisd(2.5 * t, Vec3::UnitY())); // past 90°: Euler continuity matters
        p.rotations[1] = Quat(Eigen::AngleAxisd(1.2 * std::sin(4 * t), Vec3(0, 0, 1)));
        p.rotations[2] = Quat(Eigen::AngleAxisd(0.8 * t, Vec3(1, 0.2, 0).normalized()));
        frames.push_back(p);
    }
    return frames;
}

fs::path tempPath(const std::string &name)
{
    return fs::temp_directory_path() / ("linea_fbx_" + std::to_string(::getpid()) + "_" + name);
}

/** Our FK of every joint at the given frames, in the JSON the Blender check script reads. */
void writeExpected(const Character &c, const std::vector<Pose> &frames, double fps, const std::vector<int> &at,
                   const fs::path &path)
{
    nlohmann::json j;
    j["height"] = c.height;
    j["fps"] = fps;
    j["joints"] = c.skeleton.names;
    for (int f : at) {
        nlohmann::json positions = nlohmann::json::array();
        for (const Vec3 &p : worldPositions(c.skeleton, frames[f]))
            positions.push_back({p.x(), p.y(), p.z()});
        j["frames"][std::to_string(f)] = positions;
    }
    std::ofstream(path) << j.dump();
}

} // namespace

TEST_CASE("FBX Euler angles reproduce the rotation and stay continuous")
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    Vec3 previous = Vec3::Zero();
    for (int i = 0; i < 500; ++i) {
        const Quat q = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
        const Vec3 e = eulerXYZDegrees(q, previous);
        const double k = M_PI / 180.0;
        const Quat back = Eigen::AngleAxisd(e.z() * k, Vec3::UnitZ()) * Eigen::AngleAxisd(e.y() * k, Vec3::UnitY()) *
                          Eigen::AngleAxisd(e.x() * k, Vec3::UnitX());
        CHECK(std::abs(back.dot(q)) == Approx(1.0).margin(1e-9));
        previous = e;
    }
    SECTION("at gimbal lock")
    {
        for (double x : {0.0, 0.7, -1.9})
            for (double y : {M_PI / 2, -M_PI / 2}) {
                const Quat q = Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(y, Vec3::UnitY()) *
                               Eigen::AngleAxisd(x, Vec3::UnitX());
                const Vec3 e = eulerXYZDegrees(q, Vec3(10, 0, 0));
                const double k = M_PI / 180.0;
                const Quat back = Eigen::AngleAxisd(e.z() * k, Vec3::UnitZ()) *
                                  Eigen::AngleAxisd(e.y() * k, Vec3::UnitY()) *
                                  Eigen::AngleAxisd(e.x() * k, Vec3::UnitX());
                CHECK(std::abs(back.dot(q)) == Approx(1.0).margin(1e-9));
            }
    }
    SECTION("a slow spin never jumps between frames")
    {
        Vec3 prev = Vec3::Zero();
        for (int f = 0; f <= 720; ++f) {
            const Quat q(Eigen::AngleAxisd(f * M_PI / 180.0, Vec3(0.3, 1, 0.2).normalized()));
            const Vec3 e = eulerXYZDegrees(q, prev);
            if (f > 0)
                CHECK((e - prev).cwiseAbs().maxCoeff() < 45.0); // no flips to the other solution
            prev = e;
        }
    }
}

TEST_CASE("the FBX encoder writes the 7.4 binary header, null records and footer")
{
    fbx::Node parent("Parent", std::int32_t(5));
    parent.add("Child", std::string("x"), std::vector<double>{1, 2, 3});
    const std::string bytes = fbx::encodeBinary({parent});
    REQUIRE(bytes.size() > 27);
    CHECK(bytes.compare(0, 21, std::string("Kaydara FBX Binary  \0", 21)) == 0);
    CHECK(static_cast<unsigned char>(bytes[21]) == 0x1a);
    std::uint32_t version;
    std::memcpy(&version, bytes.data() + 23, 4);
    CHECK(version == 7400);
    std::uint32_t endOffset;
    std::memcpy(&endOffset, bytes.data() + 27, 4);
    // The parent's record ends after its child and the 13-byte null record that closes the list.
    CHECK(bytes.compare(endOffset - 13, 13, std::string(13, '\0')) == 0);
    CHECK(bytes.compare(endOffset, 13, std::string(13, '\0')) == 0); // top-level terminator
    const unsigned char tail[4] = {0x75, 0x8f, 0x29, 0x0b};
    CHECK(std::memcmp(bytes.data() + bytes.size() - 4, tail, 4) == 0);
}

TEST_CASE("FBX export refuses bad input with a clear error")
{
    const Character c = bentArm();
    std::vector<Pose> none;
    FbxExportInput in{&c, none, 24};
    CHECK_FALSE(buildFbx(in).ok());
    std::vector<Pose> frames = wavingFrames(c.skeleton, 3);
    frames[1].rotations.pop_back();
    in.frames = frames;
    const auto r = buildFbx(in);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message().find("skeleton") != std::string::npos);
    frames = wavingFrames(c.skeleton, 3);
    in.frames = frames;
    CHECK_FALSE(writeFbx(in, "/nonexistent-folder/out.fbx").ok());
    bool cancelled = false;
    const auto c2 = buildFbx(in, [&](double) { return cancelled = false; });
    REQUIRE_FALSE(c2.ok());
    CHECK(c2.message() == "export cancelled");
}

TEST_CASE("Assimp reads our FBX back with every joint and one key a frame")
{
    const Character c = bentArm();
    const auto frames = wavingFrames(c.skeleton, 30);
    const auto bytes = buildFbx({&c, frames, 30});
    REQUIRE(bytes.ok());
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFileFromMemory(bytes->data(), bytes->size(), 0, "fbx");
    if (std::getenv("LINEA_KEEP_TEST_FILES"))
        std::ofstream(tempPath("assimp.fbx"), std::ios::binary) << *bytes;
    INFO(importer.GetErrorString());
    REQUIRE(scene != nullptr);
    for (const auto &name : c.skeleton.names)
        CHECK(scene->mRootNode->FindNode(name.c_str()) != nullptr);
    REQUIRE(scene->mNumAnimations == 1);
    const aiAnimation *anim = scene->mAnimations[0];
    CHECK(anim->mNumChannels == static_cast<unsigned>(c.skeleton.size()));
    for (unsigned i = 0; i < anim->mNumChannels; ++i)
        CHECK(anim->mChannels[i]->mNumRotationKeys == frames.size());
    REQUIRE(scene->mNumMeshes == 1);
    CHECK(scene->mMeshes[0]->mNumBones >= 3);
}

TEST_CASE("Blender's FBX parser accepts our file's structure")
{
    const auto python = linea::test::findProgram("python3");
    if (!python || !fs::exists(kBlenderAddon / "parse_fbx.py")) {
        WARN("skipped: python3 or Blender's io_scene_fbx add-on is not installed (apt-get install blender)");
        return;
    }
    const Character c = bentArm();
    const auto frames = wavingFrames(c.skeleton, 12);
    const fs::path file = tempPath("structure.fbx");
    REQUIRE(writeFbx({&c, frames, 24}, file).ok());
    const auto run = linea::test::runTool(
        {python->string(), std::string(LINEA_SOURCE_DIR) + "/tests/blender/parse_fbx_check.py", kBlenderAddon.string(),
         file.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("objects Model 5") != std::string::npos); // four joints and the mesh
    CHECK(run.output.find("objects AnimationCurve") != std::string::npos);
    fs::remove(file);
}

TEST_CASE("Blender imports our FBX with the joints where our FK puts them")
{
    const auto blender = linea::test::findProgram("blender");
    if (!blender) {
        WARN("skipped: Blender is not installed (apt-get install blender); CI installs it");
        return;
    }
    const Character c = bentArm();
    const auto frames = wavingFrames(c.skeleton, 40);
    const fs::path file = tempPath("blender.fbx"), expected = tempPath("blender.json");
    REQUIRE(writeFbx({&c, frames, 30}, file).ok());
    writeExpected(c, frames, 30, {0, 13, 27, 39}, expected);
    const auto run = linea::test::runBlenderScript(
        *blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_fbx.py", {file.string(), expected.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("check_fbx: ok") != std::string::npos);
    fs::remove(file);
    fs::remove(expected);
}

TEST_CASE("Blender imports the mannequin's FBX as one skinned armature of every joint")
{
    const auto blender = linea::test::findProgram("blender");
    if (!blender) {
        WARN("skipped: Blender is not installed (apt-get install blender); CI installs it");
        return;
    }
    const Character c = makeMannequin();
    std::vector<Pose> frames;
    for (int f = 0; f < 24; ++f) {
        Pose p = Pose::rest(c.skeleton);
        p.root += Vec3(0, -0.1 * std::sin(f / 4.0), 0.05 * f);
        for (int j = 1; j < c.skeleton.size(); ++j)
            p.rotations[j] = Quat(Eigen::AngleAxisd(0.15 * std::sin(f / 3.0 + j), Vec3(j % 3, 1, j % 2).normalized()));
        frames.push_back(p);
    }
    const fs::path file = tempPath("mannequin.fbx"), expected = tempPath("mannequin.json");
    REQUIRE(writeFbx({&c, frames, 24}, file).ok());
    writeExpected(c, frames, 24, {0, 11, 23}, expected);
    const auto run = linea::test::runBlenderScript(
        *blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_fbx.py", {file.string(), expected.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("check_fbx: ok {\"bones\": " + std::to_string(c.skeleton.size())) != std::string::npos);
    fs::remove(file);
    fs::remove(expected);
}

TEST_CASE("Blender imports a stood-up BCN_Epileptic.X's FBX standing, its joints where our FK puts them")
{
    const auto blender = linea::test::findProgram("blender");
    if (!blender) {
        WARN("skipped: Blender is not installed (apt-get install blender); CI installs it");
        return;
    }
    // Its file lays it on its back; with its extremities given, Linea stands it up (the turn in
    // its root's rest rotation and its bind-pose mesh). The re-export must open standing.
    auto c = loadCharacter(std::string(LINEA_ASSIMP_MODELS) + "/X/BCN_Epileptic.X", ".",
                           {{"root", "B_LowerPelvis"},
                            {"head", "B_Root_Neck_H"},
                            {"left_hand", "B_Hand_Left"},
                            {"right_hand", "B_Hand_Right"},
                            {"left_foot", "B_Ankle_Left"},
                            {"right_foot", "B_Ankle_Right"}});
    REQUIRE(c.ok());
    REQUIRE(c->uprightRotation.angularDistance(Quat::Identity()) > 1.5);
    std::vector<Pose> frames;
    for (int f = 0; f < 12; ++f) {
        Pose p = Pose::rest(c->skeleton);
        p.root += Vec3(0.02 * f, 0, 0);
        for (int j = 0; j < c->skeleton.size(); ++j)
            p.rotations[j] = Quat(Eigen::AngleAxisd(0.1 * std::sin(f / 3.0 + j), Vec3(j % 3, 1, j % 2).normalized()));
        frames.push_back(p);
    }
    // Standing in our Y-up world: the head above the feet.
    const auto rest = worldPositions(c->skeleton, frames[0]);
    CHECK(rest[c->humanoid->joint(Extremity::Head)].y() - rest[c->humanoid->joint(Extremity::LeftFoot)].y() >
          0.7 * c->height);
    const fs::path file = tempPath("epileptic.fbx"), expected = tempPath("epileptic.json");
    REQUIRE(writeFbx({&*c, frames, 24}, file).ok());
    writeExpected(*c, frames, 24, {0, 5, 11}, expected);
    const auto run = linea::test::runBlenderScript(
        *blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_fbx.py", {file.string(), expected.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("check_fbx: ok {\"bones\": " + std::to_string(c->skeleton.size())) != std::string::npos);
    fs::remove(file);
    fs::remove(expected);
}
