// Standing up a humanoid that its file lays on its back (a Z-up 3ds Max rig read as it is).
#include "character/upright.h"

#include <cmath>

namespace linea {

namespace {

/** The world axis (+-X, +-Y, +-Z) nearest to v. */
Vec3 nearestAxis(const Vec3 &v)
{
    Eigen::Index i = 0;
    v.cwiseAbs().maxCoeff(&i);
    Vec3 axis = Vec3::Zero();
    axis[i] = v[i] < 0 ? -1.0 : 1.0;
    return axis;
}

/** Mean of each side's hand and foot at rest; left - right points to the character's left. */
Vec3 restLeftward(const std::vector<Vec3> &world, const HumanoidMap &map)
{
    const Vec3 left = 0.5 * (world[map.joint(Extremity::LeftHand)] + world[map.joint(Extremity::LeftFoot)]);
    const Vec3 right =
        0.5 * (world[map.joint(Extremity::RightHand)] + world[map.joint(Extremity::RightFoot)]);
    return left - right;
}

} // namespace

Vec3 restUp(const Skeleton &skeleton, const HumanoidMap &map)
{
    const std::vector<Vec3> world = worldPositions(skeleton, Pose::rest(skeleton));
    const Vec3 head = world[map.joint(Extremity::Head)];
    const Vec3 feet = 0.5 * (world[map.joint(Extremity::LeftFoot)] + world[map.joint(Extremity::RightFoot)]);
    Vec3 up = Vec3::Zero();
    for (const Vec3 &from : {feet, world[map.root]}) {
        const Vec3 d = head - from;
        if (d.norm() > 1e-12)
            up += d.normalized();
    }
    return up.norm() > 1e-12 ? Vec3(up.normalized()) : Vec3(Vec3::Zero());
}

Quat uprightTurn(const Vec3 &up, const Vec3 &facing)
{
    if (!(up.norm() > 0) || !up.allFinite())
        return Quat::Identity();
    const Vec3 axis = nearestAxis(up);
    if (axis.y() > 0)
        return Quat::Identity();
    if (axis.y() < 0) { // head down: turn about the way it faces, which it keeps
        Vec3 about(facing.x(), 0, facing.z());
        about = about.norm() > 1e-12 ? nearestAxis(about) : Vec3(Vec3::UnitX());
        return Quat(Eigen::AngleAxisd(M_PI, about));
    }
    return Quat::FromTwoVectors(axis, Vec3::UnitY()); // exact for axes: a quarter turn about axis x Y
}

void standUpright(Character &character)
{
    if (!character.humanoid || !character.humanoid->complete())
        return;
    Skeleton &skeleton = character.skeleton;
    const Vec3 up = restUp(skeleton, *character.humanoid);
    const Vec3 facing =
        restLeftward(worldPositions(skeleton, Pose::rest(skeleton)), *character.humanoid).cross(up);
    const Quat turn = uprightTurn(up, facing);
    if (turn.angularDistance(Quat::Identity()) < 1e-9)
        return;
    // Turn the file's rest, not the rest already lifted onto the floor: the character is then the
    // same however many finishes it went through (the caller lifts it again).
    const double lift = character.floorOffset;
    for (int j = 0; j < skeleton.size(); ++j) {
        if (skeleton.parents[j] >= 0)
            continue;
        skeleton.restTranslations[j] = turn * (skeleton.restTranslations[j] - Vec3(0, lift, 0));
        skeleton.restRotations[j] = (turn * skeleton.restRotations[j]).normalized();
    }
    const Eigen::Matrix3f m = turn.toRotationMatrix().cast<float>();
    const Vec3f liftf(0, static_cast<float>(lift), 0);
    for (SkinnedMesh &mesh : character.meshes) {
        for (Vec3f &p : mesh.positions)
            p = m * (p - liftf);
        for (Vec3f &n : mesh.normals)
            n = m * n;
    }
    character.floorOffset = 0;
    character.uprightRotation = (turn * character.uprightRotation).normalized();
}

} // namespace linea
