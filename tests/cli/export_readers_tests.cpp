// End to end, as a user's file travels: keyframes made by strokes, solved and exported by
// linea-cli to BVH, FBX and GLB, then opened by readers we did not write (Blender, Assimp).
#include "clirunner.h"
#include "../support/externaltools.h"
#include "../support/stancepose.h"

#include "anim/posedata.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "io/bvhwriter.h"
#include "project/projectio.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace linea;
using linea::test::runCli;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir()
    {
        static int n = 0;
        path = fs::temp_directory_path() / ("linea_readers_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

/** A front camera framing the character's rest pose, in its own units. */
Camera frontCamera(const Character &c)
{
    const auto rest = worldPositions(c.skeleton, Pose::rest(c.skeleton));
    Vec3 lo = rest[0], hi = rest[0];
    for (const Vec3 &p : rest) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    Camera cam;
    cam.target = (lo + hi) / 2;
    cam.eye = cam.target + Vec3(0, 0, 3.2 * c.height);
    cam.fovDeg = 40;
    return cam;
}

/** A stroke through the projection of a body line of the character bent by `bend` radians. */
Stroke strokeFor(const Character &c, const std::string &lineId, double bend, const Camera &cam)
{
    const BodyLine *line = c.findBodyLine(lineId);
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke s;
    s.camera = cam;
    s.viewport = {1280, 720};
    s.bodyLine = lineId;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 8; ++k) {
            const Vec3 p = world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 8.0);
            s.points.push_back(projectToPixels(cam, s.viewport, p));
        }
    return s;
}

