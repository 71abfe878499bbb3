#pragma once
// skeleton/: joints as arrays, poses, forward kinematics, humanoid extremities and body lines.

#include "math/types.h"
#include "util/expected.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/**
 * The most joints a skeleton may have: film rigs with faces and fingers have about 1,000, and
 * the work per joint (body lines, skinning, the canvas) stays interactive well past that. Every
 * rig file, BVH clip and import answer is held to it by validate().
 */
constexpr int kMaxJoints = 10000;
/** The longest chain of joints under a root (a tail or a rope of 1,000 bones). */
constexpr int kMaxJointDepth = 1000;

/**
 * A joint hierarchy stored as parallel arrays (ozz-style). Joints are in topological order:
 * parents[i] < i, and parents[i] == -1 for a root. Joint 0 is the main root (the pelvis of a
 * humanoid). A rig may have several roots (two separate chains); they move with joint 0's
 * translation.
 */
struct Skeleton {
    std::vector<std::string> names;
    std::vector<int> parents;
    std::vector<Vec3> restTranslations; ///< local offset from the parent; a root's is its world position
    std::vector<Quat> restRotations;    ///< local rest rotation relative to the parent

    int size() const { return static_cast<int>(names.size()); }
    /** Index of the joint with that exact name, or -1. */
    int find(std::string_view name) const;
    /** Children of every joint, in joint order. */
    std::vector<std::vector<int>> children() const;
    /** Checks sizes (kMaxJoints, kMaxJointDepth), topological order, unit rest rotations and finite values. */
    Status validate() const;
    /** Appends a joint and returns its index; parent must already exist (or be -1). */
    int addJoint(std::string name, int parent, const Vec3 &restTranslation,
                 const Quat &restRotation = Quat::Identity());
};

/**
 * A pose: the world position of joint 0 plus a local rotation per joint relative to its rest
 * rotation, so that local = T(restTranslation) * R(restRotation) * R(rotation)
 * (docs/conventions.md, "Poses").
 */
struct Pose {
    Vec3 root = Vec3::Zero();
    std::vector<Quat> rotations;

    static Pose rest(const Skeleton &skeleton);
    bool isFinite() const;
};

/** Forward kinematics: world transforms of every joint; out.size() must be skeleton.size(). */
void computeWorldTransforms(const Skeleton &skeleton, const Pose &pose, std::span<RigidTransform> out);
std::vector<RigidTransform> worldTransforms(const Skeleton &skeleton, const Pose &pose);
/** World joint positions, the convenience most tests want. */
std::vector<Vec3> worldPositions(const Skeleton &skeleton, const Pose &pose);
/** World rest transforms (the pose with every rotation identity). */
std::vector<RigidTransform> restWorldTransforms(const Skeleton &skeleton);

} // namespace linea
