#include "framebench.h"

#include "sketchcanvas.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QWindow>

#include <algorithm>
#include <chrono>
#include <vector>

namespace linea {

namespace {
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
    std::vector<double> paint, frame;
    for (int i = 0; i < n; ++i) {
        OrbitCamera orbit = canvas.orbitCamera();
        orbit.orbit(2.0, 0.0);
        canvas.setOrbitCamera(orbit);
        const auto start = std::chrono::steady_clock::now();
        canvas.repaint();
        frame.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        paint.push_back(canvas.lastFrameMs());
        QCoreApplication::processEvents();
    }
    canvas.setFrameTiming(false);
    return {n, median(paint), median(frame)};
}

} // namespace linea
