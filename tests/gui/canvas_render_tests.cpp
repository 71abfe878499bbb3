// What the canvas shows: the solved body line in yellow, the hovered one, onion-skin ghosts, the
// reference image (and its undoable command), FXAA on still frames, and the frame time at 1600x1000.
#include "canvas_testutil.h"

#include "commands/setreferenceimagecommand.h"
#include "files/projectfile.h"
#include "imageanalysis.h"
#include "canvas/sketchtool.h"

#include <QDir>
#include <QTemporaryDir>
#include <QUndoStack>

#include <cmath>
#include <iostream>

using namespace linea;
using namespace linea::test;

namespace {

bool isHoverCyan(QRgb p)
{
    return qBlue(p) > 200 && qGreen(p) > 160 && qRed(p) < 90;
}

bool isPureRed(QRgb p)
{
    return qRed(p) > 200 && qGreen(p) < 60 && qBlue(p) < 60;
}

int differingPixels(const QImage &a, const QImage &b, int threshold = 24)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            n += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q)) >
                 threshold;
        }
    return n;
}

} // namespace

TEST_CASE("the solved body line is highlighted in yellow over the character, and can be hidden", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    const QImage before = f.grab();
    REQUIRE(test::woodSilhouette(before).count > 8000); // not blank
    const int yellowBefore = countPixels(before, isHighlightYellow);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.12));
    waitMs(400); // the converging animation ends
    const QImage after = f.grab();
    const int yellow = countPixels(after, isHighlightYellow);
    INFO("yellow pixels before " << yellowBefore << ", after " << yellow);
    CHECK(yellowBefore < 50);
    CHECK(yellow > 1500);
    CHECK(test::woodSilhouette(after).count > 8000);

    f.canvas.setShowLineOfAction(false);
    CHECK(countPixels(f.grab(), isHighlightYellow) < 50);
}

TEST_CASE("the body line hovered in the panel is highlighted on the character", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    SketchTool tool;
    f.canvas.setSketchTool(&tool);
    f.view(ViewPreset::Front);
    CHECK(countPixels(f.grab(), isHoverCyan) < 50);
    tool.setHoveredBodyLine(QStringLiteral("left_hand-right_hand"));
    const int cyan = countPixels(f.grab(), isHoverCyan);
    INFO("cyan pixels " << cyan);
    CHECK(cyan > 1500);
    tool.setHoveredBodyLine({});
    CHECK(countPixels(f.grab(), isHoverCyan) < 50);
}

TEST_CASE("onion skin draws ghosts of the neighbouring keyframes when enabled", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.22));
    f.document.setCurrentFrame(12);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), -0.45));
    REQUIRE(f.document.project().keyframes.size() == 2);
    waitMs(400);
    f.canvas.setOnionSkinEnabled(false);
    const QImage plain = f.grab();
    f.canvas.setOnionSkinFrames(1, 1);
    f.canvas.setOnionSkinOpacity(0.5);
    f.canvas.setOnionSkinEnabled(true);
    const QImage ghosts = f.grab();
    const int changed = differingPixels(plain, ghosts);
    INFO("pixels changed by the ghost " << changed);
    CHECK(changed > 2000);
    // The ghost of an earlier key is tinted blue: where it is, blue rises over red.
    int bluer = 0;
    for (int y = 0; y < plain.height(); ++y)
        for (int x = 0; x < plain.width(); ++x)
            bluer += qBlue(ghosts.pixel(x, y)) - qRed(ghosts.pixel(x, y)) >
                     qBlue(plain.pixel(x, y)) - qRed(plain.pixel(x, y)) + 20;
    CHECK(bluer > 1000);
    f.canvas.setOnionSkinEnabled(false);
    // The ghosts go; what may remain is antialiasing along the silhouette (FXAA runs on still
    // frames only), a few percent of what the ghosts changed.
    CHECK(differingPixels(plain, f.grab()) < changed / 10);
}

