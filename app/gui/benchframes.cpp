#include "benchframes.h"

#include "mainwindow.h"

#include "canvas/framebench.h"
#include "canvas/sketchcanvas.h"
#include "canvas/wholeframebench.h"
#include "document.h"
#include "playbackbench.h"

#include <cstdio>
#include <string>

namespace linea {

namespace {

void turnCamera(SketchCanvas &canvas)
{
    OrbitCamera orbit = canvas.orbitCamera();
    orbit.orbit(2.0, 0.0);
    canvas.setOrbitCamera(orbit);
}

void stepFrame(Document &document)
{
    document.setCurrentFrame((document.currentFrame() + 1) % std::max(document.project().length, 1));
}

void printWholeFrames(const std::string &what, const WholeFrameResult &r)
{
    std::printf("  %s: median %.2f ms, p90 %.2f ms, CPU %.2f ms (%d frames)\n", what.c_str(), r.medianMs,
                r.p90Ms, r.medianCpuMs, r.frames);
}

/** The GL paint of each kind of frame and by pass, then the playback and scrubbing rates. */
void printPaintFigures(SketchCanvas &canvas, int frames)
{
    const FrameBenchResult r = benchFrames(canvas, frames);
    std::printf(
        "frames %d at 1600x1000: median paint %.2f ms (GL to glFinish), median frame %.2f ms (change to "
        "presented)\n",
        r.frames, r.medianPaintMs, r.medianFrameMs);
    std::printf(
        "  by pass (medians): character %.2f, backdrop %.2f, antialiasing (%s) %.2f, overlay %.2f ms\n",
        r.sceneMs, r.backdropMs, r.antialiasing, r.antialiasMs, r.overlayMs);
    std::printf("  CPU time of a repaint, all threads: %.2f ms; still (antialiased) frame paint %.2f ms "
                "(antialiasing %.2f)\n",
                r.medianCpuMs, r.medianStillPaintMs, r.stillAntialiasMs);
    std::printf(
        "  scrubbing, camera still: median paint %.2f ms, median step (set frame to painted) %.2f ms\n",
        r.medianScrubPaintMs, r.medianScrubFrameMs);
    std::printf(
        "    by pass (medians): character %.2f, backdrop %.2f, overlay %.2f ms; setCurrentFrame %.2f ms\n",
        r.scrubSceneMs, r.scrubBackdropMs, r.scrubOverlayMs, r.medianScrubChangeMs);
    const PlaybackBenchResult p = benchPlayback(canvas, 2.0);
    std::printf("playback: canvas alone %.1f repaints/s, document sampling %.0f frames/s\n",
                p.canvasRepaintsPerSecond, p.documentSamplesPerSecond);
    std::printf(
        "  playing at %.0f fps for 2 s: %.1f canvas updates/s, %d frames posed, %d shown and %d dropped\n",
        p.fps, p.playUpdatesPerSecond, p.playFramesPosed, p.playShown, p.playDropped);
    std::printf("  scrubbing as fast as it paints: %.1f canvas updates/s\n", p.scrubUpdatesPerSecond);
}

/** Whole frames of a shown canvas: the camera turning, then the timeline stepping. */
void printWholeFrames(const std::string &where, Document &document, SketchCanvas &canvas, int frames)
{
    printWholeFrames(where + ", camera turning",
                     benchWholeFrames(canvas, frames, [&] { turnCamera(canvas); }));
    printWholeFrames(where + ", stepping the timeline",
                     benchWholeFrames(canvas, frames, [&] { stepFrame(document); }));
}

/** The same in the main window at 1600x1000, where the timeline is repainted around the canvas. */
int printMainWindowFrames(Document &document, int frames)
{
    MainWindow window(&document);
    window.resize(1600, 1000);
    window.show();
    SketchCanvas &canvas = *window.canvas();
    if (!waitForExposed(canvas))
        return 1;
    paintNow(canvas);
    printWholeFrames("main window at 1600x1000 (canvas " + std::to_string(canvas.width()) + "x" +
                         std::to_string(canvas.height()) + ")",
                     document, canvas, frames);
    return 0;
}

} // namespace

int runFrameBench(Document &document, int frames)
{
    {
        SketchCanvas canvas(&document); // gone before the main window's: one canvas listens at a time
        canvas.resize(1600, 1000);
        canvas.show();
        if (!waitForExposed(canvas))
            return 1;
        paintNow(canvas); // the first frame compiles shaders and uploads the mesh
        printPaintFigures(canvas, frames);
        std::printf(
            "whole frame (presented to presented, rendering continuously, window system included):\n");
        printWholeFrames("canvas alone at 1600x1000", document, canvas, frames);
    }
    return printMainWindowFrames(document, frames);
}

} // namespace linea
