// The body-line panel and the import dialog, under Xvfb: what they list and what they change.
#include <catch2/catch.hpp>

#include "commands/changecharactercommand.h"
#include "dialogs/importcharacterdialog.h"
#include "document.h"
#include "view/orbitcamera.h"
#include "panels/bodylinepanel.h"
#include "view/scenegeometry.h"
#include "canvas/sketchcanvas.h"
#include "canvas/sketchtool.h"

#include "math/camera.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace linea;

namespace {

const QString kCmu = QStringLiteral(LINEA_ASSIMP_MODELS "/BVH/01_01.bvh");
const QString kTwoChains = QStringLiteral(LINEA_ASSIMP_MODELS "/FBX/animation_with_skeleton.fbx");

struct ShownPanel {
    Document document;
    SketchTool tool;
    BodyLinePanel panel{&document, &tool};

    ShownPanel()
    {
        document.setCharacter(makeMannequin());
        panel.resize(260, 400);
        panel.show();
        REQUIRE(QTest::qWaitForWindowExposed(&panel));
    }
    QPoint rowCentre(const QString &id) const
    {
        QListWidgetItem *item = panel.itemFor(id);
        REQUIRE(item != nullptr);
        return panel.list()->visualItemRect(item).center();
    }
};

QStringList rowTexts(const BodyLinePanel &panel)
{
    QStringList texts;
    for (int row = 0; row < panel.list()->count(); ++row)
        texts << panel.list()->item(row)->text();
    return texts;
}

void importThroughDialog(Document &document, const QString &path)
{
    ImportCharacterDialog dialog(path);
    INFO(dialog.errorText().toStdString());
    REQUIRE(dialog.errorText().isEmpty());
    dialog.accept();
    REQUIRE(dialog.result() == QDialog::Accepted);
    QString error;
    auto command = ChangeCharacterCommand::create(&document, dialog.takeCharacter(), dialog.humanoidOverride(), &error);
    REQUIRE(command);
    document.undoStack()->push(command.release());
}

/** Draws a left drag on the canvas through the projection of a mannequin body line, bent. */
void drawAlong(SketchCanvas &canvas, const Character &c, const std::string &lineId, double bend)
{
    const BodyLine *line = c.findBodyLine(lineId);
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    std::vector<QPointF> points;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 5; ++k) {
            const Vec3 p = world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 5.0);
            const Vec2 px = projectToPixels(canvas.camera(), canvas.viewport(), p);
            points.emplace_back(px.x(), px.y());
        }
    auto send = [&](QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons) {
        QMouseEvent event(type, at, canvas.mapToGlobal(at), button, buttons, Qt::NoModifier);
        QCoreApplication::sendEvent(&canvas, &event);
    };
    send(QEvent::MouseButtonPress, points.front(), Qt::LeftButton, Qt::LeftButton);
    for (size_t i = 1; i < points.size(); ++i)
        send(QEvent::MouseMove, points[i], Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, points.back(), Qt::LeftButton, Qt::NoButton);
}

/** The body line the solver gave the last stroke of the keyframe at `frame`. */
std::string lastResultLine(const Document &document, int frame)
{
    for (const Keyframe &key : document.project().keyframes)
        if (key.frame == frame && !key.strokes.empty() && key.strokes.back().result)
            return key.strokes.back().result->bodyLine;
    return {};
}

/** The panel and a shown canvas drawing with its tool, the mannequin seen from the front. */
struct PanelAndCanvas : ShownPanel {
    SketchCanvas canvas{&document};

    PanelAndCanvas()
    {
        canvas.setSketchTool(&tool);
        canvas.resize(800, 600);
        canvas.show();
        REQUIRE(QTest::qWaitForWindowExposed(&canvas));
        OrbitCamera orbit;
        orbit.setPreset(ViewPreset::Front);
        orbit.frame(characterBounds(*document.character(), document.pose()), canvas.viewport());
        canvas.setOrbitCamera(orbit);
    }
};

/** The body line the last stroke at `frame` asked for ("auto" or an id), as the tool gave it. */
std::string lastRequestedLine(const Document &document, int frame)
{
    for (const Keyframe &key : document.project().keyframes)
        if (key.frame == frame && !key.strokes.empty())
            return key.strokes.back().bodyLine;
    return {};
}

} // namespace