/** Three keyframes posed by strokes, solved by linea-cli; returns the solved project's path. */
fs::path solvedProject(const TempDir &dir, const std::string &characterSpec, const Character &c)
{
    Project p;
    p.character = characterSpec;
    p.fps = 24;
    p.length = 25;
    const Camera cam = frontCamera(c);
    const std::pair<int, double> keys[] = {{0, 0.0}, {12, 0.12}, {24, -0.1}};
    for (auto [frame, bend] : keys) {
        Keyframe k;
        k.frame = frame;
        // Eased segments, so the readers see the same ease curves as playback (frames 5 and 19).
        k.interpolation = frame == 0 ? Interpolation::EaseIn : Interpolation::EaseOut;
        k.strokes.push_back(strokeFor(c, "head-left_foot", bend, cam));
        if (frame == 12)
            k.strokes.push_back(strokeFor(c, "left_hand-right_hand", -bend, cam));
        p.keyframes.push_back(k);
    }
    const fs::path in = dir.path / "strokes.linea", out = dir.path / "solved.linea";
    REQUIRE(saveProject(p, in).ok());
    const auto run = runCli({"solve", in.string(), "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    return out;
}

/**
 * Our FK at some frames, for the Blender check scripts. BVH's script wants each joint as the head
 * or tail of a named bone: a leaf written as an End Site is its parent bone's tail.
 */
fs::path expectedPositions(const TempDir &dir, const Character &c, const Project &solved, bool forBvh)
{
    auto sequence = bakeProject(c, solved, nullptr); // what Linea shows: feet locked between keys
    REQUIRE(sequence.ok());
    nlohmann::json j;
    j["height"] = c.height;
    j["fps"] = solved.fps;
    j["joints"] = c.skeleton.names;
    if (forBvh) {
        // The BVH is in centimetres for a metre rig: imported at 0.01, Blender shows our metres.
        j["import_scale"] = c.metresPerUnit > 0 ? 0.01 / c.metresPerUnit : 1.0;
        const auto names = bvhJointNames(c.skeleton);
        const auto endSites = bvhEndSites(c.skeleton);
        j["joints"] = nlohmann::json::array();
        for (int i = 0; i < c.skeleton.size(); ++i)
            j["joints"].push_back({{"name", names[i]},
                                   {"bone", endSites[i] ? names[c.skeleton.parents[i]] : names[i]},
                                   {"at", endSites[i] ? "tail" : "head"}});
    }
    for (int f : {0, 5, 12, 19, 24}) {
        nlohmann::json positions = nlohmann::json::array();
        for (const Vec3 &p : worldPositions(c.skeleton, samplePose(*sequence, f)))
            positions.push_back({p.x(), p.y(), p.z()});
        j["frames"][std::to_string(f)] = positions;
    }
    const fs::path path = dir.path / (forBvh ? "expected_bvh.json" : "expected.json");
    std::ofstream(path) << j.dump();
    return path;
}

void checkWithAssimp(const fs::path &file, const Character &c, unsigned frames)
{
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(file.string(), 0);
    INFO(file.string() << ": " << importer.GetErrorString());
    REQUIRE(scene != nullptr);
    REQUIRE(scene->mNumAnimations >= 1);
    const aiAnimation *anim = scene->mAnimations[0];
    unsigned found = 0;
    for (const auto &name : c.skeleton.names)
        found += scene->mRootNode->FindNode(name.c_str()) != nullptr;
    // BVH turns leaf joints into End Sites that Assimp names after their parent.
    CHECK(found >= static_cast<unsigned>(c.skeleton.size()) - (file.extension() == ".bvh" ? 10u : 0u));
    for (unsigned i = 0; i < anim->mNumChannels; ++i)
        CHECK(anim->mChannels[i]->mNumRotationKeys == frames);
}

/** Solves a project with linea-cli; returns the solved project's path. */
fs::path solved(const TempDir &dir, const Project &p)
{
    const fs::path in = dir.path / "keys.linea", out = dir.path / "solved.linea";
    REQUIRE(saveProject(p, in).ok());
    const auto run = runCli({"solve", in.string(), "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    return out;
}

void exportAndCheck(const TempDir &dir, const fs::path &solvedPath, const Character &c)
{
    auto solved = loadProject(solvedPath);
    REQUIRE(solved.ok());
    const fs::path expected = expectedPositions(dir, c, *solved, false);
    const fs::path expectedBvh = expectedPositions(dir, c, *solved, true);
    const auto blender = linea::test::findProgram("blender");
    if (!blender)
        WARN("Blender checks skipped: Blender is not installed (apt-get install blender python3-numpy)");
    for (const char *ext : {".bvh", ".fbx", ".glb"}) {
        const fs::path out = dir.path / (std::string("sequence") + ext);
        const auto run = runCli({"export", solvedPath.string(), "-o", out.string()});
        INFO(ext << ": " << run.err);
        REQUIRE(run.exitCode == 0);
        checkWithAssimp(out, c, 25);
        if (!blender)
            continue;
        const std::string script = std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_" +
                                   (std::string(ext) == ".glb" ? "gltf" : std::string(ext + 1)) + ".py";
        const fs::path &want = std::string(ext) == ".bvh" ? expectedBvh : expected;
        const auto check = linea::test::runBlenderScript(*blender, script, {out.string(), want.string()});
        INFO(check.output);
        CHECK(check.exitCode == 0);
    }
}

void exportAndCheck(const std::string &spec, const Character &c)
{
    TempDir dir;
    exportAndCheck(dir, solvedProject(dir, spec, c), c);
}

/** The largest distance of either foot, over frames 0..24, from where it is at frame 0. */
double footDrift(const Character &c, const BakedSequence &sequence)
{
    const auto start = worldPositions(c.skeleton, samplePose(sequence, 0));
    double worst = 0;
    for (int f = 0; f <= 24; ++f) {
        const auto now = worldPositions(c.skeleton, samplePose(sequence, f));
        for (Extremity e : {Extremity::LeftFoot, Extremity::RightFoot})
            worst = std::max(worst, (now[c.humanoid->joint(e)] - start[c.humanoid->joint(e)]).norm());
    }
    return worst;
}

} // namespace

TEST_CASE("a stroke-made mannequin sequence opens in Blender and Assimp as BVH, FBX and GLB")
{
    exportAndCheck(kMannequinSpec, makeMannequin());
}

TEST_CASE("feet planted in two keys stay planted between them in BVH, FBX and GLB, read by Blender and Assimp")
{
    // Key 0 at rest, key 24 with the hips moved over the same footprints; linea-cli solve plants
    // the feet (contacts), export locks them. Blender must find the feet where Linea holds them.
    for (const std::string spec : {std::string(kMannequinSpec), std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh"}) {
        INFO(spec);
        auto c = loadCharacter(spec, ".");
        REQUIRE(c.ok());
        TempDir dir;
        const fs::path path = solved(dir, linea::test::restThenStance(*c, spec));
        auto project = loadProject(path);
        REQUIRE(project.ok());
        CHECK(project->keyframes[1].contacts.size() >= 2);
        auto locked = bakeProject(*c, *project), plain = bakeProject(c->skeleton, *project);
        REQUIRE(locked.ok());
        REQUIRE(plain.ok());
        INFO("foot drift over frames 0-24: " << 100 * footDrift(*c, *plain) / c->height << " % of the height unlocked, "
                                              << 100 * footDrift(*c, *locked) / c->height << " % locked");
        CHECK(footDrift(*c, *plain) > 0.015 * c->height);
        CHECK(footDrift(*c, *locked) <= 0.01 * c->height);
        exportAndCheck(dir, path, *c);
    }
}

TEST_CASE("a stroke-made sequence on CMU 01_01.bvh opens in Blender and Assimp as BVH, FBX and GLB")
{
    const std::string spec = std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh";
    auto c = loadCharacter(spec, ".");
    REQUIRE(c.ok());
    exportAndCheck(spec, *c);
}
