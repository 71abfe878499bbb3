#pragma once
// skeleton/: joints as arrays, poses, forward kinematics, humanoid extremities and body lines.

#include "skeleton/humanoid.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/**
 * How a rig mirrors left <-> right: the joint each joint's pose goes to, and the character's own
 * sagittal plane at rest (the plane its rest pose is symmetric about, through the root, vertical).
 */
struct MirrorMap {
    /// partner[j]: the joint that takes joint j's mirrored pose; j itself on the middle line
    /// (spine, head) and for a sided joint without a counterpart.
    std::vector<int> partner;
    Vec3 normal = Vec3::UnitX(); ///< unit, horizontal: the character's side-to-side axis at rest
    Vec3 origin = Vec3::Zero();  ///< a point of the plane: the root joint's rest position

    /** Number of left-right pairs. */
    int pairCount() const;
};

/**
 * The name a joint's counterpart has on the other side, or "" when the name says no side. Side
 * words are swapped keeping their case: "LeftHand" / "RightHand", "mixamorig:LeftArm",
 * "Bip01 L Thigh", "L_arm" / "R_arm", "hand.L" / "hand.R", "thigh_l" / "thigh_r". Glued sides
 * ("lhumerus", "rfoot") are left to mirrorMap, which only takes them when the partner exists.
 */
std::string mirroredJointName(std::string_view name);

/**
 * The mirror map of a rig. Joints pair by name first (mirroredJointName, then a glued "l" / "r"
 * or "left" / "right" prefix whose counterpart the rig has); the humanoid map then pairs the two
 * hands' and the two feet's chains that names missed, joint by joint from the extremity up to
 * the joint they share, and the joints below the extremities (fingers, toes) child by child.
 * The plane's normal is the mean direction between the pairs' rest positions, made horizontal;
 * the world's X (the mannequin's left) when the rig has no pairs.
 */
MirrorMap mirrorMap(const Skeleton &skeleton, const std::optional<HumanoidMap> &humanoid);

} // namespace linea
