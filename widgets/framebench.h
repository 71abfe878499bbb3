#pragma once
// Measuring the canvas's frame time (linea --bench-frames N and the GUI tests).

class QWidget;

namespace linea {

class SketchCanvas;

/** Processes events until the widget's window is exposed (false after timeoutMs). */
bool waitForExposed(QWidget &widget, int timeoutMs = 5000);

struct FrameBenchResult {
    int frames = 0;
    double medianPaintMs = 0; ///< paintGL up to glFinish: the GL work of one frame
    double medianFrameMs = 0; ///< a whole synchronous repaint, including compositing the window
};

/** Repaints a shown canvas n times, turning the camera a little each frame, and takes medians. */
FrameBenchResult benchFrames(SketchCanvas &canvas, int n);

} // namespace linea
