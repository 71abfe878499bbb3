#pragma once
// Measuring playback and scrubbing on a shown canvas (linea --bench-frames N): figures to
// report, never to pass or fail on, since they depend on the machine and on its load.

namespace linea {

class SketchCanvas;

struct PlaybackBenchResult {
    double fps = 0;                  ///< the rate played at
    double canvasRepaintsPerSecond = 0; ///< the canvas alone, same pose each frame (paintNow)
    double documentSamplesPerSecond = 0; ///< a document without views stepping frames: sampling alone
    double playUpdatesPerSecond = 0; ///< frames the canvas presented while playing
    int playFramesPosed = 0;         ///< pose changes to another frame while playing
    int playShown = 0, playDropped = 0; ///< Playback's own count: frames shown and skipped
    double scrubUpdatesPerSecond = 0; ///< setCurrentFrame then paint, as fast as it goes
};

/**
 * Plays the canvas's document at 60 fps for `seconds` (the document's fps is set to 60, an undo
 * step), then scrubs it for as long, after measuring the canvas's and the sampling's own rates.
 */
PlaybackBenchResult benchPlayback(SketchCanvas &canvas, double seconds);

} // namespace linea
