// The canvas, shown under Xvfb: what it draws and how the mouse moves its camera.
#include <catch2/catch.hpp>

#include "document.h"
#include "canvas/framebench.h"
#include "imageanalysis.h"
#include "view/floorgrid.h"
#include "view/scenegeometry.h"
#include "canvas/sketchcanvas.h"
#include "character/mannequin.h"
#include "testcharacter.h"

#include <QCoreApplication>
#include <QUndoStack>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QThread>
#include <QWheelEvent>

#include <cmath>
#include <iostream>

using namespace linea;

namespace {

struct ShownCanvas {
    Document document;
    SketchCanvas canvas{&document};

    explicit ShownCanvas(Character character, int w = 800, int h = 600)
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

void wait(int ms)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

void send(QWidget &w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
          Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent event(type, pos, w.mapToGlobal(pos), button, buttons, mods);
    QCoreApplication::sendEvent(&w, &event);
}

void drag(QWidget &w, QPointF from, QPointF to, Qt::MouseButton button, Qt::KeyboardModifiers mods = {})
{
    send(w, QEvent::MouseButtonPress, from, button, button, mods);
    for (int i = 1; i <= 10; ++i)
        send(w, QEvent::MouseMove, from + (to - from) * (i / 10.0), Qt::NoButton, button, mods);
    send(w, QEvent::MouseButtonRelease, to, button, Qt::NoButton, mods);
}

// The wood silhouette must sit where core's projection of the CPU-skinned mesh says.
void requireSilhouetteMatchesProjection(ShownCanvas &shown, double tolerancePx)
{
    const QImage image = shown.grab();
    REQUIRE(image.size() == QSize(800, 600));
    const test::Silhouette s = test::woodSilhouette(image);
    const QRectF expected = test::projectedBounds(*shown.document.character(), shown.document.pose(),
                                                  shown.canvas.camera(), shown.canvas.viewport());
    INFO("wood pixels " << s.count << ", bounds " << s.bounds.left() << "," << s.bounds.top() << " - "
                        << s.bounds.right() << "," << s.bounds.bottom() << "; projected " << expected.left()
                        << "," << expected.top() << " - " << expected.right() << "," << expected.bottom());
    REQUIRE(s.count > 8000);
    REQUIRE(std::abs(s.bounds.left() - expected.left()) < tolerancePx);
    REQUIRE(std::abs(s.bounds.right() + 1 - expected.right()) < tolerancePx);
    REQUIRE(std::abs(s.bounds.top() - expected.top()) < tolerancePx);
    REQUIRE(std::abs(s.bounds.bottom() + 1 - expected.bottom()) < tolerancePx);
}

} // namespace

TEST_CASE("the canvas draws the character in wood colours on a backdrop that is not wood")
{
    ShownCanvas shown(test::makeBoxFigure());
    shown.view(ViewPreset::Front);
    const QImage image = shown.grab();
    for (const QPoint corner : {QPoint(2, 2), QPoint(797, 2)}) {
        const QRgb bg = image.pixel(corner);
        REQUIRE_FALSE(test::isWood(bg));
        REQUIRE(qGray(bg) > 60); // a visible gradient, not a black or failed clear
    }
    const test::Silhouette s = test::woodSilhouette(image);
    const QRect centre(300, 150, 200, 300);
    int inCentre = 0;
    for (int y = centre.top(); y <= centre.bottom(); ++y)
        for (int x = centre.left(); x <= centre.right(); ++x)
            inCentre += test::isWood(image.pixel(x, y));
    REQUIRE(inCentre > 5000);
    REQUIRE(s.bounds.center().x() == Approx(400).margin(15));
}

TEST_CASE("the silhouette matches core's projection from the front, the side and three-quarter")
{
    ShownCanvas shown(test::makeBoxFigure());
    for (const ViewPreset preset : {ViewPreset::Front, ViewPreset::Side, ViewPreset::ThreeQuarter}) {
        INFO("preset " << int(preset));
        shown.view(preset);
        requireSilhouetteMatchesProjection(shown, 3.0);
    }
}

TEST_CASE("GPU skinning follows the document's pose like core's skinning does")
{
    ShownCanvas shown(test::makeBoxFigure());
    shown.view(ViewPreset::Front);
    const Skeleton &skeleton = shown.document.character()->skeleton;
    Pose pose = Pose::rest(skeleton);
    pose.root += Vec3(0.25, 0.0, 0.0);
    // Raise the left arm sideways and bend the right knee: the silhouette widens asymmetrically.
    pose.rotations[skeleton.find("left_shoulder")] = Quat(Eigen::AngleAxisd(1.4, Vec3::UnitZ()));
    pose.rotations[skeleton.find("right_knee")] = Quat(Eigen::AngleAxisd(-1.2, Vec3::UnitX()));
    const QRect restBounds = test::woodSilhouette(shown.grab()).bounds;
    shown.document.setPose(pose);
    requireSilhouetteMatchesProjection(shown, 3.0);
    REQUIRE(test::woodSilhouette(shown.grab()).bounds.right() > restBounds.right() + 60);
}

TEST_CASE("an orbit drag upwards stops with the eye above the floor, the grid still drawn")
{
    ShownCanvas shown(makeMannequin());
    shown.view(ViewPreset::Front);
    SketchCanvas &canvas = shown.canvas;
    const FloorGridStyle style;
    REQUIRE_FALSE(floorGridVertices(canvas.camera(), canvas.viewport(), style).empty());
    // 60 px up turns the view 24 degrees down: from the front view's eye height, under the floor.
    const OrbitCamera start = canvas.orbitCamera();
    REQUIRE(start.target.y() + start.distance * std::sin((start.pitchDeg - 24) * M_PI / 180) < 0);
    drag(canvas, {400, 300}, {400, 240}, Qt::RightButton);
    const OrbitCamera stopped = canvas.orbitCamera();
    INFO("pitch " << start.pitchDeg << " -> " << stopped.pitchDeg << ", eye height " << stopped.eye().y());
    CHECK(stopped.pitchDeg < start.pitchDeg); // it turned down as far as it could
    CHECK(stopped.eye().y() == Approx(CameraController::kEyeAboveFloor * stopped.distance).margin(1e-9));
    CHECK_FALSE(floorGridVertices(canvas.camera(), canvas.viewport(), style).empty());
    drag(canvas, {400, 300}, {400, 0}, Qt::RightButton); // and further up changes nothing
    CHECK(canvas.orbitCamera().pitchDeg == Approx(stopped.pitchDeg));
    drag(canvas, {400, 300}, {400, 400}, Qt::RightButton); // down again turns it up, as before
    CHECK(canvas.orbitCamera().pitchDeg == Approx(stopped.pitchDeg + 100 * OrbitCamera::kDegreesPerPixel));
}

TEST_CASE("right drag and Alt + left drag orbit, middle drag pans, the wheel zooms")
{
    ShownCanvas shown(test::makeBoxFigure());
    shown.view(ViewPreset::Front);
    SketchCanvas &canvas = shown.canvas;
    const OrbitCamera start = canvas.orbitCamera();

    drag(canvas, {400, 300}, {500, 300}, Qt::RightButton);
    REQUIRE(canvas.orbitCamera().yawDeg == Approx(start.yawDeg - 100 * OrbitCamera::kDegreesPerPixel));
    drag(canvas, {500, 300}, {400, 340}, Qt::LeftButton, Qt::AltModifier);
    REQUIRE(canvas.orbitCamera().yawDeg == Approx(start.yawDeg));
    REQUIRE(canvas.orbitCamera().pitchDeg == Approx(start.pitchDeg + 40 * OrbitCamera::kDegreesPerPixel));
    REQUIRE(canvas.strokePoints().empty());

    const Vec3 target = canvas.orbitCamera().target;
    drag(canvas, {400, 300}, {430, 280}, Qt::MiddleButton);
    const Vec2 moved = projectToPixels(canvas.camera(), canvas.viewport(), target);
    REQUIRE(moved.x() == Approx(430).margin(1e-6));
    REQUIRE(moved.y() == Approx(280).margin(1e-6));

    const double distance = canvas.orbitCamera().distance;
    const QPointF cursor(250, 200);
    QWheelEvent wheel(cursor, canvas.mapToGlobal(cursor), {}, QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&canvas, &wheel);
    REQUIRE(canvas.orbitCamera().distance == Approx(distance / (1.15 * 1.15)));
}

TEST_CASE("a left drag draws the stroke over the scene without moving the camera")
{
    ShownCanvas shown(test::makeBoxFigure());
    shown.view(ViewPreset::Front);
    const OrbitCamera before = shown.canvas.orbitCamera();
    // While the button is down the stroke is drawn as it grows; on release the fitted curve
    // replaces it (canvas_render_tests check that overlay).
    const QPointF from(100, 500), to(700, 100);
    send(shown.canvas, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 10; ++i)
        send(shown.canvas, QEvent::MouseMove, from + (to - from) * (i / 10.0), Qt::NoButton, Qt::LeftButton);
    REQUIRE(shown.canvas.strokePoints().size() == 11);
    REQUIRE(shown.canvas.orbitCamera().eye() == before.eye());
    const QImage image = shown.grab();
    send(shown.canvas, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    REQUIRE(shown.canvas.strokePoints().empty());
    REQUIRE(shown.canvas.orbitCamera().eye() == before.eye());
    const QRgb onStroke = image.pixel(250, 400); // a quarter of the way along the line
    INFO("stroke pixel " << qRed(onStroke) << "," << qGreen(onStroke) << "," << qBlue(onStroke));
    REQUIRE(qBlue(onStroke) > qRed(onStroke) + 30);
    REQUIRE(qGray(onStroke) < 80);
}

TEST_CASE("a view preset glides to its camera and frames the character")
{
    ShownCanvas shown(test::makeBoxFigure());
    shown.view(ViewPreset::Front);
    QElapsedTimer clock;
    clock.start();
    shown.canvas.setViewPreset(ViewPreset::Side);
    int intermediate = 0;
    while (shown.canvas.orbitCamera().yawDeg != 90.0 && clock.elapsed() < 30000) {
        wait(5);
        const double yaw = shown.canvas.orbitCamera().yawDeg;
        intermediate += yaw > 0.5 && yaw < 89.5;
    }
    INFO("landed after " << clock.elapsed() << " ms");
    REQUIRE(shown.canvas.orbitCamera().yawDeg == 90.0);
    REQUIRE(intermediate > 0); // it glided through views in between rather than jumped
    requireSilhouetteMatchesProjection(shown, 3.0);
    const test::Silhouette s = test::woodSilhouette(shown.grab());
    REQUIRE(s.bounds.height() > 600 * 0.6); // framed: the figure fills most of the height
}

TEST_CASE("frame time of the canvas at 1600x1000", "[.bench]")
{
    ShownCanvas shown(test::makeBoxFigure(), 1600, 1000);
    paintNow(shown.canvas);
    const FrameBenchResult r = benchFrames(shown.canvas, 60);
    std::cout << "box figure, 1600x1000: median paint " << r.medianPaintMs << " ms, frame " << r.medianFrameMs
              << " ms\n";
    REQUIRE(r.medianPaintMs > 0);
}

TEST_CASE("the built-in mannequin is drawn where core projects it, from every preset")
{
    ShownCanvas shown(makeMannequin());
    REQUIRE(shown.document.project().character == kMannequinSpec);
    for (const ViewPreset preset :
         {ViewPreset::Front, ViewPreset::Side, ViewPreset::Back, ViewPreset::ThreeQuarter}) {
        INFO("preset " << int(preset));
        shown.view(preset);
        requireSilhouetteMatchesProjection(shown, 4.0);
    }
}

namespace {

/** Sends a left drag through pixel points, as a hand drawing a stroke would. */
void drawThrough(QWidget &w, const std::vector<Vec2> &points, Qt::KeyboardModifiers mods = {})
{
    auto at = [](const Vec2 &p) { return QPointF(p.x(), p.y()); };
    send(w, QEvent::MouseButtonPress, at(points.front()), Qt::LeftButton, Qt::LeftButton, mods);
    for (size_t i = 1; i < points.size(); ++i)
        send(w, QEvent::MouseMove, at(points[i]), Qt::NoButton, Qt::LeftButton, mods);
    send(w, QEvent::MouseButtonRelease, at(points.back()), Qt::LeftButton, Qt::NoButton, mods);
}

/** Pixels along the canvas's projection of the mannequin's head-left_foot line, bent sideways. */
std::vector<Vec2> bentLinePixels(const ShownCanvas &shown, double bend)
{
    const Character &c = *shown.document.character();
    const BodyLine *line = c.findBodyLine("head-left_foot");
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    std::vector<Vec2> pixels;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 5; ++k)
            pixels.push_back(projectToPixels(shown.canvas.camera(), shown.canvas.viewport(),
                                             world[line->joints[i]] +
                                                 (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 5.0)));
    return pixels;
}

double maxJointMove(const Character &c, const Pose &a, const Pose &b)
{
    const auto pa = worldPositions(c.skeleton, a), pb = worldPositions(c.skeleton, b);
    double d = 0;
    for (size_t i = 0; i < pa.size(); ++i)
        d = std::max(d, (pa[i] - pb[i]).norm());
    return d;
}

} // namespace

TEST_CASE("a stroke drawn on the canvas poses the character as one undo step")
{
    ShownCanvas shown(makeMannequin());
    shown.view(ViewPreset::Front);
    const Character &c = *shown.document.character();
    const Pose rest = Pose::rest(c.skeleton);
    drawThrough(shown.canvas, bentLinePixels(shown, 0.12));

    const Project &project = shown.document.project();
    REQUIRE(project.keyframes.size() == 1);
    REQUIRE(project.keyframes[0].strokes.size() == 1);
    REQUIRE(project.keyframes[0].strokes[0].result);
    CHECK(shown.document.undoStack()->count() == 1);
    const Pose posed = shown.document.pose();
    CHECK(maxJointMove(c, posed, rest) > 0.05); // metres: the body really bent

    shown.document.undoStack()->undo();
    CHECK(shown.document.project().keyframes.empty());
    CHECK(maxJointMove(c, shown.document.pose(), rest) < 1e-9);
    shown.document.undoStack()->redo();
    CHECK(shown.document.project().keyframes.size() == 1);
    CHECK(maxJointMove(c, shown.document.pose(), posed) < 1e-9);
}

TEST_CASE("a stroke the solver refuses is reported and adds no undo step")
{
    ShownCanvas shown(makeMannequin());
    shown.view(ViewPreset::Front);
    QString refused;
    QObject::connect(&shown.canvas, &SketchCanvas::strokeRefused, [&](const QString &m) { refused = m; });
    drawThrough(shown.canvas, {Vec2(400, 300), Vec2(400.5, 300.2)});
    CHECK_FALSE(refused.isEmpty());
    CHECK(shown.document.undoStack()->count() == 0);
    CHECK(shown.document.project().keyframes.empty());
}
