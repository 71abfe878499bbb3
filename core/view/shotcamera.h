#pragma once
// view/: the shot camera's geometry (Project::shotCamera): whether a view is the shot, where the
// shot's frame lies in it, and a stroke drawn from another camera seen from the shot.

#include "math/camera.h"
#include "project/project.h"

#include <optional>
#include <span>
#include <vector>

namespace linea {

/** The shot camera a view gives: its camera, and its size as the shot's frame. */
ShotCamera shotFromView(const Camera &camera, const Viewport &viewport);

/** True when the view is the shot camera (to rounding, as view/orbitcamera.h sameCamera). */
bool isShotView(const ShotCamera &shot, const Camera &camera);

/** A rectangle in pixels, origin top-left, y down. */
struct PixelRect {
    Vec2 topLeft = Vec2::Zero();
    Vec2 size = Vec2::Zero();
};

/**
 * Where the shot's frame (its viewport when it was set) lies in a view of the same camera over
 * `viewport`: centred, scaled by the heights (the vertical field of view is kept). nullopt when
 * the view is not the shot camera.
 */
std::optional<PixelRect> shotFrameInView(const ShotCamera &shot, const Camera &camera,
                                         const Viewport &viewport);

/**
 * A stroke's pixels seen from another camera: each point is lifted onto the plane that faces the
 * stroke's own camera through `anchor` (the body line it posed, as posed now), then projected
 * through `camera` over `viewport`. A stroke only fixes two dimensions; that plane is where its
 * solve put the line in depth, to first order (paper §5: depth comes from other views).
 */
std::vector<Vec2> liftedStrokePixels(const Stroke &stroke, std::span<const Vec2> points, const Vec3 &anchor,
                                     const Camera &camera, const Viewport &viewport);

} // namespace linea
