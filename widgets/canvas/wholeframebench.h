#pragma once
// The whole canvas frame as a user gets it (linea --bench-frames N): not the GL work of one
// paint (framebench.h) but the time from one frame on screen to the next while the canvas
// renders continuously, with everything Qt and the window system do in between.

#include <functional>

namespace linea {

class SketchCanvas;

struct WholeFrameResult {
    int frames = 0;         ///< intervals measured (of the n asked)
    double medianMs = 0;    ///< presented to presented, median
    double p90Ms = 0;       ///< its 90th percentile
    double medianCpuMs = 0; ///< process CPU time over one interval, all threads (load-independent)
};

/**
 * Renders n + 1 frames back to back: each presented frame (its buffers swapped, then a one-pixel
 * read back from the window system, a round trip that returns once the server holds the frame)
 * calls `change` (a camera turn, a playback step), whose repaint request makes the next frame.
 * The interval between two presented frames is the whole frame: event loop, Qt's repaint
 * handling and any backing-store flush of the window around the canvas, the GL paint, the swap.
 */
WholeFrameResult benchWholeFrames(SketchCanvas &canvas, int n, const std::function<void()> &change);

} // namespace linea
