#pragma once
// Measuring the canvas's frame time (linea --bench-frames N and the GUI tests).

class QWidget;

namespace linea {

class SketchCanvas;

/** Processes events until the widget's window is exposed (false after timeoutMs). */
bool waitForExposed(QWidget &widget, int timeoutMs = 5000);
/** The same for the canvas, whose GL surface is a window of its own: both are exposed. */
bool waitForExposed(SketchCanvas &canvas, int timeoutMs = 5000);

/**
 * Paints and presents a canvas frame now (SketchCanvas::paintNow), or as soon as Qt lets it.
 * False if no frame came within timeoutMs.
 */
bool paintNow(SketchCanvas &canvas, int timeoutMs = 1000);

struct FrameBenchResult {
    int frames = 0;                ///< camera-turning frames painted (of the n asked)
    double medianPaintMs = 0;      ///< paintGL up to glFinish: the GL work of one frame (camera turning)
    double medianFrameMs = 0;      ///< a whole frame from the change to presented on screen (swap included)
    double medianStillPaintMs = 0; ///< paint of a frame after the view stopped (antialiased)
    double stillAntialiasMs = 0;   ///< its antialiasing pass (from separate frames, as below)
    double medianCpuMs = 0;        ///< CPU time of that repaint over all threads (load-independent)
    /// Scrubbing: the camera still, the document's frame advancing one a repaint (the pose, its
    /// shadow and the ghosts change): paint, and the whole step from setCurrentFrame to painted.
    double medianScrubPaintMs = 0, medianScrubFrameMs = 0;
    double medianScrubChangeMs = 0; ///< setCurrentFrame alone: sampling the pose, skinning, the shadow
    double scrubSceneMs = 0, scrubBackdropMs = 0, scrubOverlayMs = 0; ///< its passes' medians
    /// Medians by pass (from separate frames with a glFinish after each pass): character and
    /// ghosts, backdrop (+ reference image), antialiasing, overlay.
    double sceneMs = 0, backdropMs = 0, antialiasMs = 0, overlayMs = 0;
    const char *antialiasing = "none";
};

/**
 * Repaints a shown canvas n times, turning the camera a little each frame, and takes medians;
 * then n frames scrubbing the document's timeline with the camera still; then a few still
 * frames (with the antialiasing moving frames skip on software GL).
 */
FrameBenchResult benchFrames(SketchCanvas &canvas, int n);

} // namespace linea
