// Rigs at and past Linea's limits (docs/robustness.md): a hierarchy of 100,000 nested joints and
// a rig of 50,000 joints are refused with their numbers, through Assimp (in linea-import) and
// through our own BVH reader; a rig of 2,000 leaves gets a bounded set of body lines; joint
// names with spaces, colons and non-ASCII letters import, save and read back.
#include "character/character.h"
#include "io/bvhreader.h"
#include "project/projectio.h"
#include "skeleton/bodylines.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace linea;
namespace fs = std::filesystem;

namespace {

/** A BVH chain of `depth` joints below the root, each one a child of the one before. */
std::string nestedBvh(int depth)
{
    std::string s = "HIERARCHY\nROOT root\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
    for (int i = 0; i < depth; ++i)
        s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    s += "End Site\n{\nOFFSET 0 1 0\n}\n";
    for (int i = 0; i <= depth; ++i)
        s += "}\n";
    s += "MOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0";
    for (int i = 0; i < depth; ++i)
        s += " 0 0 0";
    return s + "\n";
}

/** A BVH root with `joints` children side by side, each ending in an end site. */
std::string wideBvh(int joints)
{
    std::string s = "HIERARCHY\nROOT root\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
    for (int i = 0; i < joints; ++i)
        s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET " + std::to_string(0.01 * i) +
             " 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n";
    s += "}\nMOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0";
    for (int i = 0; i < joints; ++i)
        s += " 0 0 0";
    return s + "\n";
}

struct TempFile {
    fs::path path;
    TempFile(const std::string &name, const std::string &bytes)
        : path(fs::temp_directory_path() / ("linea_riglimits_" + std::to_string(::getpid()) + "_" + name))
    {
        std::ofstream(path, std::ios::binary) << bytes;
    }
    ~TempFile() { fs::remove(path); }
};

} // namespace

TEST_CASE("a rig of 100,000 nested joints is refused naming the depth, and the next import works",
          "[badinput][limits][import]")
{
    // Assimp read it on linea-import's large stack (on 8 MB it overflowed: "Assimp crashed").
    const TempFile deep("deep.bvh", nestedBvh(100000));
    const auto c = importCharacter(deep.path);
    REQUIRE_FALSE(c.ok());
    CHECK(c.message() == "cannot import '" + deep.path.string() +
                             "': its nodes nest more than 1008 deep; Linea poses chains of up to 1000 joints");
    // Our own BVH reader (motion import) stops while reading: its recursion overflowed the stack.
    const auto clip = parseBvh(nestedBvh(100000));
    REQUIRE_FALSE(clip.ok());
    CHECK(clip.message() == "BVH line 4006: joints nested more than 1000 deep; Linea poses chains of up to that");
    CHECK(importCharacter(std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh").ok());

    // A chain at the limit is a rig like any other.
    const TempFile longest("longest.bvh", nestedBvh(kMaxJointDepth - 2)); // + root and end site
    const auto rope = importCharacter(longest.path);
    REQUIRE(rope.ok());
    CHECK(rope->skeleton.size() == kMaxJointDepth);
    CHECK(parseBvh(nestedBvh(kMaxJointDepth - 2)).ok());
}

TEST_CASE("a rig of 50,000 joints is refused naming the count", "[badinput][limits][import]")
{
    const TempFile wide("wide.bvh", wideBvh(50000));
    const auto c = importCharacter(wide.path);
    REQUIRE_FALSE(c.ok());
    // Each joint's end site is a joint too, but j0's: at OFFSET 0 1 0 like j0 itself, beside
    // other leaves, it is the stub Linea's BVH export writes there (docs/export.md), no joint.
    CHECK(c.message() == "cannot import '" + wide.path.string() +
                             "': it has 100000 joints; Linea poses rigs of up to 10000");
    const auto clip = parseBvh(wideBvh(50000));
    REQUIRE_FALSE(clip.ok());
    CHECK(clip.message().find("more than 10000 joints; Linea poses rigs of up to that") != std::string::npos);
}

TEST_CASE("a rig of 2,000 leaves gets the lines between its 32 farthest ends, at once", "[limits][import]")
{
    // Every pair of 2,000 ends took 46 s and 2.8 GB; 50,000 never finished.
    const TempFile wide("leaves.bvh", wideBvh(2000));
    const auto start = std::chrono::steady_clock::now();
    const auto c = importCharacter(wide.path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(c.ok());
    CHECK(c->bodyLines.size() == 32 * 31 / 2);
    CHECK(seconds < 60); // generous; the point is that it ends
    // The farthest ends: the joints laid out last along +X (offsets 0.01 * i).
    CHECK(c->findBodyLine("EndSite_j1998-EndSite_j1999") != nullptr);
    CHECK(c->findBodyLine("EndSite_j0-EndSite_j1") == nullptr);
}

TEST_CASE("joint names with spaces, colons and non-ASCII letters import and survive a project round trip",
          "[limits][import]")
{
    const std::string file = std::string(LINEA_TEST_DATA_DIR) + "/rigs/joint-names.gltf";
    const auto c = importCharacter(file);
    REQUIRE(c.ok());
    const std::vector<std::string> names = {"mixamorig:Hips", "mixamorig:Spine", "left arm", "Épaule gauche",
                                            "肩", "Рука", "tip: end"};
    CHECK(c->skeleton.names == names);
    REQUIRE_FALSE(c->bodyLines.empty());
    CHECK(c->bodyLines.front().id == "mixamorig:Hips-tip: end");

    Project project;
    project.character = file;
    Keyframe key;
    key.pose = PoseData{};
    for (const std::string &name : names)
        key.pose->rotations.emplace(name, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())));
    project.keyframes.push_back(key);
    const auto back = parseProject(serializeProject(project));
    REQUIRE(back.ok());
    REQUIRE(back->keyframes[0].pose.has_value());
    for (const std::string &name : names)
        CHECK(back->keyframes[0].pose->rotations.count(name) == 1);
}
