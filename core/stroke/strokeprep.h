#pragma once
// stroke/: strokes as drawn (pixels + camera), their preparation and the LOA-shaped curve fit.

#include "math/types.h"
#include "util/expected.h"

#include <cstddef>
#include <span>
#include <vector>

namespace linea {

/**
 * The most points a stroke may have (a tablet at 240 Hz gives 144,000 in ten minutes); more is
 * refused, when read from a project and when prepared. A stroke costs 16 bytes a point.
 */
constexpr size_t kMaxStrokePoints = 1'000'000;

/** How a raw stroke is cleaned before fitting (defaults suit a mouse or a tablet at 1x DPI). */
struct StrokePrepOptions {
    int sampleCount = 65;       ///< arc-length samples out (odd, so the middle sample splits the stroke)
    double minLengthPx = 8.0;   ///< shorter strokes are refused: a click, not a line
    double jitterPx = 0.75;     ///< input points closer than this to the last kept one are dropped
    int maxInputPoints = 4096;  ///< after jitter removal, denser input is decimated to this many
};

/** A stroke resampled at uniform arc length, in pixels, in drawing order. */
struct PreparedStroke {
    std::vector<Vec2> samples; ///< sampleCount points, first and last at the stroke's extremities
    double length = 0;         ///< arc length of the cleaned polyline, pixels
    int keptPoints = 0;        ///< input points that survived duplicate/jitter removal
};

/**
 * Cleans and resamples a raw stroke: refuses non-finite coordinates, more than
 * kMaxStrokePoints, fewer than two distinct points and strokes shorter than minLengthPx with a message the user can act on; drops
 * duplicates and jitter; decimates huge inputs; then resamples by arc length. Self-crossing
 * strokes are accepted (their fit is just poorer).
 */
Expected<PreparedStroke> prepareStroke(std::span<const Vec2> points, const StrokePrepOptions &options = {});

/** Arc length of a polyline, pixels. */
double polylineLength(std::span<const Vec2> points);

/**
 * One pass of Chaikin's corner cutting, ends kept: the rounding a hand gives a polyline's joints
 * when it draws through them. Writes 2 x in.size() points to `out` (sized for them; allocation-
 * free) and returns how many; fewer than three points are copied as they are.
 */
size_t cutCorners(std::span<const Vec2> in, std::span<Vec2> out);

/** n points evenly spaced by arc length along a polyline, first and last at its ends. */
std::vector<Vec2> resamplePolyline(std::span<const Vec2> points, int n);

/** Distance from a point to a polyline (its closest segment). */
double distanceToPolyline(const Vec2 &p, std::span<const Vec2> polyline);

} // namespace linea