TEST_CASE("the body-line panel lists Auto, the mannequin's ten lines and its six limb lines by name", "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    SketchTool tool;
    BodyLinePanel panel(&document, &tool);
    const QStringList texts = rowTexts(panel);
    REQUIRE(texts.size() == 17);
    CHECK(texts[0] == QStringLiteral("Auto"));
    CHECK(texts.contains(QStringLiteral("Head – Left foot")));
    CHECK(texts.contains(QStringLiteral("Left hand – Right hand")));
    CHECK(texts.contains(QStringLiteral("Left foot – Right foot")));
    CHECK(texts.mid(11) == QStringList{"Left arm", "Right arm", "Left leg", "Right leg", "Neck", "Spine"});
    for (const BodyLine &line : document.character()->bodyLines)
        CHECK(panel.itemFor(QString::fromStdString(line.id)) != nullptr);
    for (const BodyLine &line : document.character()->limbLines)
        CHECK(panel.itemFor(QString::fromStdString(line.id)) != nullptr);
    CHECK(panel.list()->currentItem() == panel.itemFor(QStringLiteral("auto")));
}

TEST_CASE("the panel is rebuilt for an imported rig: CMU 01_01, then a two-chain FBX, then undo", "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    SketchTool tool;
    BodyLinePanel panel(&document, &tool);
    tool.setBodyLine(QStringLiteral("head-left_hand"));

    importThroughDialog(document, kCmu);
    REQUIRE(panel.list()->count() == 17); // Auto, ten lines, six limbs
    CHECK(rowTexts(panel).contains(QStringLiteral("Right hand – Right foot")));
    CHECK(tool.bodyLine() == QStringLiteral("head-left_hand")); // the CMU rig has that line too

    importThroughDialog(document, kTwoChains);
    const Character &twoChains = *document.character();
    REQUIRE_FALSE(twoChains.humanoid);
    REQUIRE(panel.list()->count() == int(twoChains.bodyLines.size() + twoChains.limbLines.size()) + 1);
    CHECK(rowTexts(panel).contains(QStringLiteral("Bone-Bone.006_end"))); // leaf lines by id
    CHECK(tool.bodyLine() == QStringLiteral("auto")); // the old choice is no line of this rig

    document.undoStack()->undo();
    CHECK(panel.list()->count() == 17);
}

TEST_CASE("clicking a row chooses the line for new strokes, and the tool's choice selects the row", "[panels]")
{
    ShownPanel shown;
    QTest::mouseClick(shown.panel.list()->viewport(), Qt::LeftButton, {}, shown.rowCentre("head-right_hand"));
    CHECK(shown.tool.bodyLine() == QStringLiteral("head-right_hand"));
    QTest::mouseClick(shown.panel.list()->viewport(), Qt::LeftButton, {}, shown.rowCentre("auto"));
    CHECK(shown.tool.bodyLine() == QStringLiteral("auto"));
    shown.tool.setBodyLine(QStringLiteral("left_foot-right_foot"));
    CHECK(shown.panel.list()->currentItem() == shown.panel.itemFor(QStringLiteral("left_foot-right_foot")));
}

