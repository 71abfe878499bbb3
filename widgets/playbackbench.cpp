#include "playbackbench.h"

#include "document.h"
#include "canvas/framebench.h"
#include "playback.h"
#include "canvas/sketchcanvas.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace linea {

namespace {

double secondsOf(const QElapsedTimer &clock)
{
    return clock.nsecsElapsed() * 1e-9;
}

void runEventsFor(double seconds)
{
    QElapsedTimer clock;
    clock.start();
    while (secondsOf(clock) < seconds) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
}

// Frames painted, not repaint() calls: Qt may defer a GL surface's paint while a frame is being
// presented, and a bare repaint() loop once "drew" 478,031 frames a second (framebench.h).
double repaintRate(SketchCanvas &canvas, double seconds)
{
    QElapsedTimer clock;
    clock.start();
    int frames = 0;
    while (secondsOf(clock) < seconds)
        frames += paintNow(canvas);
    return frames / secondsOf(clock);
}

double samplingRate(const Document &shown, double seconds)
{
    Document alone; // no views: what the document's cached sampling costs by itself
    alone.resetProject(shown.project(), *shown.character(), QString());
    const int length = std::max(shown.project().length, 1);
    QElapsedTimer clock;
    clock.start();
    int samples = 0;
    while (secondsOf(clock) < seconds)
        alone.setCurrentFrame(++samples % length);
    return samples / secondsOf(clock);
}

} // namespace

PlaybackBenchResult benchPlayback(SketchCanvas &canvas, double seconds)
{
    PlaybackBenchResult r;
    Document &document = *canvas.document();
    r.canvasRepaintsPerSecond = repaintRate(canvas, seconds / 2);
    r.documentSamplesPerSecond = samplingRate(document, seconds / 4);

    document.setFps(60);
    r.fps = document.project().fps;
    int swapped = 0, lastFrame = -1;
    const auto onSwap = QObject::connect(&canvas, &SketchCanvas::framePresented, [&] { ++swapped; });
    const auto onPose = QObject::connect(&document, &Document::poseChanged, [&] {
        r.playFramesPosed += document.currentFrame() != lastFrame;
        lastFrame = document.currentFrame();
    });
    Playback playback(&document);
    QElapsedTimer clock;
    clock.start();
    playback.play();
    runEventsFor(seconds);
    playback.pause();
    r.playUpdatesPerSecond = swapped / secondsOf(clock);
    r.playShown = playback.shownFrames();
    r.playDropped = playback.droppedFrames();
    QObject::disconnect(onSwap);
    QObject::disconnect(onPose);

    const int length = std::max(document.project().length, 1);
    clock.restart();
    int frames = 0, step = 0;
    while (secondsOf(clock) < seconds) {
        document.setCurrentFrame(++step % length);
        frames += paintNow(canvas);
    }
    r.scrubUpdatesPerSecond = frames / secondsOf(clock);
    return r;
}

} // namespace linea
