#pragma once
// Shared by the canvas_*_tests: a shown canvas over a document, and strokes sent as a hand would.

#include "document.h"
#include "canvas/framebench.h"
#include "view/scenegeometry.h"
#include "canvas/sketchcanvas.h"

#include "skeleton/skeleton.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QThread>

#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace linea::test {

struct CanvasFixture {
    Document document;
    SketchCanvas canvas{&document};

    explicit CanvasFixture(Character character, int w = 800, int h = 600)
    {
        document.setCharacter(std::move(character));
        canvas.resize(w, h);
        canvas.show();
        REQUIRE(waitForExposed(canvas));
    }
    void view(ViewPreset preset)
    {
        OrbitCamera orbit;
        orbit.setPreset(preset);
        orbit.frame(characterBounds(*document.character(), document.pose()), canvas.viewport());
        canvas.setOrbitCamera(orbit);
    }
    QImage grab() { return canvas.grabFramebuffer(); }
};

inline void waitMs(int ms)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

inline void sendMouse(QWidget &w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
                      Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent event(type, pos, w.mapToGlobal(pos), button, buttons, mods);
    QCoreApplication::sendEvent(&w, &event);
}

/** A left drag through pixel points (Shift for a secondary line). */
inline void drawThrough(QWidget &w, const std::vector<Vec2> &points, Qt::KeyboardModifiers mods = {})
{
    auto at = [](const Vec2 &p) { return QPointF(p.x(), p.y()); };
    sendMouse(w, QEvent::MouseButtonPress, at(points.front()), Qt::LeftButton, Qt::LeftButton, mods);
    for (size_t i = 1; i < points.size(); ++i)
        sendMouse(w, QEvent::MouseMove, at(points[i]), Qt::NoButton, Qt::LeftButton, mods);
    sendMouse(w, QEvent::MouseButtonRelease, at(points.back()), Qt::LeftButton, Qt::NoButton, mods);
}

/**
 * Pixels along the canvas's projection of a body line in the document's current pose after
 * turning each inner joint by `bend` about `axis` (world axes equal the mannequin's local ones
 * at rest): a stroke a user would draw to bend that line.
 */
inline std::vector<Vec2> bentLine(const Document &document, const SketchCanvas &canvas, const std::string &id,
                                  const Vec3 &axis, double bend, size_t skipInner = 0)
{
    const Character &c = *document.character();
    const BodyLine *line = c.findBodyLine(id);
    REQUIRE(line != nullptr);
    Pose pose = document.pose();
    for (size_t i = 1 + skipInner; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = pose.rotations[line->joints[i]] * Quat(Eigen::AngleAxisd(bend, axis));
    const auto world = worldPositions(c.skeleton, pose);
    std::vector<Vec2> pixels;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 5; ++k)
            pixels.push_back(projectToPixels(canvas.camera(), canvas.viewport(),
                                             world[line->joints[i]] +
                                                 (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 5.0)));
    pixels.push_back(projectToPixels(canvas.camera(), canvas.viewport(), world[line->joints.back()]));
    return pixels;
}

inline std::vector<Vec2> bentLine(const CanvasFixture &f, const std::string &id, const Vec3 &axis, double bend,
                                  size_t skipInner = 0)
{
    return bentLine(f.document, f.canvas, id, axis, bend, skipInner);
}

/** Pixels for which pred holds. */
inline int countPixels(const QImage &image, const std::function<bool(QRgb)> &pred)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += pred(image.pixel(x, y));
    return n;
}

/** The solved body line's yellow (paper Fig. 3): strong red and green, little blue. */
inline bool isHighlightYellow(QRgb p)
{
    return qRed(p) > 200 && qGreen(p) > 170 && qBlue(p) < 90;
}

} // namespace linea::test
