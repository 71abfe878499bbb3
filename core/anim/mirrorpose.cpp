// Mirroring a pose through the character's sagittal plane (Edit > Mirror Pose, Paste Mirrored).
#include "anim/mirrorpose.h"

namespace linea {

namespace {

/**
 * M·R·M for the reflection M = I − 2nnᵀ: a rotation about n keeps its sense, one about an axis in
 * the plane turns the other way, so q = (w, v) becomes (w, −M·v).
 */
Quat reflected(const Quat &q, const Vec3 &n)
{
    const Vec3 v = q.vec();
    const Vec3 mv = v - 2.0 * n.dot(v) * n;
    return Quat(q.w(), -mv.x(), -mv.y(), -mv.z());
}

} // namespace

Pose mirrorPose(const Skeleton &s, const MirrorMap &map, const Pose &pose)
{
    const int n = s.size();
    if (pose.rotations.size() != static_cast<size_t>(n) || map.partner.size() != static_cast<size_t>(n))
        return pose;
    const std::vector<RigidTransform> world = worldTransforms(s, pose);
    const std::vector<RigidTransform> rest = restWorldTransforms(s);
    // New world rotations: joint k moves away from its rest orientation as its partner's motion,
    // reflected. Parents come before children, so locals follow in one pass.
    std::vector<Quat> mirroredWorld(n);
    Pose out;
    out.rotations.resize(n);
    for (int k = 0; k < n; ++k) {
        const int j = map.partner[k];
        const Quat motion = world[j].rotation * rest[j].rotation.conjugate();
        mirroredWorld[k] = (reflected(motion, map.normal) * rest[k].rotation).normalized();
        const int p = s.parents[k];
        const Quat parent = p >= 0 ? mirroredWorld[p] : Quat::Identity();
        // world = parent · restRotation · rotation (skeleton.h)
        out.rotations[k] =
            (s.restRotations[k].conjugate() * parent.conjugate() * mirroredWorld[k]).normalized();
    }
    const Vec3 d = pose.root - map.origin;
    out.root = map.origin + d - 2.0 * map.normal.dot(d) * map.normal;
    return out;
}

Pose mirrorPose(const Character &character, const Pose &pose)
{
    return mirrorPose(character.skeleton, mirrorMap(character.skeleton, character.humanoid), pose);
}

} // namespace linea
