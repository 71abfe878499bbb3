#include "canvas/framebench.h"

#include "canvas/processcpu.h"
#include "canvas/sketchcanvas.h"
#include "document.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QWindow>

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace linea {

namespace {
double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

/** Samples of one kind of frame: whole frames first, then frames timed pass by pass. */
struct PhaseSamples {
    std::vector<double> paint, step, change, cpu, scene, backdrop, antialias, overlay;
};

/**
 * n frames, each after `change` (a camera turn or a timeline step), timing the whole GL frame
 * only; then n / 2 more with a glFinish between passes for the breakdown (those flushes cost
 * time of their own, so the whole-frame figure comes from the first run).
 */
PhaseSamples runPhase(SketchCanvas &canvas, int n, const std::function<void()> &change)
{
    PhaseSamples s;
    canvas.setFrameTiming(FrameTiming::Total);
    for (int i = 0; i < n; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuMs();
        change();
        s.change.push_back(msSince(start));
        if (!paintNow(canvas))
            continue;
        s.cpu.push_back(processCpuMs() - cpuStart);
        s.step.push_back(msSince(start));
        s.paint.push_back(canvas.lastFrameTimes().total);
        QCoreApplication::processEvents();
    }
    canvas.setFrameTiming(FrameTiming::Passes);
    for (int i = 0; i < std::max(n / 2, 3); ++i) {
        change();
        if (!paintNow(canvas))
            continue;
        const FrameTimes &t = canvas.lastFrameTimes();
        s.scene.push_back(t.scene);
        s.backdrop.push_back(t.backdrop);
        s.antialias.push_back(t.antialias);
        s.overlay.push_back(t.overlay);
        QCoreApplication::processEvents();
    }
    return s;
}
} // namespace

bool waitForExposed(QWidget &widget, int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        const QWindow *window = widget.window()->windowHandle();
        if (window && window->isExposed())
            return true;
        QThread::msleep(5);
    }
    return false;
}

bool waitForExposed(SketchCanvas &canvas, int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    if (!waitForExposed(static_cast<QWidget &>(canvas), timeoutMs))
        return false;
    while (!canvas.isExposed() && clock.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(5);
    }
    return canvas.isExposed();
}

bool paintNow(SketchCanvas &canvas, int timeoutMs)
{
    const long before = canvas.paintedFrames();
    canvas.paintNow();
    QElapsedTimer wait;
    wait.start();
    while (canvas.paintedFrames() == before && wait.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    return canvas.paintedFrames() != before;
}

FrameBenchResult benchFrames(SketchCanvas &canvas, int n)
{
    FrameBenchResult r;
    const PhaseSamples moving = runPhase(canvas, n, [&] {
        OrbitCamera orbit = canvas.orbitCamera();
        orbit.orbit(2.0, 0.0);
        canvas.setOrbitCamera(orbit);
    });
    r.frames = static_cast<int>(moving.paint.size());
    r.medianPaintMs = median(moving.paint);
    r.medianFrameMs = median(moving.step);
    r.medianCpuMs = median(moving.cpu);
    r.sceneMs = median(moving.scene);
    r.backdropMs = median(moving.backdrop);
    r.antialiasMs = median(moving.antialias);
    r.overlayMs = median(moving.overlay);

    Document *document = canvas.document();
    const int length = std::max(document->project().length, 1);
    const PhaseSamples scrub =
        runPhase(canvas, n, [&] { document->setCurrentFrame((document->currentFrame() + 1) % length); });
    r.medianScrubPaintMs = median(scrub.paint);
    r.medianScrubFrameMs = median(scrub.step);
    r.medianScrubChangeMs = median(scrub.change);
    r.scrubSceneMs = median(scrub.scene);
    r.scrubBackdropMs = median(scrub.backdrop);
    r.scrubOverlayMs = median(scrub.overlay);

    // Still frames: nothing has changed for a while, so software GL adds its FXAA pass.
    std::vector<double> still;
    canvas.setFrameTiming(FrameTiming::Total);
    QElapsedTimer idle;
    idle.start();
    while (idle.elapsed() < 250)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    for (int i = 0; i < std::max(n / 6, 3); ++i)
        if (paintNow(canvas))
            still.push_back(canvas.lastFrameMs());
    std::vector<double> aa;
    canvas.setFrameTiming(FrameTiming::Passes);
    for (int i = 0; i < std::max(n / 6, 3); ++i)
        if (paintNow(canvas))
            aa.push_back(canvas.lastFrameTimes().antialias);
    canvas.setFrameTiming(FrameTiming::Off);
    r.medianStillPaintMs = median(still);
    r.stillAntialiasMs = median(aa);
    r.antialiasing = aaModeId(canvas.antialiasing());
    return r;
}

} // namespace linea
