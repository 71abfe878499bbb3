#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"
#include "skeleton/mirrormap.h"

namespace linea {

/**
 * A pose mirrored left <-> right in the character's sagittal plane at rest (MirrorMap): each
 * joint takes the mirror image of its partner's motion, the root's position is reflected through
 * the plane. Motion, not frames: joint k's world rotation away from its rest orientation is the
 * reflection M·D·M of its partner's (M the plane's reflection), so the result does not depend on
 * how the rig's left and right joint axes are set up, as long as its rest pose is symmetric.
 * Mirroring twice gives the pose back (to rounding). `pose` must have one rotation per joint.
 */
Pose mirrorPose(const Skeleton &skeleton, const MirrorMap &map, const Pose &pose);

/** mirrorPose with the character's own map (mirrorMap of its skeleton and humanoid map). */
Pose mirrorPose(const Character &character, const Pose &pose);

} // namespace linea
