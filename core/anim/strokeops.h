#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "project/project.h"
#include "solve/bodylinechoice.h"
#include "solve/strokehistory.h"

namespace linea {

/**
 * Stroke-level edits of a keyframe, for the app's undo commands (keyframeops.h has the
 * keyframe-level ones). Each either succeeds or fails with an Error and changes nothing.
 * Strokes are solved with the caller's StrokeSolver so its workspaces are reused.
 */

// keyframeStartPose / keyframeFinalPose (the stroke-history rule) come from solve/strokehistory.h.

/**
 * Appends a stroke to the keyframe at `frame` and solves it from the keyframe's current pose, so
 * redrawing a stroke refines the pose. The first stroke also records base_pose, so later edits of
 * earlier keyframes never move this one. A stroke without pins takes the keyframe's (held by its
 * solve and every replay), and the project's floor option. Writes the stroke's result, the
 * keyframe's pose and its contacts (solvedContacts).
 */
Expected<StrokeSolveSummary> appendStroke(Project &project, const Character &character, int frame, Stroke stroke,
                                          StrokeSolver &solver, const IterationCallback &callback = {});

/**
 * Removes the keyframe's last stroke and replays the others from its base_pose: the pose goes
 * back to what the remaining strokes give. Returns the removed stroke (what undo appends again).
 */
Expected<Stroke> removeLastStroke(Project &project, const Character &character, int frame, StrokeSolver &solver);

/**
 * Replays the strokes of the keyframe at `index` from its start pose, writing results and pose.
 * Fails, changing nothing, when a stroke no longer solves.
 */
Status replayKeyframe(Project &project, const Character &character, int index, StrokeSolver &solver);

// changeCharacter (the same strokes on another rig, or the same rig again) is in anim/characterchange.h.

} // namespace linea
