// Our BVH checked by an independent reader: Blender 3.4's importer, run headless.
#include "bvh_test_support.h"

#include "../support/externaltools.h"
#include "character/character.h"
#include "io/atomicfile.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace linea;

namespace {

/** EXPECTED.json for check_bvh.py: our FK world positions of every joint at the given frames. */
std::string expectedJson(const Skeleton &s, const std::vector<Pose> &poses, const std::vector<int> &frames)
{
    const auto names = bvhJointNames(s);
    const auto endSites = bvhEndSites(s);
    nlohmann::json j;
    j["height"] = test::restHeight(s);
    for (int i = 0; i < s.size(); ++i) {
        const bool tail = endSites[i];
        j["joints"].push_back({{"name", names[i]},
                               {"bone", tail ? names[s.parents[i]] : names[i]},
                               {"at", tail ? "tail" : "head"}});
    }
    for (int f : frames) {
        nlohmann::json rows = nlohmann::json::array();
        for (const Vec3 &p : worldPositions(s, poses[f]))
            rows.push_back({p.x(), p.y(), p.z()});
        j["frames"][std::to_string(f)] = rows;
    }
    return j.dump();
}

void checkWithBlender(const std::string &label, const Skeleton &s, const std::vector<Pose> &poses, double fps,
                      const std::vector<int> &frames)
{
    const auto blender = test::findProgram("blender");
    if (!blender) {
        WARN("Blender is not installed: skipping the Blender BVH check of " << label
                                                                            << " (apt-get install blender)");
        return;
    }
    const auto dir =
        std::filesystem::temp_directory_path() / ("linea_blender_bvh_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto bvh = dir / (label + ".bvh");
    const auto json = dir / (label + ".json");
    BvhWriteOptions options;
    options.fps = fps;
    REQUIRE(writeBvhFile(
                bvh, s, static_cast<int>(poses.size()), [&](int i, Pose &out) { out = poses[i]; }, options)
                .ok());
    REQUIRE(writeFileAtomically(json, expectedJson(s, poses, frames)).ok());
    const auto run =
        test::runBlenderScript(*blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_bvh.py",
                               {bvh.string(), json.string()});
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("check_bvh: ok") != std::string::npos);
    std::filesystem::remove_all(dir);
}

} // namespace

TEST_CASE("Blender imports our mannequin BVH with our world joint positions", "[blender]")
{
    const Character m = makeMannequin();
    std::mt19937 rng(21);
    std::vector<Pose> poses;
    for (int f = 0; f < 30; ++f)
        poses.push_back(test::randomPose(m.skeleton, rng, 2.5, 0.5));
    checkWithBlender("mannequin", m.skeleton, poses, 24, {0, 1, 7, 15, 29});
}

TEST_CASE("Blender imports our BVH of a rig with turned rest joints with our positions", "[blender]")
{
    std::mt19937 rng(8);
    std::normal_distribution<double> n;
    auto randomRotation = [&] { return Quat(n(rng), n(rng), n(rng), n(rng)).normalized(); };
    Skeleton s;
    s.addJoint("pelvis", -1, Vec3(0, 90, 0), randomRotation());
    const int spine = s.addJoint("spine", 0, Vec3(0, 20, 5), randomRotation());
    const int head = s.addJoint("head", spine, Vec3(2, 30, 0), randomRotation());
    s.addJoint("head_end", head, Vec3(0, 15, 0), randomRotation());
    const int arm = s.addJoint("left arm", spine, Vec3(20, 25, 0), randomRotation());
    s.addJoint("hand", arm, Vec3(30, 0, 10), randomRotation());
    s.addJoint("thumb", arm, Vec3(25, 5, 10), randomRotation());
    std::vector<Pose> poses;
    for (int f = 0; f < 12; ++f)
        poses.push_back(test::randomPose(s, rng, 2.5, 20));
    checkWithBlender("turned", s, poses, 30, {0, 5, 11});
}

TEST_CASE("Blender imports our rewrite of CMU 01_01 with the clip's joint positions", "[blender]")
{
    auto clip = readBvh(std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh");
    REQUIRE(clip.ok());
    clip->frames.resize(400);
    checkWithBlender("cmu0101", clip->skeleton, clip->frames, clip->fps(), {0, 133, 399});
}
