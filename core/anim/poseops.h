#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"
#include "project/project.h"
#include "util/expected.h"

namespace linea {

/** What puts a whole pose on a key (ReplacedHistory::replacedBy names it in the file). */
enum class PoseSource { Paste, PasteMirrored, Mirror, Breakdown };
/** "paste", "paste_mirrored", "mirror", "breakdown". */
const char *poseSourceId(PoseSource source);

/**
 * Puts `pose` on the keyframe at `frame`, adding one there (interpolating as the key before it
 * does) when the frame has none. The pose becomes the key's base pose and its pose, with no
 * strokes: the strokes that made the old pose move into Keyframe::replaced, kept as history and
 * never replayed, so replaying the key (replayKeyframe) still gives the pose shown, and the next
 * stroke drawn on it starts from it. Contacts are found again in the new pose; the key's pins
 * stay on their joints (on their partners when `pinPartner` maps them: a mirror) at the joints'
 * new positions, so the next stroke holds them where the pose has them. Fails, changing
 * nothing, on a frame outside the sequence or a pose that does not fit the character.
 * Returns the keyframe's index.
 */
Expected<int> setKeyframePose(Project &project, const Character &character, int frame, const Pose &pose,
                              PoseSource source, const std::vector<int> *pinPartner = nullptr);

} // namespace linea
