#include "bvh_test_support.h"

#include "character/character.h"
#include "io/bvhreader.h"
#include "io/bvhwriter.h"
#include "io/euler.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

using namespace linea;
using linea::test::maxWorldError;
using linea::test::randomPose;

namespace {

const std::string kCmu0101 = std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh";

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::string trim(const std::string &s)
{
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Pose> randomPoses(const Skeleton &s, int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::vector<Pose> poses;
    for (int i = 0; i < count; ++i)
        poses.push_back(randomPose(s, rng));
    return poses;
}

std::filesystem::path tempPath(const std::string &name)
{
    return std::filesystem::temp_directory_path() / ("linea_bvh_" + std::to_string(::getpid()) + "_" + name);
}

} // namespace

TEST_CASE("BVH as we write it: channel lines, braces on their own lines, Frames and Frame Time")
{
    const Character m = makeMannequin();
    const auto poses = randomPoses(m.skeleton, 7, 1);
    BvhWriteOptions options;
    options.fps = 24;
    auto text = writeBvhString(m.skeleton, poses, options);
    REQUIRE(text.ok());
    CHECK(text->rfind("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0.00000000 0.00000000 0.00000000\n", 0) == 0);
    const auto all = lines(*text);
    REQUIRE(all.size() > 10);
    CHECK(all[0] == "HIERARCHY");
    CHECK(all[1] == "ROOT Hips");
    const std::regex name("[A-Za-z_][A-Za-z0-9_]*");
    for (const std::string &l : all) {
        const std::string t = trim(l);
        if (t.rfind("JOINT ", 0) == 0 || t.rfind("ROOT ", 0) == 0)
            CHECK(std::regex_match(t.substr(t.find(' ') + 1), name));
        // Indentation is tabs only: a space starts no line (mayaImporterBVH splits on single spaces).
        CHECK(l.find("  ") == std::string::npos);
        CHECK((l.empty() || l[0] != ' '));
    }
    int roots = 0, joints = 0, endSites = 0, open = 0, close = 0, channels6 = 0, channels3 = 0;
    size_t motion = 0;
    for (size_t i = 0; i < all.size(); ++i) {
        const std::string t = trim(all[i]);
        if (t == "MOTION") {
            motion = i;
            break;
        }
        roots += t.rfind("ROOT ", 0) == 0;
        joints += t.rfind("JOINT ", 0) == 0;
        endSites += t == "End Site";
        open += t == "{";
        close += t == "}";
        // Braces only ever stand alone.
        if (t != "{" && t != "}")
            CHECK(t.find_first_of("{}") == std::string::npos);
        if (t.rfind("CHANNELS", 0) == 0) {
            if (t == "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
                ++channels6;
            else if (t == "CHANNELS 3 Zrotation Yrotation Xrotation")
                ++channels3;
            else
                FAIL("unexpected channels line: " << t);
        }
    }
    CHECK(roots == 1);
    CHECK(channels6 == 1);
    // The five leaf joints (head top, hand and toe ends) become End Sites of their parents.
    CHECK(endSites == 5);
    CHECK(joints == m.skeleton.size() - 1 - 5);
    CHECK(channels3 == joints);
    CHECK(open == close);
    CHECK(open == roots + joints + endSites);
    REQUIRE(motion > 0);
    CHECK(all[motion + 1] == "Frames: 7");
    CHECK(all[motion + 2] == "Frame Time: 0.0416666667");
    CHECK(all.size() == motion + 3 + 7); // exactly Frames data lines
    for (size_t i = motion + 3; i < all.size(); ++i) {
        std::istringstream row(all[i]);
        int values = 0;
        for (double v; row >> v;)
            ++values;
        CHECK(values == 6 + 3 * joints);
        // Single spaces between values and one after the last (mayaImporterBVH drops a line's
        // last field, expecting the newline there).
        CHECK(all[i].back() == ' ');
        CHECK(all[i].find("  ") == std::string::npos);
    }
    CHECK(text->back() == '\n');
    CHECK(text->find("\n\n") == std::string::npos);
}

TEST_CASE("the root's OFFSET is zero and its position channels hold its world position")
{
    const Character m = makeMannequin();
    Pose pose = Pose::rest(m.skeleton);
    pose.root = Vec3(0.25, 1.5, -2);
    pose.rotations[0] = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
    auto text = writeBvhString(m.skeleton, std::vector<Pose>{pose});
    REQUIRE(text.ok());
    const auto all = lines(*text);
    std::istringstream row(all.back());
    double x, y, z, rz, ry, rx;
    row >> x >> y >> z >> rz >> ry >> rx;
    CHECK((Vec3(x, y, z) - pose.root).norm() < 1e-8);
    // Zrotation Yrotation Xrotation: R = Rz * Ry * Rx.
    const double d = M_PI / 180;
    const Quat r = Quat(Eigen::AngleAxisd(rz * d, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(ry * d, Vec3::UnitY())) *
                   Quat(Eigen::AngleAxisd(rx * d, Vec3::UnitX()));
    const Quat restRoot = m.skeleton.restRotations[0];
    CHECK(r.angularDistance(restRoot * pose.rotations[0] * restRoot.conjugate()) < 1e-7);
}

TEST_CASE("Frame Time has at least 7 significant digits at common rates")
{
    Skeleton s;
    s.addJoint("root", -1, Vec3::Zero());
    s.addJoint("tip", 0, Vec3(0, 1, 0));
    const std::vector<Pose> poses{Pose::rest(s)};
    for (double fps : {24.0, 25.0, 29.97, 30.0, 60.0, 120.0, 1000.0}) {
        BvhWriteOptions options;
        options.fps = fps;
        const auto all = lines(*writeBvhString(s, poses, options));
        std::string frameTime;
        for (const auto &l : all)
            if (l.rfind("Frame Time: ", 0) == 0)
                frameTime = l.substr(12);
        std::string digits;
        for (char c : frameTime)
            if (std::isdigit(static_cast<unsigned char>(c)))
                digits += c;
        digits.erase(0, digits.find_first_not_of('0'));
        CHECK(digits.size() >= 7);
        CHECK(std::abs(std::stod(frameTime) * fps - 1) < 1e-8);
    }
}

TEST_CASE("BVH joint names keep to letters, digits and _, never start with a digit, and are unique")
{
    Skeleton s;
    s.addJoint("my hips", -1, Vec3::Zero());
    s.addJoint("left arm", 0, Vec3(1, 0, 0));
    s.addJoint("left_arm", 1, Vec3(1, 0, 0));
    s.addJoint("left\tarm", 2, Vec3(1, 0, 0));
    s.addJoint("", 3, Vec3(1, 0, 0));
    s.addJoint("{x}", 4, Vec3(1, 0, 0));
    const int mixamo = s.addJoint("mixamorig:Hips", 5, Vec3(1, 0, 0));
    s.addJoint("1st.finger", mixamo, Vec3(1, 0, 0));
    s.addJoint("t\xc3\xaate", mixamo + 1, Vec3(1, 0, 0)); // "tête" in UTF-8
    s.addJoint("tip", mixamo + 2, Vec3(1, 0, 0));
    const auto names = bvhJointNames(s);
    CHECK(names[0] == "my_hips");
    CHECK(names[1] == "left_arm");
    CHECK(names[2] == "left_arm_2");
    CHECK(names[3] == "left_arm_3");
    CHECK(names[4] == "joint");
    CHECK(names[5] == "_x_");
    CHECK(names[6] == "mixamorig_Hips");
    CHECK(names[7] == "_1st_finger");
    CHECK(names[8] == "t_te");
    CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
    const auto poses = randomPoses(s, 3, 2);
    auto text = writeBvhString(s, poses);
    REQUIRE(text.ok());
    auto clip = parseBvh(*text);
    REQUIRE(clip.ok());
    CHECK(clip->skeleton.names[1] == "left_arm");
    CHECK(maxWorldError(s, poses, *clip) < 1e-6);
}

TEST_CASE("our BVH read back gives the mannequin's world joint positions at every frame")
{
    const Character m = makeMannequin();
    const auto poses = randomPoses(m.skeleton, 50, 3);
    auto text = writeBvhString(m.skeleton, poses);
    REQUIRE(text.ok());
    auto clip = parseBvh(*text);
    REQUIRE(clip.ok());
    CHECK(clip->frames.size() == poses.size());
    CHECK(std::abs(clip->frameTime - 1.0 / 24) < 1e-10);
    CHECK(maxWorldError(m.skeleton, poses, *clip) < 1e-6 * m.height);
    // OFFSETs are the rest pose about a root at the origin.
    const auto ours = worldPositions(m.skeleton, Pose::rest(m.skeleton));
    const auto read = worldPositions(clip->skeleton, Pose::rest(clip->skeleton));
    const auto map = test::bvhJointMap(m.skeleton, clip->skeleton);
    CHECK(read[0].norm() == 0);
    for (int j = 0; j < m.skeleton.size(); ++j)
        CHECK((ours[j] - ours[0] - read[map[j]]).norm() < 1e-7);
}

TEST_CASE("rigs with non-axis-aligned rest joints are baked so the file's FK matches ours")
{
    std::mt19937 rng(5);
    std::normal_distribution<double> n;
    Skeleton s;
    s.addJoint("pelvis", -1, Vec3(0.1, 1.0, 0.2), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    int spine = s.addJoint("spine", 0, Vec3(0, 0.2, 0.05), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    int head =
        s.addJoint("head", spine, Vec3(0.02, 0.3, 0), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    s.addJoint("head_end", head, Vec3(0, 0.15, 0), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    int arm = s.addJoint("arm", spine, Vec3(0.2, 0.25, 0), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    s.addJoint("hand", arm, Vec3(0.3, 0, 0.1), Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
    s.addJoint("thumb", arm, Vec3(0.25, 0.05, 0.1)); // a leaf beside another child: stays a JOINT
    REQUIRE(s.validate().ok());
    const auto poses = randomPoses(s, 40, 6);
    auto text = writeBvhString(s, poses);
    REQUIRE(text.ok());
    auto clip = parseBvh(*text);
    REQUIRE(clip.ok());
    CHECK(maxWorldError(s, poses, *clip) < 1e-6 * test::restHeight(s));
    CHECK(clip->skeleton.find("hand") >= 0);
    CHECK(clip->skeleton.find("thumb") >= 0);
    CHECK(clip->skeleton.find("head_end") < 0); // an End Site, read back as EndSite_head
    CHECK(clip->skeleton.find("EndSite_head") >= 0);
}

TEST_CASE("CMU 01_01 read, written and read again keeps every world joint position")
{
    auto original = readBvh(kCmu0101);
    REQUIRE(original.ok());
    CHECK(original->skeleton.size() == 38);
    CHECK(original->frames.size() == 2752);
    CHECK(std::abs(original->fps() - 120) < 0.01);
    const double height = test::restHeight(original->skeleton);
    std::vector<Pose> poses(original->frames.begin(), original->frames.end());
    BvhWriteOptions options;
    options.fps = original->fps();
    auto text = writeBvhString(original->skeleton, poses, options);
    REQUIRE(text.ok());
    auto again = parseBvh(*text);
    REQUIRE(again.ok());
    CHECK(again->frames.size() == poses.size());
    CHECK(maxWorldError(original->skeleton, poses, *again) < 1e-6 * height);
}

TEST_CASE("the BVH reader follows each joint's channel order")
{
    const char *text = R"(HIERARCHY
ROOT Base
{
  OFFSET 1 2 3
  CHANNELS 6 Zposition Xposition Yposition Xrotation Yrotation Zrotation
  JOINT Arm Joint
  {
    OFFSET 0 1 0
    CHANNELS 3 Yrotation Xrotation Zrotation
    End Site
    {
      OFFSET 0 0 2
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.5
30 10 20 90 45 -30 10 20 +30
)";
    auto clip = parseBvh(text);
    REQUIRE(clip.ok());
    REQUIRE(clip->skeleton.size() == 3);
    CHECK(clip->skeleton.names[1] == "Arm Joint");
    CHECK(clip->skeleton.names[2] == "EndSite_Arm Joint");
    CHECK(clip->fps() == 2);
    const Pose &p = clip->frames[0];
    CHECK((p.root - Vec3(10, 20, 30)).norm() < 1e-12);
    const double d = M_PI / 180;
    auto aa = [](double a, const Vec3 &axis) { return Quat(Eigen::AngleAxisd(a, axis)); };
    const Quat root = aa(90 * d, Vec3::UnitX()) * aa(45 * d, Vec3::UnitY()) * aa(-30 * d, Vec3::UnitZ());
    const Quat arm = aa(10 * d, Vec3::UnitY()) * aa(20 * d, Vec3::UnitX()) * aa(30 * d, Vec3::UnitZ());
    CHECK(p.rotations[0].angularDistance(root) < 1e-12);
    CHECK(p.rotations[1].angularDistance(arm) < 1e-12);
    const auto world = worldPositions(clip->skeleton, p);
    CHECK((world[2] - (Vec3(10, 20, 30) + root * (Vec3(0, 1, 0) + arm * Vec3(0, 0, 2)))).norm() < 1e-12);
}

TEST_CASE("bad BVH files give errors that name the line")
{
    auto check = [](const std::string &text, const std::string &expected) {
        auto clip = parseBvh(text);
        REQUIRE_FALSE(clip.ok());
        INFO(clip.message());
        CHECK(clip.message().find(expected) != std::string::npos);
    };
    const std::string head =
        "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation Zrotation\n";
    check("", "line 1: expected 'HIERARCHY'");
    check(head + " End Site\n {\n OFFSET 0 x 0\n }\n}\n",
          "line 8: expected a number in OFFSET but found 'x'");
    check("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 2 Xrotation Wrotation\n}\n",
          "line 5: unknown channel 'Wrotation'");
    check(head + "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 5\n",
          "line 11: the file ends in frame 1 of 2");
    check(head + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 nan\n", "line 10: expected a number in frame 0");
    check(head + "}\nMOTION\nFrames: 1\nFrame Time: 0\n1 2 3\n", "line 9: Frame Time: needs a positive");
    check(head + " JOINT B\n OFFSET 0 0 0\n", "line 7: expected '{' but found 'OFFSET'");
    check(head + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n4 five 6\n", "unexpected 'five' after the 1 frames");
    check(head + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n4 5\n", "is 2 numbers, not whole frames of 3");
    // Whole frames past the count (assimp-testmodels' Boxing_Toes.bvh has one) are read past.
    auto surplus = parseBvh(head + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n");
    REQUIRE(surplus.ok());
    CHECK(surplus->frames.size() == 1);
    REQUIRE(surplus->warnings.size() == 1);
    CHECK(surplus->warnings[0] == "1 frame(s) of data past the 1 that Frames: announces were ignored");
    CHECK(readBvh("/nonexistent/clip.bvh").message().find("cannot open /nonexistent/clip.bvh") !=
          std::string::npos);
}

TEST_CASE("written Euler angles are continuous across frames: no 180 or 360 degree jumps")
{
    Skeleton s;
    s.addJoint("root", -1, Vec3::Zero());
    s.addJoint("arm", 0, Vec3(0, 1, 0));
    s.addJoint("tip", 1, Vec3(1, 0, 0));
    std::vector<Pose> poses;
    // Two turns about a tilted axis, one degree a frame; the axis is off Y, the middle angle of
    // Rz Ry Rx, whose ±90° (gimbal lock) makes any Euler curve steep.
    for (int f = 0; f < 720; ++f) {
        Pose p = Pose::rest(s);
        p.rotations[0] = Quat(Eigen::AngleAxisd(f * M_PI / 180, Vec3(0.2, 0.1, 1).normalized()));
        p.rotations[1] = Quat(Eigen::AngleAxisd(-f * M_PI / 180, Vec3::UnitX()));
        poses.push_back(p);
    }
    auto text = writeBvhString(s, poses);
    REQUIRE(text.ok());
    const auto all = lines(*text);
    size_t first = 0;
    while (all[first].rfind("Frame Time", 0) != 0)
        ++first;
    ++first;
    std::vector<double> prev;
    double maxStep = 0;
    for (size_t i = first; i < all.size(); ++i) {
        std::istringstream row(all[i]);
        std::vector<double> v;
        for (double x; row >> x;)
            v.push_back(x);
        if (!prev.empty())
            for (size_t k = 3; k < v.size(); ++k)
                maxStep = std::max(maxStep, std::abs(v[k] - prev[k]));
        prev = v;
    }
    CHECK(maxStep < 5.0);
    auto clip = parseBvh(*text);
    REQUIRE(clip.ok());
    CHECK(maxWorldError(s, poses, *clip) < 1e-6);
}

TEST_CASE("a BVH export reports progress, can be cancelled and never leaves a partial file")
{
    const Character m = makeMannequin();
    const Pose rest = Pose::rest(m.skeleton);
    auto source = [&](int, Pose &out) { out = rest; };
    std::vector<std::pair<int, int>> calls;
    BvhWriteOptions options;
    options.progress = [&](int done, int total) {
        calls.emplace_back(done, total);
        return true;
    };
    const auto path = tempPath("progress.bvh");
    REQUIRE(writeBvhFile(path, m.skeleton, 1200, source, options).ok());
    REQUIRE(!calls.empty());
    CHECK(calls.back() == std::make_pair(1200, 1200));
    for (size_t i = 1; i < calls.size(); ++i)
        CHECK(calls[i].first > calls[i - 1].first);
    std::filesystem::remove(path);

    options.progress = [](int done, int) { return done < 500; };
    const auto cancelled = tempPath("cancelled.bvh");
    const Status s = writeBvhFile(cancelled, m.skeleton, 2000, source, options);
    REQUIRE_FALSE(s.ok());
    CHECK(s.message() == "export cancelled");
    CHECK_FALSE(std::filesystem::exists(cancelled));
    for (const auto &e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
        CHECK(e.path().filename().string().find("linea_bvh_" + std::to_string(::getpid()) + "_cancelled") ==
              std::string::npos);

    const Status unwritable = writeBvhFile("/nonexistent-dir/out.bvh", m.skeleton, 3, source);
    REQUIRE_FALSE(unwritable.ok());
    CHECK(unwritable.message().find("/nonexistent-dir") != std::string::npos);
}

TEST_CASE("the BVH writer refuses what BVH cannot hold")
{
    Skeleton two;
    two.addJoint("a", -1, Vec3::Zero());
    two.addJoint("b", -1, Vec3(1, 0, 0));
    auto r = writeBvhString(two, std::vector<Pose>{Pose::rest(two)});
    REQUIRE_FALSE(r.ok());
    CHECK(r.message().find("second root") != std::string::npos);
    const Character m = makeMannequin();
    CHECK(writeBvhString(m.skeleton, std::vector<Pose>{}).message().find("no frames") != std::string::npos);
    Pose wrong = Pose::rest(m.skeleton);
    wrong.rotations.pop_back();
    CHECK_FALSE(writeBvhString(m.skeleton, std::vector<Pose>{wrong}).ok());
}

TEST_CASE("Assimp re-imports our BVH with every joint and one key per frame")
{
    const Character m = makeMannequin();
    const auto poses = randomPoses(m.skeleton, 25, 9);
    const auto path = tempPath("assimp.bvh");
    REQUIRE(writeBvhFile(path, m.skeleton, 25, [&](int i, Pose &out) { out = poses[i]; }).ok());
    const aiScene *scene = aiImportFile(path.c_str(), 0);
    REQUIRE(scene != nullptr);
    std::function<int(const aiNode *)> countNodes = [&](const aiNode *n) {
        int c = 1;
        for (unsigned i = 0; i < n->mNumChildren; ++i)
            c += countNodes(n->mChildren[i]);
        return c;
    };
    // Assimp makes a node per joint and per End Site: all 26 mannequin joints.
    CHECK(countNodes(scene->mRootNode) == m.skeleton.size());
    REQUIRE(scene->mNumAnimations == 1);
    const aiAnimation *anim = scene->mAnimations[0];
    CHECK(anim->mNumChannels == static_cast<unsigned>(m.skeleton.size() - 5));
    for (unsigned c = 0; c < anim->mNumChannels; ++c)
        CHECK(anim->mChannels[c]->mNumRotationKeys == 25);
    CHECK(anim->mChannels[0]->mNumPositionKeys == 25); // only the root has position channels
    CHECK(std::abs(anim->mTicksPerSecond - 24) < 1e-3);
    // Assimp's root position keys are our root positions.
    const aiNodeAnim *hips = anim->mChannels[0];
    CHECK(std::string(hips->mNodeName.C_Str()) == "Hips");
    const aiVector3D p = hips->mPositionKeys[4].mValue;
    CHECK((Vec3(p.x, p.y, p.z) - poses[4].root).norm() < 1e-5);
    aiReleaseImport(scene);
    std::filesystem::remove(path);
}