TEST_CASE("hovering a row sets the tool's hovered line and leaving the list clears it", "[panels]")
{
    ShownPanel shown;
    QWidget *viewport = shown.panel.list()->viewport();
    // A move event straight to the viewport: QTest::mouseMove does not reach itemEntered here.
    const auto hover = [viewport](QPoint at) {
        QMouseEvent move(QEvent::MouseMove, QPointF(at), viewport->mapToGlobal(QPointF(at)), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QCoreApplication::sendEvent(viewport, &move);
    };
    hover(shown.rowCentre("head-left_hand"));
    CHECK(shown.tool.hoveredBodyLine() == QStringLiteral("head-left_hand"));
    hover(shown.rowCentre("right_hand-left_foot"));
    CHECK(shown.tool.hoveredBodyLine() == QStringLiteral("right_hand-left_foot"));
    hover(shown.rowCentre("auto"));
    CHECK(shown.tool.hoveredBodyLine().isEmpty()); // Auto is no line to highlight
    hover(shown.rowCentre("head-left_hand"));
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(viewport, &leave);
    CHECK(shown.tool.hoveredBodyLine().isEmpty());
}

TEST_CASE("the line the keyframe's last stroke used is shown in bold", "[panels]")
{
    ShownPanel shown;
    CHECK(shown.panel.markedBodyLine().isEmpty());
    Project project = shown.document.project();
    Keyframe key;
    key.frame = 0;
    Stroke stroke;
    stroke.result = StrokeResult{"head-right_foot", false, 0.0};
    key.strokes.push_back(stroke);
    project.keyframes.push_back(key);
    shown.document.projectForEdit() = project;
    shown.document.projectEdited();
    CHECK(shown.panel.markedBodyLine() == QStringLiteral("head-right_foot"));
    CHECK(shown.panel.itemFor(QStringLiteral("head-right_foot"))->font().bold());
    CHECK_FALSE(shown.panel.itemFor(QStringLiteral("head-left_foot"))->font().bold());
    shown.document.setCurrentFrame(5); // no keyframe there
    CHECK(shown.panel.markedBodyLine().isEmpty());
    CHECK_FALSE(shown.panel.itemFor(QStringLiteral("head-right_foot"))->font().bold());
}

TEST_CASE("the import dialog shows the extremities found in CMU 01_01", "[panels]")
{
    ImportCharacterDialog dialog(kCmu);
    CHECK(dialog.errorText().isEmpty());
    CHECK(dialog.jointCombo("root")->currentText() == QStringLiteral("Hips"));
    CHECK(dialog.jointCombo("head")->currentText() == QStringLiteral("Head"));
    CHECK(dialog.jointCombo("left_hand")->currentText() == QStringLiteral("LeftHand"));
    CHECK(dialog.jointCombo("right_hand")->currentText() == QStringLiteral("RightHand"));
    CHECK(dialog.jointCombo("left_foot")->currentText() == QStringLiteral("LeftFoot"));
    CHECK(dialog.jointCombo("right_foot")->currentText() == QStringLiteral("RightFoot"));
    CHECK(dialog.jointCombo("root")->count() == 38 + 1); // every joint, and "(none)"
    CHECK(dialog.humanoidOverride().empty());
    CHECK(dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
}

TEST_CASE("correcting an extremity in the import dialog becomes the project's humanoid override", "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    ImportCharacterDialog dialog(kCmu);
    QComboBox *leftHand = dialog.jointCombo("left_hand");
    leftHand->setCurrentText(QStringLiteral("LeftFingerBase"));
    const std::map<std::string, std::string> expected{{"left_hand", "LeftFingerBase"}};
    CHECK(dialog.humanoidOverride() == expected);
    CHECK(dialog.errorText().isEmpty());
    dialog.accept();
    REQUIRE(dialog.result() == QDialog::Accepted);
    QString error;
    auto command = ChangeCharacterCommand::create(&document, dialog.takeCharacter(), dialog.humanoidOverride(), &error);
    REQUIRE(command);
    document.undoStack()->push(command.release());
    CHECK(document.project().humanoid == expected);
    CHECK(document.project().character == kCmu.toStdString());
    document.undoStack()->undo();
    CHECK(document.project().humanoid.empty());
    CHECK(document.project().character == kMannequinSpec);
}

TEST_CASE("an extremity set to no joint is an error the dialog will not accept", "[panels]")
{
    ImportCharacterDialog dialog(kCmu);
    dialog.jointCombo("head")->setCurrentIndex(0);
    CHECK_FALSE(dialog.errorText().isEmpty());
    CHECK_FALSE(dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
    dialog.accept();
    CHECK(dialog.result() != QDialog::Accepted);
}

TEST_CASE("a corrupt rig file is explained and the dialog cannot be accepted", "[panels]")
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.fbx"));
    QFile file(path);
    REQUIRE(file.open(QIODevice::WriteOnly));
    file.write("Kaydara FBX Binary  \0\x1a\0 this is not a rig", 40);
    file.close();
    Document document;
    document.setCharacter(makeMannequin());
    ImportCharacterDialog dialog(path);
    CHECK(dialog.errorText().contains(QStringLiteral("broken.fbx")));
    CHECK_FALSE(dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
    dialog.accept();
    CHECK(dialog.result() != QDialog::Accepted);
    CHECK(document.project().character == kMannequinSpec);
    CHECK(document.undoStack()->count() == 0);
}

TEST_CASE("a rig file that crashes Assimp is explained in the dialog, and the app and document carry on",
          "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    ImportCharacterDialog dialog(QStringLiteral(LINEA_TEST_DATA_DIR "/rigs/assimp-segfault-embedded-image.gltf"));
    CHECK(dialog.errorText().contains(QStringLiteral("assimp-segfault-embedded-image.gltf")));
    CHECK(dialog.errorText().contains(QStringLiteral("Assimp crashed")));
    CHECK_FALSE(dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
    CHECK(document.project().character == kMannequinSpec);
    ImportCharacterDialog next(kCmu); // the next import works
    CHECK(next.errorText().isEmpty());
}

TEST_CASE("a line chosen in the panel is the body line of the next stroke drawn on the canvas", "[panels]")
{
    PanelAndCanvas shown;
    SketchCanvas &canvas = shown.canvas;
    const Character &c = *shown.document.character();

    drawAlong(canvas, c, "head-left_foot", 0.12); // Auto: the solver takes the line under the stroke
    CHECK(lastResultLine(shown.document, 0) == "head-left_foot");

    QTest::mouseClick(shown.panel.list()->viewport(), Qt::LeftButton, {}, shown.rowCentre("head-right_foot"));
    REQUIRE(shown.tool.bodyLine() == QStringLiteral("head-right_foot"));
    shown.document.setCurrentFrame(10);
    drawAlong(canvas, c, "head-left_foot", 0.12);
    CHECK(lastResultLine(shown.document, 10) == "head-right_foot");
    CHECK(shown.panel.markedBodyLine() == QStringLiteral("head-right_foot"));
}

TEST_CASE("a picked line poses one stroke and the panel falls back to Auto unless the lock is on", "[panels]")
{
    PanelAndCanvas shown;
    SketchCanvas &canvas = shown.canvas;
    const Character &c = *shown.document.character();
    QListWidget &list = *shown.panel.list();

    QTest::mouseClick(list.viewport(), Qt::LeftButton, {}, shown.rowCentre("head-right_foot"));
    drawAlong(canvas, c, "head-left_foot", 0.12);
    CHECK(lastRequestedLine(shown.document, 0) == "head-right_foot"); // the pick posed this stroke
    CHECK(lastResultLine(shown.document, 0) == "head-right_foot");
    CHECK(shown.tool.bodyLine() == QStringLiteral("auto"));          // and only this one
    CHECK(list.currentItem() == shown.panel.itemFor(QStringLiteral("auto")));
    shown.document.setCurrentFrame(10);
    drawAlong(canvas, c, "head-left_foot", 0.12);
    CHECK(lastRequestedLine(shown.document, 10) == "auto"); // the solver chose again

    // A refused stroke (a click) uses nothing up: the pick stays for the next real stroke.
    QTest::mouseClick(list.viewport(), Qt::LeftButton, {}, shown.rowCentre("head-right_foot"));
    canvas.setFocus();
    const QPointF mid(400, 300);
    for (QEvent::Type type : {QEvent::MouseButtonPress, QEvent::MouseMove, QEvent::MouseButtonRelease}) {
        const QPointF at = type == QEvent::MouseButtonPress ? mid : mid + QPointF(2, 0);
        QMouseEvent event(type, at, canvas.mapToGlobal(at), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                          type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&canvas, &event);
    }
    CHECK(shown.tool.bodyLine() == QStringLiteral("head-right_foot"));

    // Locked, the pick poses every stroke.
    REQUIRE_FALSE(shown.panel.lockBox()->isChecked());
    shown.panel.lockBox()->click();
    CHECK(shown.tool.bodyLineLocked());
    for (int frame : {20, 30}) {
        shown.document.setCurrentFrame(frame);
        drawAlong(canvas, c, "head-left_foot", 0.12);
        CHECK(lastRequestedLine(shown.document, frame) == "head-right_foot");
        CHECK(lastResultLine(shown.document, frame) == "head-right_foot");
        CHECK(shown.tool.bodyLine() == QStringLiteral("head-right_foot"));
    }
    shown.panel.lockBox()->click(); // unlocking keeps the pick for one more stroke
    CHECK_FALSE(shown.tool.bodyLineLocked());
    shown.document.setCurrentFrame(40);
    drawAlong(canvas, c, "head-left_foot", 0.12);
    CHECK(lastRequestedLine(shown.document, 40) == "head-right_foot");
    CHECK(shown.tool.bodyLine() == QStringLiteral("auto"));
}
