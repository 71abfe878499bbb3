#pragma once
// Which parts of the framebuffer a screen-space pass must cover: the tiles that boxes touch,
// merged into runs along each tile row. FXAA over the character's tiles instead of its whole
// bounding box skips the background between spread arms and legs.

#include <QRect>

#include <span>
#include <vector>

namespace linea {

/**
 * The tiles of `tile` pixels (a grid from (0, 0)) that any of `boxes` overlaps, within `bounds`,
 * each row's consecutive tiles merged into one rectangle (clipped to bounds). The rectangles do
 * not overlap and cover every pixel of every box inside bounds.
 */
std::vector<QRect> tileRuns(std::span<const QRect> boxes, const QRect &bounds, int tile);

} // namespace linea
