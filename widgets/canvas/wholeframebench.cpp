#include "canvas/wholeframebench.h"

#include "canvas/processcpu.h"
#include "canvas/sketchcanvas.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QScreen>

#include <algorithm>
#include <chrono>
#include <vector>

namespace linea {

namespace {

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * v.size()));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

/**
 * Returns once the window system has handled every request sent so far, the swap included: a
 * one-pixel read of the screen under the canvas travels the same connection and waits for its
 * reply (on X11; elsewhere it is at worst a small copy).
 */
void waitForWindowSystem(SketchCanvas &canvas)
{
    const QPoint at = canvas.mapToGlobal(QPoint(0, 0));
    if (QScreen *screen = canvas.screen())
        screen->grabWindow(0, at.x(), at.y(), 1, 1);
}

} // namespace

WholeFrameResult benchWholeFrames(SketchCanvas &canvas, int n, const std::function<void()> &change)
{
    std::vector<double> intervals, cpu;
    using Clock = std::chrono::steady_clock;
    Clock::time_point last;
    double lastCpu = 0;
    int presented = 0;
    const auto connection = QObject::connect(&canvas, &SketchCanvas::framePresented, [&] {
        if (presented > n)
            return;
        waitForWindowSystem(canvas);
        const Clock::time_point now = Clock::now();
        const double nowCpu = processCpuMs();
        if (presented > 0) {
            intervals.push_back(std::chrono::duration<double, std::milli>(now - last).count());
            cpu.push_back(nowCpu - lastCpu);
        }
        last = now;
        lastCpu = nowCpu;
        if (++presented <= n)
            change(); // its repaint request is the next frame
    });
    change();
    QElapsedTimer timeout;
    timeout.start();
    while (presented <= n && timeout.elapsed() < 30000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QObject::disconnect(connection);

    WholeFrameResult r;
    r.frames = static_cast<int>(intervals.size());
    r.medianMs = percentile(intervals, 0.5);
    r.p90Ms = percentile(intervals, 0.9);
    r.medianCpuMs = percentile(cpu, 0.5);
    return r;
}

} // namespace linea
