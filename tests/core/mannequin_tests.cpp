#include "character/character.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace linea;

namespace {

Vec3 restAt(const Character &c, const char *name)
{
    const int j = c.skeleton.find(name);
    REQUIRE(j >= 0);
    return worldPositions(c.skeleton, Pose::rest(c.skeleton))[j];
}

/** Linear blend skinning as mesh.h defines it: world_pose(j) * world_rest(j)^-1. */
std::vector<Vec3> skin(const Character &c, const SkinnedMesh &mesh, const Pose &pose)
{
    const auto rest = restWorldTransforms(c.skeleton);
    const auto posed = worldTransforms(c.skeleton, pose);
    std::vector<Vec3> out;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        Vec3 p = Vec3::Zero();
        for (int k = 0; k < 4; ++k) {
            const int j = mesh.joints[v][k];
            p += mesh.weights[v][k] * (posed[j] * rest[j].inverse()).apply(mesh.positions[v].cast<double>());
        }
        out.push_back(p);
    }
    return out;
}

} // namespace

TEST_CASE("the mannequin has the MotionBuilder joint names with Hips as joint 0")
{
    const Character c = makeMannequin();
    CHECK(c.spec == "builtin:mannequin");
    CHECK(c.skeleton.names[0] == "Hips");
    CHECK(c.skeleton.parents[0] == -1);
    for (const char *name : {"Spine",         "Spine1",   "Neck",         "Head",         "HeadTop_End",
                             "LeftShoulder",  "LeftArm",  "LeftForeArm",  "LeftHand",     "LeftHand_End",
                             "LeftUpLeg",     "LeftLeg",  "LeftFoot",     "LeftToeBase",  "LeftToe_End",
                             "RightShoulder", "RightArm", "RightForeArm", "RightHand",    "RightHand_End",
                             "RightUpLeg",    "RightLeg", "RightFoot",    "RightToeBase", "RightToe_End"})
        CHECK(c.skeleton.find(name) >= 0);
    CHECK(c.skeleton.size() == 26);
    REQUIRE(c.skeleton.validate());
    for (const Quat &q : c.skeleton.restRotations)
        CHECK(q.angularDistance(Quat::Identity()) == Approx(0).margin(1e-12));
}

TEST_CASE("the mannequin stands 1.75 m tall with its feet on the floor")
{
    const Character c = makeMannequin();
    CHECK(c.height == Approx(1.75).margin(0.01));
    REQUIRE(c.meshes.size() == 1);
    float lo = 1e9f, hi = -1e9f;
    for (const Vec3f &p : c.meshes[0].positions) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    CHECK(lo == Approx(0).margin(0.005));
    CHECK(hi == Approx(1.75).margin(0.005));
    CHECK(restAt(c, "HeadTop_End").y() == Approx(1.75).margin(1e-9));
    CHECK(restAt(c, "LeftToe_End").y() < 0.05);
    CHECK(restAt(c, "RightToe_End").y() < 0.05);
}

TEST_CASE("the mannequin faces +Z with its own left on +X")
{
    const Character c = makeMannequin();
    CHECK(restAt(c, "LeftHand").x() > 0.3);
    CHECK(restAt(c, "RightHand").x() < -0.3);
    CHECK(restAt(c, "LeftFoot").x() > 0);
    CHECK(restAt(c, "LeftToe_End").z() > restAt(c, "LeftFoot").z() + 0.1);
    CHECK(restAt(c, "RightToe_End").z() > restAt(c, "RightFoot").z() + 0.1);
}

TEST_CASE("the mannequin's arms hang 45 degrees below horizontal")
{
    const Character c = makeMannequin();
    for (const auto &[shoulder, hand] :
         {std::pair{"LeftArm", "LeftHand_End"}, {"RightArm", "RightHand_End"}}) {
        const Vec3 d = (restAt(c, hand) - restAt(c, shoulder)).normalized();
        const double below = std::asin(-d.y()) * 180 / M_PI;
        CHECK(below == Approx(45).margin(1));
        CHECK(std::abs(d.z()) < 1e-9);
    }
}

TEST_CASE("the mannequin's arms and legs have realistic proportions")
{
    const Character c = makeMannequin();
    const auto len = [&](const char *a, const char *b) { return (restAt(c, a) - restAt(c, b)).norm(); };
    CHECK(len("LeftArm", "LeftForeArm") == Approx(0.28).margin(0.03));
    CHECK(len("LeftForeArm", "LeftHand") == Approx(0.25).margin(0.03));
    CHECK(len("LeftUpLeg", "LeftLeg") == Approx(0.43).margin(0.04));
    CHECK(len("LeftLeg", "LeftFoot") == Approx(0.40).margin(0.04));
    CHECK(len("LeftArm", "RightArm") == Approx(0.38).margin(0.04)); // shoulder breadth
    CHECK(restAt(c, "Hips").y() == Approx(0.95).margin(0.05));
}

