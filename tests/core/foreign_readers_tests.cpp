// Linea's exports read by readers we did not write, with their default settings: three.js'
// BVHLoader and FBXLoader (Node), the Maya community import script (tests/readers/
// maya_script_bvh.py re-implements how it reads a file) and Blender. Each rig's sequence goes
// the way a user's does: a project, exportAnimation with the default units, the file, the reader;
// the reader's world joint positions must be Linea's (times the unit scale) within 1e-4 of the
// height, at every frame for BVH and at sampled frames for FBX.
#include "exporttakes.h"

#include "../support/readerchecks.h"
#include "anim/sampler.h"
#include "export/exportanimation.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <iostream>
#include <iterator>
#include <numeric>

using namespace linea;
namespace fs = std::filesystem;

using namespace linea::test;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string &name)
    {
        path = fs::temp_directory_path() / ("linea_foreign_" + std::to_string(::getpid()) + "_" + name);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

/** EXPECTED.json: Linea's world joint positions at `frames`, in the file's units. */
fs::path writeExpected(const Take &take, const Exported &out, bool bvh, const std::vector<int> &frames,
                       const fs::path &dir)
{
    auto sequence = bakeProject(take.character, take.project);
    REQUIRE(sequence.ok());
    const auto json = test::expectedPositions(
        take.character.skeleton, bvh, take.character.height, take.project.fps, frames,
        [&](int f) { return samplePose(*sequence, f); }, out.summary.units.scale);
    const fs::path path = dir / (take.label + (bvh ? ".bvh.json" : ".fbx.json"));
    test::writeJson(path, json);
    return path;
}

std::vector<int> everyFrame(const Take &take)
{
    std::vector<int> frames(static_cast<size_t>(take.project.length));
    std::iota(frames.begin(), frames.end(), 0);
    return frames;
}

std::vector<int> sampledFrames(const Take &take)
{
    const int n = take.project.length;
    return {0, n / 5, n / 3, n / 2, (2 * n) / 3, n - 1};
}

void checkRun(const std::string &what, const test::ToolRun &run)
{
    INFO(what << ":\n" << run.output);
    CHECK(run.exitCode == 0);
    CHECK(test::reportedError(run.output) >= 0);
    // The figures the closing note quotes: ctest shows them with -V.
    std::cout << what << ": " << run.output.substr(run.output.rfind(": ok ") + 5);
}

void checkBvhReaders(const Take &take)
{
    TempDir dir(take.label);
    const Exported bvh = exportTake(take, ExportFormat::Bvh, dir.path);
    const fs::path expected = writeExpected(take, bvh, true, everyFrame(take), dir.path);
    checkRun(take.label + " BVH, Maya import script (defaults)", test::runMayaScriptCheck(bvh.file, expected));
    std::string why;
    const auto node = test::findNode(why);
    if (!node) {
        WARN("three.js BVHLoader check of " << take.label << " skipped: " << why);
        return;
    }
    checkRun(take.label + " BVH, three.js BVHLoader", test::runThreeCheck(*node, "bvh", bvh.file, expected));
}

void checkFbxReader(const Take &take)
{
    std::string why;
    const auto node = test::findNode(why);
    if (!node) {
        WARN("three.js FBXLoader check of " << take.label << " skipped: " << why);
        return;
    }
    TempDir dir(take.label + "_fbx");
    const Exported fbx = exportTake(take, ExportFormat::Fbx, dir.path);
    const fs::path expected = writeExpected(take, fbx, false, sampledFrames(take), dir.path);
    checkRun(take.label + " FBX, three.js FBXLoader", test::runThreeCheck(*node, "fbx", fbx.file, expected));
}

} // namespace

TEST_CASE("three.js and the Maya import script read the mannequin's BVH and FBX in cm as Linea shows it",
          "[readers]")
{
    const Take take = randomTake("mannequin", makeMannequin(), 73, 41);
    const Exported bvh = exportTake(take, ExportFormat::Bvh, fs::temp_directory_path());
    CHECK(bvh.summary.units.scale == 100); // metres, written in centimetres
    fs::remove(bvh.file);
    checkBvhReaders(take);
    checkFbxReader(take);
}

