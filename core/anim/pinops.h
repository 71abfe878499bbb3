#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "project/project.h"
#include "util/expected.h"

#include <optional>
#include <string_view>

namespace linea {

/**
 * Pin edits on a keyframe (issue 13, "Pins"): a pin holds a joint at a world position in the
 * strokes drawn on that key afterwards (appendStroke copies the key's pins into the stroke).
 * Like keyframeops.h, each either succeeds or fails with an Error and changes nothing.
 */

/** The pin of `joint` in the list, or nullptr. */
const JointPin *findPin(const std::vector<JointPin> &pins, std::string_view joint);

/**
 * Pins pin.joint at pin.position on the keyframe at frame, replacing the joint's pin if it has
 * one; returns the pin it replaced (what undo puts back), nullopt if there was none.
 */
Expected<std::optional<JointPin>> setPin(Project &project, int frame, JointPin pin);

/** Removes the joint's pin from the keyframe at frame and returns it (what undo puts back). */
Expected<JointPin> removePin(Project &project, int frame, std::string_view joint);

} // namespace linea