TEST_CASE("the mannequin mesh is well formed: weights, normals and indices")
{
    const SkinnedMesh mesh = makeMannequin().meshes[0];
    const size_t n = mesh.vertexCount();
    REQUIRE(n > 1000);
    REQUIRE(mesh.normals.size() == n);
    REQUIRE(mesh.colors.size() == n);
    REQUIRE(mesh.joints.size() == n);
    REQUIRE(mesh.weights.size() == n);
    REQUIRE(mesh.indices.size() % 3 == 0);
    int badWeights = 0, badNormals = 0, badJoints = 0, badIndices = 0;
    for (size_t v = 0; v < n; ++v) {
        float sum = 0;
        for (int k = 0; k < 4; ++k) {
            sum += mesh.weights[v][k];
            badWeights += mesh.weights[v][k] < 0 ? 1 : 0;
            badJoints += (mesh.joints[v][k] < 0 || mesh.joints[v][k] >= 26) ? 1 : 0;
        }
        badWeights += std::abs(sum - 1) > 1e-5f ? 1 : 0;
        badNormals += std::abs(mesh.normals[v].norm() - 1) > 1e-4f ? 1 : 0;
    }
    for (std::uint32_t i : mesh.indices)
        badIndices += i >= n ? 1 : 0;
    CHECK(badWeights == 0);
    CHECK(badNormals == 0);
    CHECK(badJoints == 0);
    CHECK(badIndices == 0);
}

TEST_CASE("the mannequin's normals point away from the body's inside")
{
    const SkinnedMesh mesh = makeMannequin().meshes[0];
    // The soles lie on the floor and face down; the crown of the egg head faces up.
    int up = 0, down = 0;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        if (mesh.positions[v].y() > 1.745f)
            up += mesh.normals[v].y() > 0.9f ? 1 : -1;
        if (mesh.positions[v].y() < 0.001f)
            down += mesh.normals[v].y() < -0.9f ? 1 : -1;
    }
    CHECK(up > 0);
    CHECK(down > 0);
}

TEST_CASE("the mannequin's wood colour is light")
{
    const SkinnedMesh mesh = makeMannequin().meshes[0];
    for (const Vec3f &c : {mesh.colors.front(), mesh.colors.back()}) {
        CHECK(c.x() > c.y());
        CHECK(c.y() > c.z());
        CHECK(c.x() > 0.4f);
    }
}

TEST_CASE("mannequin skin weights blend near joints and follow the bones when posed")
{
    const Character c = makeMannequin();
    const SkinnedMesh &mesh = c.meshes[0];
    const int arm = c.skeleton.find("LeftArm"), fore = c.skeleton.find("LeftForeArm");
    bool blended = false;
    for (size_t v = 0; v < mesh.vertexCount() && !blended; ++v) {
        bool hasArm = false, hasFore = false;
        for (int k = 0; k < 4; ++k) {
            hasArm |= mesh.joints[v][k] == arm && mesh.weights[v][k] > 0.1f;
            hasFore |= mesh.joints[v][k] == fore && mesh.weights[v][k] > 0.1f;
        }
        blended = hasArm && hasFore;
    }
    CHECK(blended);

    // Bend the left elbow 90 degrees: fingertip vertices go where the hand-tip joint goes.
    Pose pose = Pose::rest(c.skeleton);
    pose.rotations[fore] = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
    const auto posed = skin(c, mesh, pose);
    const Vec3 tipRest = restAt(c, "LeftHand_End");
    const Vec3 tipPosed = worldPositions(c.skeleton, pose)[c.skeleton.find("LeftHand_End")];
    int near = 0, followed = 0;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        if ((mesh.positions[v].cast<double>() - tipRest).norm() < 0.03) {
            ++near;
            followed += (posed[v] - tipPosed).norm() < 0.04 ? 1 : 0;
        }
    }
    CHECK(near > 0);
    CHECK(followed == near);
}

TEST_CASE("the mannequin mesh is closed and wound outwards, so the canvas may cull back faces")
{
    const Character c = makeMannequin();
    REQUIRE(c.meshes.size() == 1);
    const SkinnedMesh &m = c.meshes[0];
    CHECK(m.closed);
    // Closed and consistently wound: every directed edge appears once and its reverse once.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (size_t i = 0; i < m.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k)
            ++edges[{m.indices[i + k], m.indices[i + (k + 1) % 3]}];
    int unpaired = 0;
    for (const auto &[edge, count] : edges)
        if (count != 1 || edges.count({edge.second, edge.first}) != 1 || edges.at({edge.second, edge.first}) != 1)
            ++unpaired;
    CHECK(unpaired == 0);
    // Counter-clockwise from outside: each face's winding normal agrees with its vertex normals.
    int inward = 0;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        const Vec3f &a = m.positions[m.indices[i]], &b = m.positions[m.indices[i + 1]],
                    &cc = m.positions[m.indices[i + 2]];
        const Vec3f n = m.normals[m.indices[i]] + m.normals[m.indices[i + 1]] + m.normals[m.indices[i + 2]];
        if ((b - a).cross(cc - a).dot(n) < 0)
            ++inward;
    }
    CHECK(inward == 0);
}

