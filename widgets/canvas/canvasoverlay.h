#pragma once
// What the canvas draws over the scene, in widget pixels: the stroke being drawn (pressure as
// width), the keyframe's last line of action with its fitted curve and the bones it posed in
// yellow (paper Fig. 3 and 9), the stroke history faded, the body line hovered in the panel.

#include "canvas/overlaygeometry.h"
#include "character/character.h"
#include "project/project.h"

#include <span>
#include <string>
#include <vector>

namespace linea {

/** True when two strokes' views are the same camera and viewport (their pixels then agree). */
bool sameView(const Camera &a, const Viewport &va, const Camera &b, const Viewport &vb);

/** The LOA-shaped curve (§2) fitted to a stroke, sampled in pixels; empty if it does not prepare. */
std::vector<Vec2> fittedCurvePixels(const Stroke &stroke, int samples = 64);

struct CanvasOverlayInput {
    const Character *character = nullptr;
    std::span<const Vec3> joints; ///< world positions of the pose on screen (animated or previewed)
    Camera camera;
    Viewport viewport;
    const Keyframe *keyframe = nullptr; ///< the current frame's keyframe, if any
    bool showLineOfAction = true;
    bool showHistory = false;
    std::string hoveredLine;            ///< body line hovered in the panel, or empty
    std::span<const Vec2> stroke;       ///< the stroke being drawn
    std::span<const double> strokeWidths;
};

namespace overlaycolors {
constexpr Rgba kStroke{0.13f, 0.17f, 0.32f, 1.0f};
constexpr Rgba kCurve{0.80f, 0.18f, 0.10f, 0.95f};
constexpr Rgba kSolvedBones{1.0f, 0.86f, 0.05f, 0.95f}; ///< the paper's yellow
constexpr Rgba kHoveredBones{0.15f, 0.80f, 1.0f, 0.95f};
constexpr Rgba kHistory{0.20f, 0.24f, 0.45f, 0.35f};
} // namespace overlaycolors

std::vector<OverlayVertex> buildCanvasOverlay(const CanvasOverlayInput &in);

} // namespace linea
