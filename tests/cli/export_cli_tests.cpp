#include "clirunner.h"

#include "anim/posedata.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "io/bvhreader.h"
#include "project/projectio.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <random>

using linea::test::runCli;
using namespace linea;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir()
    {
        static int n = 0;
        path = fs::temp_directory_path() /
               ("linea_export_cli_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

/** A mannequin project with posed keyframes at 0 (ease out), 12 (linear), 30 (ease in-out) and 47. */
Project posedProject()
{
    const Character m = makeMannequin();
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(-1, 1);
    Project p;
    p.fps = 24;
    p.length = 48;
    for (int frame : {0, 12, 30, 47}) {
        Pose pose = Pose::rest(m.skeleton);
        pose.root += Vec3(u(rng), 0.1 * u(rng), u(rng));
        for (Quat &q : pose.rotations)
            q = Quat(Eigen::AngleAxisd(1.2 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
        Keyframe k;
        k.frame = frame;
        k.interpolation = frame == 0    ? Interpolation::EaseOut
                          : frame == 12 ? Interpolation::Linear
                          : frame == 30 ? Interpolation::EaseInOut
                                        : Interpolation::Smooth;
        k.pose = toPoseData(m.skeleton, pose);
        p.keyframes.push_back(k);
    }
    return p;
}

fs::path writeProject(const TempDir &dir, const Project &p)
{
    const fs::path path = dir.path / "scene.linea";
    REQUIRE(saveProject(p, path).ok());
    return path;
}

/** Largest distance of the file's FK at file frame f from our sampled FK at project frame t. */
/** Largest distance, in the rig's units, between our frame t and the file's frame f (in cm by default). */
double frameError(const BvhClip &clip, int f, const Skeleton &s, const BakedSequence &seq, double t,
                  double fileUnitsPerRigUnit = 100)
{
    auto ours = worldPositions(s, samplePose(seq, t));
    for (Vec3 &p : ours)
        p *= fileUnitsPerRigUnit;
    const auto theirs = worldPositions(clip.skeleton, clip.frames[f]);
    double worst = 0;
    for (int j = 0; j < s.size(); ++j) {
        int c = clip.skeleton.find(s.names[j]);
        if (c < 0)
            c = clip.skeleton.find(std::string(kBvhEndSitePrefix) + s.names[s.parents[j]]);
        REQUIRE(c >= 0);
        worst = std::max(worst, (ours[j] - theirs[c]).norm());
    }
    return worst / fileUnitsPerRigUnit;
}

void checkBadInput(const linea::test::CliRun &run, const std::string &expected)
{
    INFO(run.err);
    CHECK(run.exitCode == 2);
    CHECK(run.err.rfind("error: ", 0) == 0);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(run.err.find(expected) != std::string::npos);
}

} // namespace

TEST_CASE("linea-cli export --help describes the options")
{
    const auto run = runCli({"export", "--help"});
    CHECK(run.exitCode == 0);
    for (const char *word : {"-o", "--fps", "--range", ".bvh", "--units", "cm", "source"})
        CHECK(run.out.find(word) != std::string::npos);
}

TEST_CASE("linea-cli export writes every frame of the sequence as BVH")
{
    TempDir dir;
    const Project project = posedProject();
    const fs::path in = writeProject(dir, project);
    const fs::path out = dir.path / "scene.bvh";
    const auto run = runCli({"export", in.string(), "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.empty());
    auto clip = readBvh(out);
    REQUIRE(clip.ok());
    REQUIRE(clip->frames.size() == 48);
    CHECK(std::abs(clip->fps() - 24) < 1e-6);
    const Character m = makeMannequin();
    auto seq = bakeProject(m, project);
    REQUIRE(seq.ok());
    for (int f = 0; f < 48; ++f)
        CHECK(frameError(*clip, f, m.skeleton, *seq, f) < 1e-6 * m.height);
    // The keyframes themselves, exactly as stored (in centimetres).
    const auto key = worldPositions(m.skeleton, toPose(m.skeleton, *project.keyframes[1].pose));
    CHECK((worldPositions(clip->skeleton, clip->frames[12])[0] - 100 * key[0]).norm() < 1e-6);
}

TEST_CASE("linea-cli export --units writes metres or the rig's own numbers, and refuses what it cannot")
{
    TempDir dir;
    const Project project = posedProject();
    const fs::path in = writeProject(dir, project);
    const Character m = makeMannequin();
    auto seq = bakeProject(m, project);
    REQUIRE(seq.ok());
    for (const char *units : {"m", "source"}) {
        const fs::path out = dir.path / (std::string(units) + ".bvh");
        const auto run = runCli({"export", in.string(), "-o", out.string(), "--units", units});
        INFO(run.err);
        REQUIRE(run.exitCode == 0);
        CHECK(run.out.find("1 unit = 1 m") != std::string::npos);
        auto clip = readBvh(out);
        REQUIRE(clip.ok());
        for (int f : {0, 12, 47})
            CHECK(frameError(*clip, f, m.skeleton, *seq, f, 1.0) < 1e-6 * m.height);
    }
    checkBadInput(runCli({"export", in.string(), "-o", (dir.path / "a.bvh").string(), "--units", "inch"}),
                  "--units must be m, cm or source");
    checkBadInput(runCli({"export", in.string(), "-o", (dir.path / "a.glb").string(), "--units", "cm"}),
                  "metres by definition");
    // A BVH rig does not say its unit: its own numbers, or an error that says why.
    Project cmu = project;
    cmu.character = std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh";
    cmu.keyframes.clear();
    const fs::path cmuIn = dir.path / "cmu.linea";
    REQUIRE(saveProject(cmu, cmuIn).ok());
    const auto own = runCli({"export", cmuIn.string(), "-o", (dir.path / "cmu.bvh").string()});
    INFO(own.err);
    CHECK(own.exitCode == 0);
    CHECK(own.out.find("1 unit = 1 unit of the rig") != std::string::npos);
    checkBadInput(runCli({"export", cmuIn.string(), "-o", (dir.path / "cmu_cm.bvh").string(), "--units", "cm"}),
                  "does not say what its unit is");
    CHECK_FALSE(fs::exists(dir.path / "cmu_cm.bvh"));
}

TEST_CASE("linea-cli export lists the joints the BVH file renames")
{
    TempDir dir;
    Project p;
    p.character = std::string(LINEA_ASSIMP_MODELS) + "/FBX/huesitos.fbx";
    p.length = 3;
    const fs::path in = dir.path / "bones.linea";
    REQUIRE(saveProject(p, in).ok());
    const auto run = runCli({"export", in.string(), "-o", (dir.path / "bones.bvh").string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.find("note: joint 'Bone.001' is 'Bone_001' in the BVH file") != std::string::npos);
}

TEST_CASE("linea-cli export --range and --fps pick and resample frames")
{
    TempDir dir;
    const Project project = posedProject();
    const fs::path in = writeProject(dir, project);
    const Character m = makeMannequin();
    auto seq = bakeProject(m, project);
    REQUIRE(seq.ok());

    const fs::path ranged = dir.path / "range.bvh";
    REQUIRE(runCli({"export", in.string(), "-o", ranged.string(), "--range", "10:19"}).exitCode == 0);
    auto clip = readBvh(ranged);
    REQUIRE(clip.ok());
    REQUIRE(clip->frames.size() == 10);
    for (int f = 0; f < 10; ++f)
        CHECK(frameError(*clip, f, m.skeleton, *seq, 10 + f) < 1e-6 * m.height);

    const fs::path fast = dir.path / "fast.bvh";
    REQUIRE(runCli({"export", in.string(), "--output=" + fast.string(), "--fps", "60"}).exitCode == 0);
    clip = readBvh(fast);
    REQUIRE(clip.ok());
    REQUIRE(clip->frames.size() == 118); // 47 frames at 24 fps = 1.958 s, at 60 fps: 0..117
    CHECK(std::abs(clip->frameTime - 1.0 / 60) < 1e-10);
    for (int f : {0, 1, 2, 30, 57, 100, 117})
        CHECK(frameError(*clip, f, m.skeleton, *seq, f * 24.0 / 60.0) < 1e-6 * m.height);
}

TEST_CASE("linea-cli export solves keyframes whose poses are missing")
{
    TempDir dir;
    const fs::path out = dir.path / "solved.bvh";
    const auto run =
        runCli({"export", std::string(LINEA_TEST_DATA_DIR) + "/two_keyframes.linea", "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.find("warning") == std::string::npos);
    auto clip = readBvh(out);
    REQUIRE(clip.ok());
    REQUIRE(clip->frames.size() == 48);
    // The solved first keyframe is not the rest pose.
    double turned = 0;
    for (const Quat &q : clip->frames[0].rotations)
        turned = std::max(turned, q.angularDistance(Quat::Identity()));
    CHECK(turned > 0.05);
}

TEST_CASE("linea-cli export rejects bad input with one error line and writes no file")
{
    TempDir dir;
    const fs::path in = writeProject(dir, posedProject());
    const fs::path out = dir.path / "out.bvh";
    checkBadInput(runCli({"export", in.string()}), "needs an output file");
    checkBadInput(runCli({"export", "-o", out.string()}), "needs one project file");
    checkBadInput(runCli({"export", (dir.path / "missing.linea").string(), "-o", out.string()}),
                  "missing.linea");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--range", "5:48"}),
                  "0 <= A <= B <= 47");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--range", "9:3"}), "--range 9:3");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--range", "x"}),
                  "--range needs two frames");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--fps", "0"}), "--fps must be");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--fps", "24fps"}), "--fps must be");
    checkBadInput(runCli({"export", in.string(), "-o", (dir.path / "out.gltf").string()}),
                  "use a .glb file name");
    checkBadInput(runCli({"export", in.string(), "-o", (dir.path / "out.txt").string()}),
                  "cannot tell the format");
    checkBadInput(runCli({"export", in.string(), "-o", (dir.path / "no/such/dir/out.bvh").string()}),
                  "no/such/dir");
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--bogus"}), "unknown option --bogus");
    Project unknownCharacter = posedProject();
    unknownCharacter.character = "nothere.fbx";
    const fs::path bad = dir.path / "badchar.linea";
    REQUIRE(saveProject(unknownCharacter, bad).ok());
    checkBadInput(runCli({"export", bad.string(), "-o", out.string()}), "nothere.fbx");
    CHECK_FALSE(fs::exists(out));
    std::vector<std::string> leftovers;
    for (const auto &e : fs::directory_iterator(dir.path))
        leftovers.push_back(e.path().filename().string());
    std::sort(leftovers.begin(), leftovers.end());
    CHECK(leftovers == std::vector<std::string>{"badchar.linea", "scene.linea"});
}

TEST_CASE("a failed linea-cli export leaves the previous file untouched")
{
    TempDir dir;
    const fs::path in = writeProject(dir, posedProject());
    const fs::path out = dir.path / "keep.bvh";
    REQUIRE(runCli({"export", in.string(), "-o", out.string()}).exitCode == 0);
    const std::string before = linea::test::slurp(out);
    checkBadInput(runCli({"export", in.string(), "-o", out.string(), "--range", "0:99"}), "--range");
    CHECK(linea::test::slurp(out) == before);
}
