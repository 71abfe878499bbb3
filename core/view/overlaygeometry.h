#pragma once
// The canvas's 2-D overlay (strokes, fitted curves, highlighted bones) as antialiased triangle
// strips in widget pixels, built on the CPU without GL.

#include "math/types.h"

#include <span>
#include <vector>

namespace linea {

struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;
};

/** One overlay vertex: pixel position, colour, (signed distance from the centre, half width). */
struct OverlayVertex {
    float x, y, r, g, b, a, edge, halfWidth;
};

/**
 * Appends a polyline of per-point widths (pixels) as GL_TRIANGLES with a one-pixel feather, so
 * the overlay shader antialiases it. Joins are mitred (limited) so translucent lines do not
 * darken where segments meet. widths.size() is points.size() or 1.
 */
void appendPolyline(std::vector<OverlayVertex> &out, std::span<const Vec2> points, std::span<const double> widths,
                    const Rgba &color);
void appendPolyline(std::vector<OverlayVertex> &out, std::span<const Vec2> points, double width, const Rgba &color);

/** Appends a filled disc (antialiased rim), for joints on a highlighted body line. */
void appendDisc(std::vector<OverlayVertex> &out, const Vec2 &centre, double radius, const Rgba &color);

} // namespace linea
