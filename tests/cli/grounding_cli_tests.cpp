// Grounding through linea-cli, as a user's file travels (issue 13): pins replayed by `solve`, the
// floor option kept, contacts found, and feet that stay planted between keys in the export.
#include "clirunner.h"

#include "anim/contacts.h"
#include "anim/posedata.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "io/bvhreader.h"
#include "project/projectio.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace linea;
using linea::test::runCli;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir()
    {
        static int n = 0;
        path = fs::temp_directory_path() / ("linea_grounding_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

/** Issue 13's C-stroke: head to left hand from the front, the spine and left arm bent sideways. */
Stroke headToLeftHandC(const Character &c)
{
    const BodyLine *line = c.findBodyLine("head-left_hand");
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(0.15, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke s;
    s.bodyLine = "head-left_hand";
    s.camera.target = {0, 0.5 * c.height, 0};
    s.camera.eye = s.camera.target + Vec3(0, 0, 3.2 * c.height);
    s.viewport = {1280, 720};
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 8; ++k)
            s.points.push_back(projectToPixels(
                s.camera, s.viewport,
                world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 8.0)));
    return s;
}

/** Key 0 at rest; key 24 posed by the C-stroke, holding `pins` (the key's and the stroke's). */
Project restThenStroke(const Character &c, const std::vector<JointPin> &pins)
{
    Project p;
    p.character = kMannequinSpec;
    p.length = 25;
    Keyframe a, b;
    a.frame = 0;
    b.frame = 24;
    b.pins = pins;
    b.strokes.push_back(headToLeftHandC(c));
    b.strokes.back().pins = pins;
    p.keyframes = {a, b};
    return p;
}

JointPin pinAtRest(const Character &c, const std::string &joint)
{
    return {joint, worldPositions(c.skeleton, Pose::rest(c.skeleton))[c.skeleton.find(joint)]};
}

Project solveWithCli(const TempDir &dir, const Project &p)
{
    const fs::path in = dir.path / "keys.linea", out = dir.path / "solved.linea";
    REQUIRE(saveProject(p, in).ok());
    const auto run = runCli({"solve", in.string(), "-o", out.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    auto solved = loadProject(out);
    REQUIRE(solved.ok());
    return *solved;
}

Vec3 jointIn(const Character &c, const Keyframe &key, const std::string &joint)
{
    REQUIRE(key.pose);
    return worldPositions(c.skeleton, toPose(c.skeleton, *key.pose))[c.skeleton.find(joint)];
}

/** The worst distance of either foot's joints (ankle, toes) from frame 0, over frames 0..24 of a clip. */
double worstFootDrift(const BvhClip &clip)
{
    double worst = 0;
    const auto first = worldPositions(clip.skeleton, clip.frames.at(0));
    for (const Pose &frame : clip.frames) {
        const auto now = worldPositions(clip.skeleton, frame);
        for (const char *name : {"LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase"})
            if (const int j = clip.skeleton.find(name); j >= 0)
                worst = std::max(worst, (now[j] - first[j]).norm());
    }
    return worst;
}

} // namespace

TEST_CASE("linea-cli solve replays pins: the stroke and the keyframe keep them, contacts are found", "[grounding]")
{
    const Character c = makeMannequin();
    const std::vector<JointPin> pins = {pinAtRest(c, "RightHand"), pinAtRest(c, "RightFoot")};
    TempDir dir;
    Project p = restThenStroke(c, pins);
    p.floor = false; // the option travels with the file
    const Project solved = solveWithCli(dir, p);
    CHECK_FALSE(solved.floor);
    REQUIRE(solved.keyframes.size() == 2);
    const Keyframe &key = solved.keyframes[1];
    REQUIRE(key.strokes.size() == 1);
    REQUIRE(key.strokes[0].result);
    CHECK(key.strokes[0].pins == pins);
    CHECK(key.pins == pins);
    REQUIRE(key.pose);
    // Key 0 is the rest pose: it stands on the floor, both feet planted (ankles and toes).
    const Keyframe &rest = solved.keyframes[0];
    for (const char *joint : {"LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase"}) {
        INFO(joint);
        CHECK(std::any_of(rest.contacts.begin(), rest.contacts.end(), [&](const JointPin &k) { return k.joint == joint; }));
    }
    // A second solve of the solved file is the same file: the replay is deterministic.
    const Project again = solveWithCli(dir, solved);
    CHECK(again.keyframes[1].contacts == key.contacts);
    CHECK(again.keyframes[1].pose->root == key.pose->root);
}

// Depends on the lead's solver holding Stroke::pins (issue 13): marked may-fail until it does.
TEST_CASE("linea-cli solve holds a pinned joint where it was pinned", "[grounding]")
{
    const Character c = makeMannequin();
    const JointPin hand = pinAtRest(c, "RightHand");
    TempDir dir;
    const Project solved = solveWithCli(dir, restThenStroke(c, {hand}));
    const Vec3 held = jointIn(c, solved.keyframes[1], "RightHand");
    INFO("pinned hand moved by " << 100 * (held - hand.position).norm() / c.height << " % of the height");
    CHECK((held - hand.position).norm() <= 0.01 * c.height);
}

// Issue 13's bar: key 0 at rest, key 24 after the C-stroke. The lock needs the solve to plant the
// feet (the lead's solver, issue 13 "Contacts"): marked may-fail until it does.
TEST_CASE("key 0 at rest, key 24 after an upper-body stroke: the exported feet drift at most 1 % h over frames 0-24",
          "[grounding]")
{
    const Character c = makeMannequin();
    TempDir dir;
    const Project solved = solveWithCli(dir, restThenStroke(c, {}));
    const fs::path solvedPath = dir.path / "solved.linea", bvh = dir.path / "take.bvh";
    const auto run = runCli({"export", solvedPath.string(), "-o", bvh.string()});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    auto clip = readBvh(bvh);
    REQUIRE(clip.ok());
    REQUIRE(clip->frames.size() >= 25);
    clip->frames.resize(25);
    // The file's own height (units may be centimetres): the rest hierarchy's vertical extent.
    const auto rest = worldPositions(clip->skeleton, Pose::rest(clip->skeleton));
    double lo = rest[0].y(), hi = rest[0].y();
    for (const Vec3 &q : rest) {
        lo = std::min(lo, q.y());
        hi = std::max(hi, q.y());
    }
    const double drift = worstFootDrift(*clip) / (hi - lo);
    INFO("key 24's contacts: " << solved.keyframes[1].contacts.size() << "; worst foot drift "
                               << 100 * drift << " % of the height");
    CHECK(drift <= 0.01);
}
