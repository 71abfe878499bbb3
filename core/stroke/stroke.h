#pragma once
// stroke/: strokes as drawn (pixels + camera), their preparation and the LOA-shaped curve fit.

#include "math/camera.h"

#include <optional>
#include <string>
#include <vector>

namespace linea {

enum class StrokeKind { LineOfAction, Secondary };

/** "line_of_action" / "secondary". */
const char *strokeKindId(StrokeKind kind);
std::optional<StrokeKind> strokeKindFromId(std::string_view id);

/**
 * A joint held at a world position while a stroke is solved: a pin the user set on the canvas
 * (a hand on a hip, a knee on the ground), or a contact with the floor (docs/project-format.md).
 */
struct JointPin {
    std::string joint;            ///< joint name in the character's skeleton
    Vec3 position = Vec3::Zero(); ///< world position, in the character's units

    bool operator==(const JointPin &) const = default;
};

/** What the solver decided for a stroke (written to the project as "result"). */
struct StrokeResult {
    std::string bodyLine;  ///< resolved body-line id
    bool reversed = false; ///< drawn from the line's second extremity towards its first
    double energy = 0;     ///< final energy of problem (1)
    /// Joints the solve planted because they touched the floor when the stroke started and are
    /// not on the drawn line (feet, hands), held where they were (issue 13, "Contacts").
    std::vector<std::string> contacts;

    bool operator==(const StrokeResult &) const = default;
};

/** One stroke as the user drew it, with the view it was drawn in. */
struct Stroke {
    StrokeKind kind = StrokeKind::LineOfAction;
    std::string bodyLine = "auto"; ///< requested: "auto" or a body-line id
    Viewport viewport;
    Camera camera;
    std::vector<Vec2> points;      ///< pixels, origin top-left, y down, in drawing order
    /// The user's pins in effect when the stroke was drawn: held by its solve, so a replayed
    /// history gives the pose the canvas showed.
    std::vector<JointPin> pins;
    std::optional<StrokeResult> result;
};

} // namespace linea