TEST_CASE("three.js and the Maya import script read CMU 01_01 exported by Linea, every frame", "[readers]")
{
    const Take take = mocapTake("cmu0101", kModels + "/BVH/01_01.bvh");
    CHECK(take.project.length == 2752);
    checkBvhReaders(take);
    checkFbxReader(take);
}

TEST_CASE("three.js and the Maya import script read Boxing_Toes exported by Linea, every frame", "[readers]")
{
    const Take take = mocapTake("boxing", kModels + "/BVH/Boxing_Toes.bvh");
    checkBvhReaders(take);
    checkFbxReader(take);
}

TEST_CASE("three.js and the Maya import script read an Assimp test FBX rig exported by Linea", "[readers]")
{
    // huesitos.fbx: one root (animation_with_skeleton.fbx has two, which BVH cannot hold).
    auto rig = loadCharacter(kModels + "/FBX/huesitos.fbx", ".");
    REQUIRE(rig.ok());
    const Take take = randomTake("fbxrig", std::move(*rig), 61, 43);
    checkBvhReaders(take);
    checkFbxReader(take);
}

TEST_CASE("Blender imports the mannequin's cm BVH at scale 0.01 and its m BVH at 1 as Linea shows it",
          "[blender][readers]")
{
    const auto blender = test::findProgram("blender");
    if (!blender) {
        WARN("Blender is not installed: skipping the Blender BVH unit check (apt-get install blender)");
        return;
    }
    const Take take = randomTake("mannequin_blender", makeMannequin(), 25, 44);
    TempDir dir("blender");
    auto sequence = bakeProject(take.character, take.project);
    REQUIRE(sequence.ok());
    for (ExportUnits units : {ExportUnits::Default, ExportUnits::Metres}) {
        const Exported bvh = exportTake(take, ExportFormat::Bvh, dir.path, units);
        // Positions as Blender should show them: metres, whatever the file's unit.
        auto json = test::expectedPositions(take.character.skeleton, true, take.character.height, take.project.fps,
                                            {0, 7, 13, 24}, [&](int f) { return samplePose(*sequence, f); });
        json["import_scale"] = bvh.summary.units.metresPerUnit;
        const fs::path expected = dir.path / (std::string(unitsName(units)) + ".json");
        test::writeJson(expected, json);
        checkRun("mannequin BVH in " + describeFileUnit(bvh.summary.units) + ", Blender",
                 test::runBlenderScript(*blender, std::string(LINEA_SOURCE_DIR) + "/tests/blender/check_bvh.py",
                                        {bvh.file.string(), expected.string()}));
    }
}

TEST_CASE("the reader checks catch the layouts readers disagree on", "[readers]")
{
    // Negative controls: files that some reader misreads must fail that reader's check.
    const Take take = randomTake("controls", makeMannequin(), 13, 45);
    TempDir dir("controls");
    const Exported bvh = exportTake(take, ExportFormat::Bvh, dir.path);
    const fs::path expected = writeExpected(take, bvh, true, everyFrame(take), dir.path);
    std::string text;
    {
        std::ifstream in(bvh.file);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto variant = [&](const std::string &name, std::string body) {
        const fs::path path = dir.path / name;
        std::ofstream(path) << body;
        return path;
    };
    // Lines without the trailing space: the script drops each frame's last value.
    std::string noTrailing = text;
    for (size_t at; (at = noTrailing.find(" \n")) != std::string::npos;)
        noTrailing.erase(at, 1);
    CHECK(test::runMayaScriptCheck(variant("no_trailing.bvh", noTrailing), expected).exitCode == 1);
    // A joint name Maya refuses.
    std::string colon = text;
    colon.replace(colon.find("JOINT Spine\n"), 12, "JOINT my:Spine\n");
    CHECK(test::runMayaScriptCheck(variant("colon.bvh", colon), expected).exitCode == 1);
    // The root's rest height in its OFFSET as well as in its channels: three.js adds the two.
    std::string offset = text;
    const std::string zero = "OFFSET 0.00000000 0.00000000 0.00000000";
    offset.replace(offset.find(zero), zero.size(), "OFFSET 0.00000000 95.00000000 0.00000000");
    std::string why;
    if (const auto node = test::findNode(why))
        CHECK(test::runThreeCheck(*node, "bvh", variant("offset.bvh", offset), expected).exitCode == 1);
    else
        WARN("three.js control skipped: " << why);
}
