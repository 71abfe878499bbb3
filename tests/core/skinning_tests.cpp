#include <catch2/catch.hpp>

#include "skeleton/skinning.h"

using namespace linea;

TEST_CASE("skinning transforms are identity at rest and carry bind-space vertices with their joint")
{
    Skeleton s;
    const int root = s.addJoint("root", -1, Vec3(0, 1, 0));
    const int arm = s.addJoint("arm", root, Vec3(0.5, 0, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY())));
    Pose pose = Pose::rest(s);
    for (const RigidTransform &t : skinningTransforms(s, pose))
        REQUIRE(t.matrix().isApprox(Mat4::Identity(), 1e-12));

    SkinnedMesh mesh;
    mesh.positions = {Vec3f(1.0f, 1.0f, 0.0f), Vec3f(0.0f, 1.5f, 0.0f)};
    mesh.joints = {{arm, 0, 0, 0}, {root, arm, 0, 0}};
    mesh.weights = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}};
    pose.rotations[arm] = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
    pose.root += Vec3(0, 0, 2);
    const auto skinned = skinPositions(mesh, skinningTransforms(s, pose));
    // The vertex 0.5 beyond the arm joint, along its rest x axis, follows the arm's world transform.
    const auto world = worldTransforms(s, pose);
    const auto rest = restWorldTransforms(s);
    const Vec3 local = rest[arm].inverse().apply(Vec3(1, 1, 0));
    REQUIRE(skinned[0].cast<double>().isApprox(world[arm].apply(local), 1e-6));
    // Half the root (shifted by 2 in z) and half the arm.
    const Vec3 viaRoot = Vec3(0, 1.5, 2);
    const Vec3 viaArm = world[arm].apply(rest[arm].inverse().apply(Vec3(0, 1.5, 0)));
    REQUIRE(skinned[1].cast<double>().isApprox(0.5 * (viaRoot + viaArm), 1e-6));
}