TEST_CASE("a reference image is shown behind the character and its command undoes", "[canvas]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    QImage red(64, 48, QImage::Format_RGB32);
    red.fill(QColor(255, 0, 0));
    const QString path = dir.filePath(QStringLiteral("red.png"));
    REQUIRE(red.save(path));

    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    CHECK(countPixels(f.grab(), isPureRed) == 0);
    ReferenceImage image{path.toStdString(), 1.0, std::nullopt};
    CHECK(f.document.pushEdit(new SetReferenceImageCommand(&f.document, image)).isEmpty());
    REQUIRE(f.document.project().referenceImages.size() == 1);
    const QImage shown = f.grab();
    const int redPixels = countPixels(shown, isPureRed);
    INFO("red pixels " << redPixels);
    CHECK(redPixels > 100000);                          // the image fills the view's middle
    CHECK(test::woodSilhouette(shown).count > 8000);    // and the character stays in front

    // Scoped to another frame, it is not shown on this one.
    CHECK(f.document.pushEdit(new SetReferenceImageCommand(&f.document, {path.toStdString(), 0.5, 5})).isEmpty());
    CHECK(f.document.project().referenceImages.size() == 2);
    f.document.undoStack()->undo();
    f.document.undoStack()->undo();
    CHECK(f.document.project().referenceImages.empty());
    CHECK(countPixels(f.grab(), isPureRed) == 0);
    f.document.undoStack()->redo();
    CHECK(f.document.project().referenceImages == std::vector<ReferenceImage>{image});
    CHECK(f.document.pushEdit(new SetReferenceImageCommand(&f.document, {path.toStdString(), 2.0, {}})) != "");
}

TEST_CASE("frame time of the mannequin at 1600x1000", "[.bench][canvas_bench]")
{
    CanvasFixture f(makeMannequin(), 1600, 1000);
    paintNow(f.canvas);
    const FrameBenchResult r = benchFrames(f.canvas, 60);
    std::cout << "mannequin, 1600x1000, " << r.antialiasing << ": median paint " << r.medianPaintMs
              << " ms (character " << r.sceneMs << ", backdrop " << r.backdropMs << ", aa " << r.antialiasMs
              << ", overlay " << r.overlayMs << "), frame " << r.medianFrameMs << " ms\n";
    REQUIRE(r.medianPaintMs > 0);
}

TEST_CASE("a project opens framed so its whole sequence stays in view, the jump's apex included")
{
    auto loaded = readProjectFile(QStringLiteral(LINEA_SOURCE_DIR "/resources/examples/jump.linea"));
    REQUIRE(loaded);
    CanvasFixture f(makeMannequin(), 1100, 700);
    f.document.resetProject(std::move(loaded->project), std::move(loaded->character), {});
    paintNow(f.canvas); // the first frame after a character change frames the view
    const Viewport vp = f.canvas.viewport();
    const Character &character = *f.document.character();
    int outside = 0;
    for (int frame = 0; frame < f.document.project().length; ++frame)
        for (const Vec3 &p : worldPositions(character.skeleton, f.document.poseAt(frame))) {
            const Vec2 q = projectToPixels(f.canvas.camera(), vp, p);
            const bool out = q.x() < 0 || q.y() < 0 || q.x() > vp.width || q.y() > vp.height;
            if (out)
                UNSCOPED_INFO("frame " << frame << " joint at (" << q.x() << ", " << q.y() << ") of " << vp.width
                                       << "x" << vp.height);
            outside += out;
        }
    CHECK(outside == 0);
}

