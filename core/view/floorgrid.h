#pragma once
// The floor grid as antialiased overlay segments in widget pixels, built on the CPU. On software
// GL a per-pixel grid shader cost ~18 ms a frame at 1600x1000; a few thousand thin quads cost
// well under one, and only the pixels the lines cover are shaded.

#include "view/overlaygeometry.h"
#include "math/camera.h"

#include <vector>

namespace linea {

struct FloorGridStyle {
    double unit = 1.0;          ///< sceneUnit(): major lines every unit, minor every unit / 4
    Vec2 centre = Vec2::Zero(); ///< (x, z) the fade is centred on (the camera's target)
    double fadeStart = 1.2;     ///< in units: full strength inside
    double fadeEnd = 6.5;       ///< in units: gone outside
    Rgba color{0.30f, 0.31f, 0.34f, 1.0f};
};

/**
 * The lines of y = 0 within fadeEnd of the centre, faded with distance and where their spacing
 * on screen drops under a few pixels (grazing views would otherwise moire), clipped at the near
 * plane. Empty when the eye is not above the floor.
 */
std::vector<OverlayVertex> floorGridVertices(const Camera &camera, const Viewport &viewport,
                                             const FloorGridStyle &style);

/** Appends one straight segment whose opacity runs linearly from alphaA to alphaB. */
void appendFadedSegment(std::vector<OverlayVertex> &out, const Vec2 &a, const Vec2 &b, float alphaA, float alphaB,
                        double width, const Rgba &color);

} // namespace linea
