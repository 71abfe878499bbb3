#include "anim/posedata.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {

Skeleton threeJoints()
{
    Skeleton s;
    const int hips = s.addJoint("Hips", -1, Vec3(0, 1, 0));
    const int spine = s.addJoint("Spine", hips, Vec3(0, 0.2, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())));
    s.addJoint("Head", spine, Vec3(0, 0.5, 0));
    return s;
}

Quat turn(double angle, const Vec3 &axis)
{
    return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

} // namespace

TEST_CASE("toPose places named joints, leaves missing ones at rest and ignores unknown names")
{
    const Skeleton s = threeJoints();
    PoseData data;
    data.root = Vec3(0.5, 0.9, -0.2);
    data.rotations["Spine"] = turn(0.4, Vec3(0, 0, 1));
    data.rotations["Tail"] = turn(1.0, Vec3(1, 0, 0));
    const Pose pose = toPose(s, data);
    REQUIRE(pose.rotations.size() == 3);
    CHECK(pose.root == data.root);
    CHECK(pose.rotations[0].isApprox(Quat::Identity()));
    CHECK(pose.rotations[1].coeffs() == data.rotations["Spine"].coeffs());
    CHECK(pose.rotations[2].isApprox(Quat::Identity()));
}

TEST_CASE("toPose normalises rotations that are not unit")
{
    const Skeleton s = threeJoints();
    PoseData data;
    data.rotations["Head"] = Quat(2, 0, 0, 0);
    data.rotations["Spine"] = Quat(0, 0, 0, 0); // no direction: falls back to rest
    const Pose pose = toPose(s, data);
    CHECK(pose.rotations[2].norm() == Approx(1.0));
    CHECK(pose.rotations[2].w() == Approx(1.0));
    CHECK(pose.rotations[1].isApprox(Quat::Identity()));
    CHECK(pose.isFinite());
}

TEST_CASE("toPoseData writes every joint and converts back to the same pose, bit for bit")
{
    const Skeleton s = threeJoints();
    Pose pose = Pose::rest(s);
    pose.root = Vec3(0.1, 0.95, 0.3);
    pose.rotations[0] = turn(0.7, Vec3(0, 1, 0));
    pose.rotations[2] = turn(-0.2, Vec3(1, 0, 1));
    const PoseData data = toPoseData(s, pose);
    REQUIRE(data.rotations.size() == 3);
    for (int i = 0; i < s.size(); ++i) {
        REQUIRE(data.rotations.count(s.names[i]) == 1);
        CHECK(data.rotations.at(s.names[i]).coeffs() == pose.rotations[i].coeffs());
    }
    const Pose back = toPose(s, data);
    CHECK(back.root == pose.root);
    for (int i = 0; i < s.size(); ++i)
        CHECK(back.rotations[i].coeffs() == pose.rotations[i].coeffs());
    const auto world = worldPositions(s, pose), worldBack = worldPositions(s, back);
    for (int i = 0; i < s.size(); ++i)
        CHECK(world[i] == worldBack[i]);
}

TEST_CASE("normalizedRotation leaves unit quaternions bit for bit and is idempotent")
{
    const Quat unit = turn(0.123, Vec3(0.3, -0.4, 0.8));
    CHECK(normalizedRotation(unit).coeffs() == unit.coeffs());
    const Quat once = normalizedRotation(Quat(0.9995, 0.01, 0, 0));
    CHECK(once.norm() == Approx(1.0).epsilon(1e-15));
    CHECK(normalizedRotation(once).coeffs() == once.coeffs());
    CHECK(normalizedRotation(Quat(NAN, 0, 0, 0)).coeffs() == Quat::Identity().coeffs());
}

TEST_CASE("checkPoseMatches lists the joint names the skeleton lacks")
{
    const Skeleton s = threeJoints();
    PoseData data;
    data.rotations["Hips"] = Quat::Identity();
    CHECK(checkPoseMatches(s, data));
    data.rotations["Tail"] = Quat::Identity();
    data.rotations["Antenna"] = Quat::Identity();
    const Status st = checkPoseMatches(s, data);
    REQUIRE_FALSE(st);
    CHECK(st.message().find("Tail") != std::string::npos);
    CHECK(st.message().find("Antenna") != std::string::npos);
    CHECK(st.message().find("Hips") == std::string::npos);
}