TEST_CASE("F frames the pose, and pressed again the whole sequence, the jump's apex included")
{
    auto loaded = readProjectFile(QStringLiteral(LINEA_SOURCE_DIR "/resources/examples/jump.linea"));
    REQUIRE(loaded);
    CanvasFixture f(makeMannequin(), 1100, 700);
    f.document.resetProject(std::move(loaded->project), std::move(loaded->character), {});
    paintNow(f.canvas);
    const Viewport vp = f.canvas.viewport();
    const Character &character = *f.document.character();
    const auto jointsOutside = [&](const OrbitCamera &orbit) {
        int outside = 0;
        for (int frame = 0; frame < f.document.project().length; ++frame)
            for (const Vec3 &p : worldPositions(character.skeleton, f.document.poseAt(frame))) {
                const Vec2 q = projectToPixels(orbit.camera(), vp, p);
                outside += q.x() < 0 || q.y() < 0 || q.x() > vp.width || q.y() > vp.height;
            }
        return outside;
    };
    f.document.setCurrentFrame(0); // the crouch before the jump
    CameraController &camera = f.canvas.cameraController();
    camera.frameCharacter();
    const OrbitCamera pose = camera.destination();
    INFO("pose framing: distance " << pose.distance);
    REQUIRE(jointsOutside(pose) > 0); // the crouch fills the view and the apex leaves it
    camera.frameCharacter();
    const OrbitCamera sequence = camera.destination();
    INFO("sequence framing: distance " << sequence.distance);
    CHECK(jointsOutside(sequence) == 0);
    CHECK(sequence.distance > pose.distance);
    // Once the view has moved, F frames the pose again.
    camera.turn(40, 0);
    camera.frameCharacter();
    CHECK(jointsOutside(camera.destination()) > 0);
}

TEST_CASE("a still frame is antialiased along the whole silhouette and nowhere far from it")
{
    CanvasFixture f(makeMannequin(), 1000, 700);
    if (f.canvas.antialiasing() != AaMode::Fxaa) {
        WARN("not software GL: the canvas multisamples instead of running FXAA");
        return;
    }
    f.view(ViewPreset::Front);
    const QImage moving = f.grab(); // the camera just moved: drawn without FXAA
    waitMs(400);                    // still for longer than the canvas waits before smoothing
    const QImage still = f.grab();
    REQUIRE(moving.size() == still.size());
    const Silhouette s = woodSilhouette(moving);
    REQUIRE(s.count > 5000);
    const auto differs = [&](int x, int y) {
        const QRgb a = moving.pixel(x, y), b = still.pixel(x, y);
        return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) >= 6;
    };
    // The silhouette's edge pixels, by ninths of its box: FXAA must reach every part of the
    // figure (hands and feet included), not only its middle.
    int edge[3][3] = {}, smoothed[3][3] = {}, farChanges = 0;
    const QRect near = s.bounds.adjusted(-24, -24, 24, 24);
    for (int y = 1; y < moving.height() - 1; ++y)
        for (int x = 1; x < moving.width() - 1; ++x) {
            if (!near.contains(x, y)) {
                farChanges += differs(x, y);
                continue;
            }
            const bool wood = isWood(moving.pixel(x, y));
            const bool boundary = wood && (!isWood(moving.pixel(x - 1, y)) || !isWood(moving.pixel(x + 1, y)) ||
                                           !isWood(moving.pixel(x, y - 1)) || !isWood(moving.pixel(x, y + 1)));
            if (!boundary)
                continue;
            const int cx = std::min(2, 3 * (x - s.bounds.left()) / std::max(1, s.bounds.width()));
            const int cy = std::min(2, 3 * (y - s.bounds.top()) / std::max(1, s.bounds.height()));
            ++edge[cy][cx];
            smoothed[cy][cx] += differs(x, y) || differs(x - 1, y) || differs(x + 1, y) || differs(x, y - 1) ||
                                differs(x, y + 1);
        }
    CHECK(farChanges == 0);
    for (int cy = 0; cy < 3; ++cy)
        for (int cx = 0; cx < 3; ++cx) {
            INFO("ninth (" << cx << ", " << cy << "): " << smoothed[cy][cx] << " of " << edge[cy][cx]
                           << " edge pixels smoothed");
            if (edge[cy][cx] >= 20) // 30-85 % seen; flat-lit edges have too little contrast to change
                CHECK(smoothed[cy][cx] * 5 >= edge[cy][cx]);
        }
}
