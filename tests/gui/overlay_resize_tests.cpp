// The stroke overlay follows the canvas's size (issue 17: opening View > Undo History narrowed
// the canvas and the drawn and faded strokes vanished until it closed). Read from the screen,
// after the canvas presented its frames, not from grabFramebuffer(), which draws a fresh frame
// with a fresh overlay and so could not see a stale one. Tagged [screen]: it runs alone, since
// another test's window shown over this one would be what the screen shows.
#include "canvas_testutil.h"

#include "actions.h"
#include "files/autosave.h"
#include "mainwindow.h"

#include "anim/keyframeops.h"
#include "character/character.h"
#include "view/canvasoverlay.h"
#include "view/orbitcamera.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QStandardPaths>

using namespace linea;
using namespace linea::test;

namespace {

/** Waits until the canvas has painted nothing new for 300 ms (at most 5 s): its last frame is on screen. */
void waitForLastFrame(const SketchCanvas &canvas)
{
    QElapsedTimer total, quiet;
    total.start();
    quiet.start();
    long frames = canvas.paintedFrames();
    while (total.elapsed() < 5000 && quiet.elapsed() < 300) {
        waitMs(20);
        if (canvas.paintedFrames() != frames) {
            frames = canvas.paintedFrames();
            quiet.restart();
        }
    }
}

/** The canvas as the X server shows it: what the user sees, the last presented frame. */
QImage onScreen(const QWidget &canvas)
{
    const QPoint at = canvas.mapToGlobal(QPoint(0, 0));
    return canvas.screen()
        ->grabWindow(0, at.x(), at.y(), canvas.width(), canvas.height())
        .toImage()
        .convertToFormat(QImage::Format_RGB32);
}

bool isCurveRed(QRgb p) // overlaycolors::kCurve, the fitted curve of the drawn stroke
{
    return qRed(p) > 150 && qGreen(p) < 110 && qBlue(p) < 90 && qRed(p) - qGreen(p) > 90;
}

bool anyNear(const QImage &image, const Vec2 &at, int radius, const std::function<bool(QRgb)> &pred)
{
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int x = static_cast<int>(std::lround(at.x())) + dx,
                      y = static_cast<int>(std::lround(at.y())) + dy;
            if (x >= 0 && y >= 0 && x < image.width() && y < image.height() && pred(image.pixel(x, y)))
                return true;
        }
    return false;
}

/** Fraction of the points with a pixel for which pred holds within radius. */
double fractionNear(const QImage &image, const std::vector<Vec2> &points, int radius,
                    const std::function<bool(QRgb)> &pred)
{
    int hits = 0;
    for (const Vec2 &p : points)
        hits += anyNear(image, p, radius, pred);
    return points.empty() ? 0.0 : double(hits) / points.size();
}

/**
 * Pixels drawn over the stroke's viewport, where the canvas shows them now: the camera keeps its
 * vertical field of view, so offsets from the centre scale with the height (worked out here, not
 * with the overlay's own pixelMapping, which is under test).
 */
std::vector<Vec2> nowOnCanvas(const Stroke &stroke, const std::vector<Vec2> &pixels,
                              const SketchCanvas &canvas)
{
    REQUIRE(sameCamera(stroke.camera, canvas.camera())); // resizing neither turns nor moves the view
    const Viewport from = stroke.viewport, to = canvas.viewport();
    std::vector<Vec2> out;
    for (const Vec2 &p : pixels)
        out.push_back(Vec2(to.width / 2, to.height / 2) +
                      (to.height / from.height) * (p - Vec2(from.width / 2, from.height / 2)));
    return out;
}

/** Points where a and b differ by more than a faint line's contrast. */
double fractionChanged(const QImage &a, const QImage &b, const std::vector<Vec2> &points)
{
    int changed = 0;
    for (const Vec2 &p : points) {
        const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
        if (x < 0 || y < 0 || x >= a.width() || y >= a.height())
            continue;
        const QRgb pa = a.pixel(x, y), pb = b.pixel(x, y);
        changed += std::abs(qRed(pa) - qRed(pb)) + std::abs(qGreen(pa) - qGreen(pb)) +
                       std::abs(qBlue(pa) - qBlue(pb)) >
                   30;
    }
    return points.empty() ? 0.0 : double(changed) / points.size();
}

QAction *undoHistoryToggle(const MainWindow &window)
{
    auto *dock = window.findChild<QDockWidget *>(QStringLiteral("undoHistoryDock"));
    REQUIRE(dock);
    for (QAction *menu : window.menuBar()->actions())
        if (menu->menu() && QString(menu->text()).remove('&') == QStringLiteral("View"))
            CHECK(menu->menu()->actions().contains(dock->toggleViewAction()));
    return dock->toggleViewAction();
}

} // namespace

TEST_CASE("the drawn and faded strokes stay drawn, in place, when View > Undo History narrows the canvas",
          "[canvas][screen]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.resize(1200, 800);
    window.show();
    SketchCanvas &canvas = *window.canvas();
    REQUIRE(waitForExposed(canvas));
    OrbitCamera front;
    front.setPreset(ViewPreset::Front);
    front.frame(characterBounds(*document.character(), document.pose()), canvas.viewport());
    canvas.setOrbitCamera(front);
    waitForLastFrame(canvas);

    drawThrough(canvas, bentLine(document, canvas, "head-left_foot", Vec3::UnitZ(), 0.15));
    window.actions()->showStrokeHistory()->setChecked(true);
    waitForLastFrame(canvas); // the converging animation, then the still frame
    const Keyframe *key = keyframeAt(document.project(), document.currentFrame());
    REQUIRE(key);
    REQUIRE(key->strokes.size() == 1);
    const Stroke &stroke = key->strokes.back();
    REQUIRE(stroke.result);
    const std::vector<Vec2> curve = fittedCurvePixels(stroke);

    // The test sees the curve where it belongs at the first size, so what follows can fail.
    INFO("canvas " << canvas.width() << " x " << canvas.height());
    CHECK(fractionNear(onScreen(canvas), nowOnCanvas(stroke, curve, canvas), 3, isCurveRed) > 0.9);

    const int wide = canvas.width();
    undoHistoryToggle(window)->trigger();
    waitForLastFrame(canvas);
    INFO("narrowed to " << canvas.width() << " x " << canvas.height());
    REQUIRE(canvas.width() < wide - 100);
    const QImage narrow = onScreen(canvas);
    CHECK(fractionNear(narrow, nowOnCanvas(stroke, curve, canvas), 3, isCurveRed) > 0.9);
    // The yellow body line is projected from the pose at the new size, disc by disc.
    const auto world = worldPositions(document.character()->skeleton, document.pose());
    std::vector<Vec2> joints;
    for (const int j : document.character()->findBodyLine(stroke.result->bodyLine)->joints)
        joints.push_back(projectToPixels(canvas.camera(), canvas.viewport(), world[j]));
    CHECK(fractionNear(narrow, joints, 4, isHighlightYellow) > 0.9);

    // The faded stroke (the history), alone: it darkens the pixels the stroke went through.
    window.actions()->showLineOfAction()->setChecked(false);
    waitForLastFrame(canvas);
    const QImage history = onScreen(canvas);
    window.actions()->showStrokeHistory()->setChecked(false);
    waitForLastFrame(canvas);
    const QImage bare = onScreen(canvas);
    CHECK(fractionChanged(history, bare, nowOnCanvas(stroke, stroke.points, canvas)) > 0.8);

    window.autosave()->finish();
}
