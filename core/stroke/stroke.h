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

/** What the solver decided for a stroke (written to the project as "result"). */
struct StrokeResult {
    std::string bodyLine;  ///< resolved body-line id
    bool reversed = false; ///< drawn from the line's second extremity towards its first
    double energy = 0;     ///< final energy of problem (1)

    bool operator==(const StrokeResult &) const = default;
};

/** One stroke as the user drew it, with the view it was drawn in. */
struct Stroke {
    StrokeKind kind = StrokeKind::LineOfAction;
    std::string bodyLine = "auto"; ///< requested: "auto" or a body-line id
    Viewport viewport;
    Camera camera;
    std::vector<Vec2> points;      ///< pixels, origin top-left, y down, in drawing order
    std::optional<StrokeResult> result;
};

} // namespace linea
