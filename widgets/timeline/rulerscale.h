#pragma once
// timeline/: the timeline under the canvas: ruler, keyframe markers, scrubbing, playback bar.

namespace linea {

/**
 * How far apart the ruler's numbered ticks are, in frames: the smallest of 1, 2, 5, 10, 20, 50, ...
 * and of whole seconds at fps (1 s, 2 s, 5 s, 10 s, ...) that leaves at least minPixels between
 * labels. At 24 fps zooming out goes 1, 2, 5, 10, 24, 48, ...: seconds as soon as they fit.
 */
int rulerLabelStep(double pixelsPerFrame, double fps, double minPixels = 40);

/** The spacing of the small ticks between labels, in frames (a divisor of labelStep). */
int rulerTickStep(int labelStep, double pixelsPerFrame, double minPixels = 5);

} // namespace linea
