// What the canvas shows: the solved body line in yellow, the hovered one, onion-skin ghosts, the
// reference image (and its undoable command), and the frame time at 1600x1000.
#include "canvas_testutil.h"

#include "commands/setreferenceimagecommand.h"
#include "files/projectfile.h"
#include "imageanalysis.h"
#include "sketchtool.h"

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
    f.canvas.repaint();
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
    f.canvas.repaint(); // the first frame after a character change frames the view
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
