#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "project/project.h"
#include "util/expected.h"

namespace linea {

/**
 * Keyframe operations on the Project model. Each is one undoable edit: it either succeeds and
 * changes exactly what it names, or fails with an Error and leaves the project untouched. They
 * keep the invariants of Project: keyframes sorted by frame, frames unique and in [0, length).
 * The app wraps each in a QUndoCommand whose undo is the inverse operation (add <-> remove,
 * move a -> b <-> move b -> a, setInterpolation with the previous mode, ...).
 */

constexpr int kMaxSequenceLength = 1000000;
constexpr double kMinFps = 1;
constexpr double kMaxFps = 1000;

/** Index of the keyframe at frame, or -1. */
int findKeyframe(const Project &project, int frame);
/** The keyframe at frame, or nullptr. */
const Keyframe *keyframeAt(const Project &project, int frame);

/** Checks the keyframe invariants (sorted, unique, in range) and fps / length. */
Status validateKeyframes(const Project &project);

/** Inserts keyframe at its frame; error if the frame is taken or outside [0, length). Returns its index. */
Expected<int> addKeyframe(Project &project, Keyframe keyframe);
/** Removes the keyframe at frame and returns it (what undo re-adds). */
Expected<Keyframe> removeKeyframe(Project &project, int frame);
/** Retimes the keyframe at `from` to `to`; error if `to` is taken or out of range. Returns its new index. */
Expected<int> moveKeyframe(Project &project, int from, int to);
/** Copies the keyframe at `from` (strokes, poses, interpolation) to the free frame `to`. */
Expected<int> duplicateKeyframe(Project &project, int from, int to);
/** Sets the interpolation of the segment from the keyframe at frame to the next; returns the old one. */
Expected<Interpolation> setKeyframeInterpolation(Project &project, int frame, Interpolation interpolation);
/** Marks the keyframe at frame as a breakdown or a plain key (Keyframe::breakdown); returns the old flag. */
Expected<bool> setKeyframeBreakdown(Project &project, int frame, bool breakdown);

/**
 * Changes the sequence length (frames). Fails, changing nothing, when a keyframe would fall
 * outside the new range: remove or move it first, so no keyframe is ever dropped silently.
 * Returns the old length.
 */
Expected<int> setSequenceLength(Project &project, int length);
/** Changes the playback rate; keyframes keep their frame numbers. Returns the old fps. */
Expected<double> setSequenceFps(Project &project, double fps);

} // namespace linea
