#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "project/project.h"
#include "skeleton/skeleton.h"

namespace linea {

/** Quaternions within this distance of unit norm are accepted (and normalised) from files. */
constexpr double kUnitQuaternionTolerance = 1e-3;

/**
 * q normalised, except that a q already unit to rounding (within 1e-12) is returned bit for bit:
 * normalising twice must not change the last digit, or saving a loaded project would not be
 * byte-identical. A zero or non-finite q has no direction and gives the identity.
 */
Quat normalizedRotation(const Quat &q);

/**
 * The indexed pose of a PoseData: joints the skeleton does not have are ignored, joints the
 * data does not name stay at rest, rotations are normalised (normalizedRotation).
 */
Pose toPose(const Skeleton &skeleton, const PoseData &data);

/** The PoseData of a pose: the root and every joint's rotation, by name. */
PoseData toPoseData(const Skeleton &skeleton, const Pose &pose);

/** An Error listing the joint names in `data` that the skeleton does not have, if any. */
Status checkPoseMatches(const Skeleton &skeleton, const PoseData &data);

} // namespace linea
