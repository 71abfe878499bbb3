#include "framebench.h"

#include "sketchcanvas.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QWindow>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

namespace linea {

namespace {
// CPU time of the whole process, every thread: on software GL (llvmpipe's rasteriser threads)
// this is the frame's real cost even when other processes share the cores.
double processCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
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

FrameBenchResult benchFrames(SketchCanvas &canvas, int n)
{
    canvas.setFrameTiming(true);
    std::vector<double> paint, frame, scene, backdrop, aa, overlay, cpu;
    for (int i = 0; i < n; ++i) {
        OrbitCamera orbit = canvas.orbitCamera();
        orbit.orbit(2.0, 0.0);
        canvas.setOrbitCamera(orbit);
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuMs();
        canvas.repaint();
        cpu.push_back(processCpuMs() - cpuStart);
        frame.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        const FrameTimes &t = canvas.lastFrameTimes();
        paint.push_back(t.total);
        scene.push_back(t.scene);
        backdrop.push_back(t.backdrop);
        aa.push_back(t.antialias);
        overlay.push_back(t.overlay);
        QCoreApplication::processEvents();
    }
    // Still frames: the view has not moved for a while, so software GL adds its FXAA pass.
    std::vector<double> still;
    QElapsedTimer idle;
    idle.start();
    while (idle.elapsed() < 200)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    for (int i = 0; i < std::max(n / 6, 3); ++i) {
        canvas.repaint();
        still.push_back(canvas.lastFrameMs());
    }
    canvas.setFrameTiming(false);
    FrameBenchResult r;
    r.medianStillPaintMs = median(still);
    r.frames = n;
    r.medianPaintMs = median(paint);
    r.medianFrameMs = median(frame);
    r.medianCpuMs = median(cpu);
    r.sceneMs = median(scene);
    r.backdropMs = median(backdrop);
    r.antialiasMs = median(aa);
    r.overlayMs = median(overlay);
    r.antialiasing = aaModeId(canvas.antialiasing());
    return r;
}

} // namespace linea
