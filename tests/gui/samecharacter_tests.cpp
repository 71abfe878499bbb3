// File > Import Character with the BVH Linea exported of the project's own character (issue 16,
// item 4): the pose stays on its stroke, the view moves with the rig's units so the stroke's
// fitted curve is still drawn over it, and undo brings the mannequin back in the same view.
#include "canvas_testutil.h"

#include "dialogs/importcharacterdialog.h"
#include "files/autosave.h"
#include "mainwindow.h"

#include "anim/sameskeleton.h"
#include "export/exportanimation.h"
#include "view/orbitcamera.h"
#include "view/shotcamera.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

using namespace linea;
using namespace linea::test;

namespace {

/** The fitted curve's red (overlaycolors::kCurve), drawn only in the view the stroke was drawn in. */
bool isCurveRed(QRgb p)
{
    return qRed(p) > 170 && qGreen(p) < 90 && qBlue(p) < 80;
}

/** A stroke along the head-to-left-foot line, bent, drawn in the canvas's view. */
Stroke bentStroke(const SketchCanvas &canvas, const Document &document)
{
    const Character &c = *document.character();
    const BodyLine *line = c.findBodyLine("head-left_foot");
    REQUIRE(line != nullptr);
    Pose pose = document.pose();
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(0.12, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke stroke;
    stroke.camera = canvas.camera();
    stroke.viewport = canvas.viewport();
    for (int j : line->joints)
        stroke.points.push_back(projectToPixels(stroke.camera, stroke.viewport, world[j]));
    return stroke;
}

/** The document's joints on screen. */
std::vector<Vec2> jointPixels(const SketchCanvas &canvas, const Document &document)
{
    std::vector<Vec2> pixels;
    for (const Vec3 &p : worldPositions(document.character()->skeleton, document.pose()))
        pixels.push_back(projectToPixels(canvas.camera(), canvas.viewport(), p));
    return pixels;
}

/** The largest distance between a joint of `a` and the same joint in `b` (`bJoint`: b's joint -> a's). */
double largestMove(const std::vector<Vec2> &a, const std::vector<Vec2> &b, const std::vector<int> &bJoint)
{
    REQUIRE(a.size() == b.size());
    double worst = 0;
    for (size_t i = 0; i < b.size(); ++i)
        worst = std::max(worst, (a[bJoint[i]] - b[i]).norm());
    return worst;
}

void settle(SketchCanvas &canvas)
{
    for (int i = 0; i < 100 && canvas.cameraController().isGliding(); ++i)
        waitMs(10);
    waitMs(400); // the stroke's converging animation and the still-frame smoothing
    paintNow(canvas);
}

} // namespace

TEST_CASE("importing the BVH Linea exported of the character keeps the pose on its stroke and the curve on "
          "screen, undo too",
          "[canvas]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.resize(1100, 750);
    window.show();
    SketchCanvas &canvas = *window.canvas();
    REQUIRE(waitForExposed(canvas));
    paintNow(canvas);
    OrbitCamera front;
    front.setPreset(ViewPreset::Front);
    front.frame(characterBounds(*document.character(), document.pose()), canvas.viewport());
    canvas.setOrbitCamera(front);
    REQUIRE(document.addStroke(bentStroke(canvas, document)).isEmpty());
    settle(canvas);
    const Camera viewBefore = canvas.camera();
    REQUIRE(document.setShotCamera(shotFromView(viewBefore, canvas.viewport())).isEmpty());
    const std::vector<Vec2> jointsBefore = jointPixels(canvas, document);
    const int redBefore = countPixels(canvas.grabFramebuffer(), isCurveRed);
    REQUIRE(redBefore > 150);

    // The project exported as Maya wants it (centimetres), then imported as its character.
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    ExportSettings settings;
    settings.path = dir.filePath(QStringLiteral("mannequin.bvh")).toStdString();
    settings.lastFrame = document.project().length - 1;
    REQUIRE(exportAnimation(document.project(), *document.character(), settings).ok());
    bool accepted = false;
    QTimer accept;
    QObject::connect(&accept, &QTimer::timeout, [&] {
        if (auto *dialog = qobject_cast<ImportCharacterDialog *>(QApplication::activeModalWidget())) {
            accepted = true;
            dialog->accept();
        }
    });
    accept.start(50);
    window.importCharacterFile(QString::fromStdString(settings.path.string()));
    accept.stop();
    REQUIRE(accepted);
    REQUIRE(document.character()->spec == settings.path.string());
    settle(canvas);

    const Stroke &stroke = document.project().keyframes.at(0).strokes.back();
    CHECK(stroke.camera.eye == 100 * viewBefore.eye);  // the same view in centimetres
    CHECK(sameCamera(canvas.camera(), stroke.camera)); // before: the view was framed anew
    REQUIRE(document.project().shotCamera); // carried over with the character, in centimetres too
    CHECK(document.project().shotCamera->camera.eye == 100 * viewBefore.eye); // before: left in metres
    CHECK(isShotView(*document.project().shotCamera, canvas.camera()));
    const auto match = matchSameSkeleton(makeMannequin().skeleton, document.character()->skeleton);
    REQUIRE(match); // the file lists the joints in another order
    const double moved = largestMove(jointsBefore, jointPixels(canvas, document), match->fromJoint);
    INFO("a joint moved " << moved << " px on screen");
    CHECK(moved < 0.01); // before: the pose was solved again, the head ~100 px off
    const int redAfter = countPixels(canvas.grabFramebuffer(), isCurveRed);
    INFO("curve pixels before " << redBefore << ", after " << redAfter);
    CHECK(redAfter > redBefore * 8 / 10);

    document.undoStack()->undo();
    settle(canvas);
    CHECK(document.character()->spec == kMannequinSpec);
    CHECK(sameCamera(canvas.camera(), viewBefore));
    CHECK(document.project().shotCamera->camera.eye == viewBefore.eye); // the same undo step
    const auto same = matchSameSkeleton(makeMannequin().skeleton, document.character()->skeleton);
    REQUIRE(same);
    CHECK(largestMove(jointsBefore, jointPixels(canvas, document), same->fromJoint) < 1e-6);
    CHECK(countPixels(canvas.grabFramebuffer(), isCurveRed) > redBefore * 8 / 10);
    window.autosave()->finish();
}
