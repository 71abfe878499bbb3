#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"
#include "project/project.h"
#include "util/expected.h"

namespace linea {

/** The keys a breakdown at a frame goes between: the nearest key strictly before and after it. */
struct BreakdownNeighbours {
    int previous = -1; ///< index in project.keyframes
    int next = -1;
};

/**
 * The neighbours of `frame`, or the error an animator reads: "no keys on both sides of frame 12
 * to break down between; add a key before it" (or after it).
 */
Expected<BreakdownNeighbours> breakdownNeighbours(const Project &project, int frame);

/**
 * The breakdown pose between the neighbours of `frame` at `favour` in [0, 1]: 0 is the previous
 * key's pose, 1 the next one's, 0.3 a pose 30 % of the way. Interpolated as playback
 * interpolates (the sampler): each joint's rotation relative to rest along the rotation vector
 * from the previous key's (slerp), the root in a straight line, and the limbs that both keys
 * plant at the same place (Keyframe::contacts, the foot lock) held there by the same two-bone IK,
 * and with the project's floor on no foot under it (applyFootGuard).
 * The favour is a pose blend, not a timing, so the segment's ease does not bend it.
 */
Expected<Pose> breakdownPose(const Project &project, const Character &character, int frame, double favour);

/**
 * Puts the breakdown pose on `frame` as a key flagged breakdown (Keyframe::breakdown), through
 * setKeyframePose: a key already there takes the pose with its strokes kept as history; a new
 * one interpolates as the segment it splits. Its contacts are found in the new pose, so a limb
 * both neighbours plant stays locked on both sides of it. Returns the keyframe's index.
 */
Expected<int> insertBreakdown(Project &project, const Character &character, int frame, double favour);

} // namespace linea
