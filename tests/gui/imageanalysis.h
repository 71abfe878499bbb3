#pragma once
// Reading the canvas's frames in tests: which pixels are the wooden character, and where.

#include "character/character.h"
#include "math/camera.h"

#include <QImage>
#include <QRect>

namespace linea::test {

/** Warm, saturated enough to be the wood material, and not the grey backdrop, grid or shadow. */
bool isWood(QRgb pixel);

struct Silhouette {
    QRect bounds;  ///< bounding box of the wood pixels (empty when there are none)
    int count = 0; ///< number of wood pixels
};
Silhouette woodSilhouette(const QImage &image);

/** Pixel bounding box of the character's CPU-skinned vertices, projected with projectToPixels. */
QRectF projectedBounds(const Character &character, const Pose &pose, const Camera &camera,
                       const Viewport &viewport);

} // namespace linea::test
