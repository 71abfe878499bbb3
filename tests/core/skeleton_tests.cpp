#include "skeleton/skeleton.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace linea;

namespace {

/** root (0,1,0) -> a (+1 x) -> b (+1 x), plus a second root "other" at (5,0,0). */
Skeleton chain()
{
    Skeleton s;
    const int root = s.addJoint("root", -1, {0, 1, 0});
    const int a = s.addJoint("a", root, {1, 0, 0});
    s.addJoint("b", a, {1, 0, 0});
    s.addJoint("other", -1, {5, 0, 0});
    return s;
}

Quat aboutZ(double degrees)
{
    return Quat(Eigen::AngleAxisd(degrees * M_PI / 180, Vec3::UnitZ()));
}

void checkNear(const Vec3 &actual, const Vec3 &expected)
{
    INFO("actual " << actual.transpose() << ", expected " << expected.transpose());
    CHECK((actual - expected).norm() < 1e-9);
}

} // namespace

TEST_CASE("the rest pose puts every joint at the sum of its offsets")
{
    const Skeleton s = chain();
    REQUIRE(s.validate());
    const auto p = worldPositions(s, Pose::rest(s));
    checkNear(p[0], {0, 1, 0});
    checkNear(p[1], {1, 1, 0});
    checkNear(p[2], {2, 1, 0});
    checkNear(p[3], {5, 0, 0});
}

TEST_CASE("a rotation at a joint moves its children but not the joint itself")
{
    const Skeleton s = chain();
    Pose pose = Pose::rest(s);
    pose.rotations[1] = aboutZ(90); // at "a": b swings from +x to +y around a
    const auto p = worldPositions(s, pose);
    checkNear(p[0], {0, 1, 0});
    checkNear(p[1], {1, 1, 0});
    checkNear(p[2], {1, 2, 0});
}

TEST_CASE("rotations compose down the chain")
{
    const Skeleton s = chain();
    Pose pose = Pose::rest(s);
    pose.rotations[0] = aboutZ(90);
    pose.rotations[1] = aboutZ(90);
    const auto p = worldPositions(s, pose);
    checkNear(p[1], {0, 2, 0});  // root's turn points a up
    checkNear(p[2], {-1, 2, 0}); // a's own turn then points b to -x
    const auto world = worldTransforms(s, pose);
    CHECK(world[2].rotation.angularDistance(aboutZ(180)) < 1e-9);
}

TEST_CASE("a rest rotation is applied before the pose rotation")
{
    Skeleton s;
    const int root = s.addJoint("root", -1, {0, 0, 0}, aboutZ(90));
    s.addJoint("tip", root, {1, 0, 0});
    const auto rest = worldPositions(s, Pose::rest(s));
    checkNear(rest[1], {0, 1, 0});
    Pose pose = Pose::rest(s);
    pose.rotations[0] = aboutZ(90);
    checkNear(worldPositions(s, pose)[1], {-1, 0, 0});
}

TEST_CASE("the root translation moves every joint, including the other roots")
{
    const Skeleton s = chain();
    Pose pose = Pose::rest(s);
    pose.root = Vec3(2, 1, 3);
    const auto p = worldPositions(s, pose);
    checkNear(p[0], {2, 1, 3});
    checkNear(p[2], {4, 1, 3});
    checkNear(p[3], {7, 0, 3}); // shifted by the same (2, 0, 3)
}

TEST_CASE("a second root turns on its own rotation only")
{
    Skeleton s = chain();
    s.addJoint("otherTip", 3, {0, 1, 0});
    Pose pose = Pose::rest(s);
    pose.rotations[0] = aboutZ(90);
    pose.rotations[3] = aboutZ(-90);
    const auto p = worldPositions(s, pose);
    checkNear(p[3], {5, 0, 0});
    checkNear(p[4], {6, 0, 0});
}

TEST_CASE("validate rejects a joint listed before its parent")
{
    Skeleton s = chain();
    s.parents[1] = 2;
    CHECK_FALSE(s.validate());
    CHECK(s.validate().message().find("a") != std::string::npos);
}
