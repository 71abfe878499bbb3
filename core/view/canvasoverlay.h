#pragma once
// view/: what the canvas draws over the scene, in widget pixels: the stroke being drawn (pressure
// as width), the keyframe's last line of action with its fitted curve and the bones it posed in
// yellow (paper Fig. 3 and 9), the stroke history faded, the body line hovered in the panel, the
// keyframe's pins and contacts, and the joint under the cursor.

#include "character/character.h"
#include "project/project.h"
#include "view/overlaygeometry.h"
#include "view/shotcamera.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace linea {

/**
 * How pixels of one view map to another's: the same camera seen through another viewport size
 * (the vertical field of view is kept, so offsets from the centre scale with the height).
 */
struct PixelMapping {
    Vec2 fromCentre = Vec2::Zero(), toCentre = Vec2::Zero();
    double scale = 1;

    Vec2 operator()(const Vec2 &p) const { return toCentre + scale * (p - fromCentre); }
};

/**
 * The mapping from pixels drawn with camera a over viewport va to pixels of camera b over vb,
 * when a and b are the same camera (view/orbitcamera.h sameCamera); nullopt otherwise (a drawn
 * stroke only means something in the view it was drawn in).
 */
std::optional<PixelMapping> pixelMapping(const Camera &a, const Viewport &va, const Camera &b,
                                         const Viewport &vb);

/** The LOA-shaped curve (§2) fitted to a stroke, sampled in pixels; empty if it does not prepare. */
std::vector<Vec2> fittedCurvePixels(const Stroke &stroke, int samples = 64);

/** Everything the overlay shows; add a field here for a new marker (and draw it in buildCanvasOverlay). */
struct CanvasOverlayInput {
    const Character *character = nullptr;
    std::span<const Vec3> joints; ///< world positions of the pose on screen (animated or previewed)
    /// Per joint, world_pose * world_rest^-1 of the pose on screen (what skins the mesh): where a
    /// body line's tips are (BodyLine::tips). Empty: lines are drawn through their joints only.
    std::span<const RigidTransform> skinning;
    Camera camera;
    Viewport viewport;
    const Keyframe *keyframe = nullptr; ///< the current frame's keyframe, if any
    bool showLineOfAction = true;
    /// The keyframe's strokes drawn from this camera; in the shot camera's view (`shot`), every
    /// stroke of the key, those drawn from other views lifted into it (view/shotcamera.h).
    bool showHistory = false;
    const ShotCamera *shot = nullptr; ///< the project's shot camera, if it has one
    std::string hoveredLine;        ///< body line hovered in the panel, or empty
    std::span<const Vec3> pins;     ///< where the keyframe's pins hold their joints (world)
    std::span<const Vec3> contacts; ///< the keyframe's planted extremities (world)
    int hoveredJoint = -1;          ///< the joint under the cursor (what P or Ctrl + click pins)
    std::span<const Vec2> stroke;   ///< the stroke being drawn
    std::span<const double> strokeWidths;
};

namespace overlaycolors {
constexpr Rgba kStroke{0.13f, 0.17f, 0.32f, 1.0f};
constexpr Rgba kCurve{0.80f, 0.18f, 0.10f, 0.95f};
constexpr Rgba kSolvedBones{1.0f, 0.86f, 0.05f, 0.95f}; ///< the paper's yellow
constexpr Rgba kHoveredBones{0.15f, 0.80f, 1.0f, 0.95f};
constexpr Rgba kHistory{0.20f, 0.24f, 0.45f, 0.35f};
constexpr Rgba kHistoryLifted{0.20f, 0.45f, 0.42f, 0.35f}; ///< drawn from another view, seen from the shot
constexpr Rgba kPin{0.86f, 0.10f, 0.40f, 1.0f};      ///< a pinned joint: a ring around a dot
constexpr Rgba kContact{0.59f, 0.43f, 0.24f, 0.85f}; ///< a planted extremity (timeline's brown)
constexpr Rgba kHoveredJoint{0.86f, 0.10f, 0.40f, 0.55f};
} // namespace overlaycolors

std::vector<OverlayVertex> buildCanvasOverlay(const CanvasOverlayInput &in);

} // namespace linea
