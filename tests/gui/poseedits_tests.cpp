// Edit > Copy Pose, Paste Mirrored, Mirror Pose and the breakdowns in the main window (issue 15):
// each one undo step with a status line, the key's history honest, breakdowns marked on the timeline.
#include <catch2/catch.hpp>

#include "../support/bentstroke.h"
#include "actions.h"
#include "canvas/framebench.h"
#include "dialogs/breakdowndialog.h"
#include "document.h"
#include "files/autosave.h"
#include "language.h"
#include "mainwindow.h"
#include "poseedits.h"
#include "timeline/timelinepanel.h"
#include "timeline/timelineview.h"

#include "anim/breakdown.h"
#include "anim/keyframeops.h"
#include "anim/mirrorpose.h"
#include "anim/posedata.h"
#include "anim/strokeops.h"
#include "project/projectio.h"
#include "solve/strokehistory.h"

#include <QAction>
#include <QCoreApplication>
#include <QHelpEvent>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolTip>
#include <QUndoStack>

#include <set>

using namespace linea;

namespace {

QMenu *editMenu(const MainWindow &window)
{
    for (QAction *action : window.menuBar()->actions())
        if (action->menu() && QString(action->text()).remove('&') == QStringLiteral("Edit"))
            return action->menu();
    return nullptr;
}

double gap(const Skeleton &s, const Pose &a, const Pose &b)
{
    const auto wa = worldPositions(s, a), wb = worldPositions(s, b);
    double worst = 0;
    for (size_t j = 0; j < wa.size(); ++j)
        worst = std::max(worst, (wa[j] - wb[j]).norm());
    return worst;
}

/** A shown main window over the mannequin with a drawn key at 0 and a pasted key at 24. */
struct Blocking {
    Translations translations; // English plurals ("26 joints")
    Document document;
    MainWindow window{&document};
    Blocking()
    {
        QStandardPaths::setTestModeEnabled(true);
        translations.install(localeFor(Language::English));
        document.setCharacter(makeMannequin());
        REQUIRE(
            document.addStroke(test::bentStroke(*document.character(), "head-left_foot", 0.15)).isEmpty());
        window.resize(1200, 800);
    }
    ~Blocking() { window.autosave()->finish(); }
    const Skeleton &skeleton() const { return document.character()->skeleton; }
    Pose keyPose(int frame) const
    {
        return keyframeFinalPose(document.project(), skeleton(), findKeyframe(document.project(), frame));
    }
    QString status() const { return window.statusBar()->currentMessage(); }
    Actions &actions() const { return *window.actions(); }
};

bool isBreakdownCyan(QRgb p)
{
    const QColor c = TimelineView::kBreakdownColour;
    return std::abs(qRed(p) - c.red()) < 20 && std::abs(qGreen(p) - c.green()) < 20 &&
           std::abs(qBlue(p) - c.blue()) < 20;
}

/** Rows of breakdown-cyan pixels in the columns around x: the marker's height. */
int cyanRows(const QImage &image, int x)
{
    int rows = 0;
    for (int y = 0; y < image.height(); ++y) {
        bool any = false;
        for (int dx = -8; dx <= 8; ++dx)
            any = any || (x + dx >= 0 && x + dx < image.width() && isBreakdownCyan(image.pixel(x + dx, y)));
        rows += any;
    }
    return rows;
}

} // namespace

TEST_CASE("the pose actions sit in the Edit menu with their own shortcuts, no two actions sharing one",
          "[pose]")
{
    Blocking b;
    QMenu *edit = editMenu(b.window);
    REQUIRE(edit);
    Actions &a = b.actions();
    for (QAction *action :
         {a.copyPose(), a.pastePose(), a.pasteMirroredPose(), a.mirrorPose(), a.insertBreakdown()})
        CHECK(edit->actions().contains(action));
    CHECK(a.copyPose()->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_C));
    CHECK(a.pastePose()->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_V));
    CHECK(a.pasteMirroredPose()->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    CHECK(a.mirrorPose()->shortcut() == QKeySequence(Qt::Key_M));
    CHECK(a.insertBreakdown()->shortcut() == QKeySequence(Qt::Key_B));
    REQUIRE(a.breakdownPresets().size() == 3);
    CHECK(a.breakdownPresets()[0]->shortcut() == QKeySequence(Qt::ALT | Qt::Key_1));
    CHECK(a.breakdownPresets()[2]->data().toDouble() == 0.75);
    CHECK(edit->actions().contains(a.markBreakdown()));
    CHECK(a.markBreakdown()->shortcut() == QKeySequence(Qt::SHIFT | Qt::Key_B));
    std::set<QString> seen;
    for (QAction *action : a.all()) {
        if (action->shortcut().isEmpty())
            continue;
        INFO(action->text().toStdString() << ": " << action->shortcut().toString().toStdString());
        CHECK(seen.insert(action->shortcut().toString()).second);
    }
    CHECK_FALSE(a.pastePose()->isEnabled()); // nothing copied yet
    CHECK_FALSE(a.pasteMirroredPose()->isEnabled());
}

TEST_CASE("copy a pose, paste it mirrored on another frame, mirror a drawn key: one undo step each", "[pose]")
{
    Blocking b;
    const Skeleton &s = b.skeleton();
    const Pose drawn = b.keyPose(0);
    const std::vector<Stroke> strokes = b.document.project().keyframes[0].strokes;
    REQUIRE(strokes.size() == 1);

    b.actions().copyPose()->trigger(); // Ctrl+C on frame 0
    CHECK(b.status() == QStringLiteral("Copied the pose of frame 0 (26 joints)."));
    CHECK(b.actions().pasteMirroredPose()->isEnabled());
    const int steps = b.document.undoStack()->count();
    CHECK(steps == 1); // copying is no edit

    b.document.setCurrentFrame(12);
    b.actions().pasteMirroredPose()->trigger(); // Ctrl+Shift+V on frame 12
    CHECK(b.status() == QStringLiteral("Pasted the pose of frame 0, mirrored, on frame 12 (new keyframe)."));
    CHECK(b.document.undoStack()->count() == steps + 1);
    CHECK(b.document.undoStack()->undoText() == QStringLiteral("Paste Mirrored Pose on Frame 12"));
    const Pose mirrored = mirrorPose(*b.document.character(), drawn);
    REQUIRE(findKeyframe(b.document.project(), 12) >= 0);
    CHECK(gap(s, b.keyPose(12), mirrored) < 1e-9);
    CHECK(gap(s, b.document.pose(), mirrored) < 1e-9); // the canvas shows it
    // The left foot's bend went to the right foot.
    const auto w0 = worldPositions(s, drawn), w12 = worldPositions(s, b.document.pose());
    const int left = s.find("LeftFoot"), right = s.find("RightFoot");
    CHECK(w12[right].x() == Approx(-w0[left].x()).margin(1e-9));
    CHECK(w12[right].z() == Approx(w0[left].z()).margin(1e-9));

    b.document.undoStack()->undo();
    CHECK(findKeyframe(b.document.project(), 12) < 0);
    b.document.undoStack()->redo();
    CHECK(gap(s, b.keyPose(12), mirrored) < 1e-9);

    // Mirror Pose (M) on the drawn key: its stroke is kept as history, and replaying the key
    // still gives the pose shown.
    b.document.setCurrentFrame(0);
    b.actions().mirrorPose()->trigger();
    CHECK(b.status() == QStringLiteral("Mirrored the pose on frame 0: 10 left-right joint pairs swapped."));
    const Keyframe &key = b.document.project().keyframes[0];
    CHECK(key.strokes.empty());
    REQUIRE(key.replaced.size() == 1);
    CHECK(key.replaced[0].replacedBy == "mirror");
    CHECK(gap(s, b.keyPose(0), mirrored) < 1e-9);
    Project replayed = b.document.project();
    REQUIRE(solveKeyframes(replayed, *b.document.character()).ok());
    CHECK(gap(s, keyframeFinalPose(replayed, s, 0), mirrored) < 1e-9);
    const auto saved = parseProject(serializeProject(b.document.project()));
    REQUIRE(saved.ok());
    CHECK(saved->keyframes[0].replaced.size() == 1);

    b.document.undoStack()->undo(); // the drawn key again, with its stroke
    CHECK(b.document.project().keyframes[0].strokes.size() == 1);
    CHECK(b.document.project().keyframes[0].replaced.empty());
    CHECK(gap(s, b.keyPose(0), drawn) < 1e-12);

    // In French, with French plurals.
    REQUIRE(b.translations.install(localeFor(Language::French)));
    b.actions().copyPose()->trigger();
    CHECK(b.status() == QStringLiteral("Pose de l’image 0 copiée (26 articulations)."));
    b.actions().mirrorPose()->trigger();
    CHECK(
        b.status() ==
        QStringLiteral("Pose en miroir sur l’image 0 : 10 paires d’articulations gauche-droite échangées."));
}

TEST_CASE("a 30 % breakdown between two keys is marked on the timeline, undone and redone", "[pose]")
{
    Blocking b;
    const Skeleton &s = b.skeleton();
    b.actions().copyPose()->trigger();
    b.document.setCurrentFrame(24);
    b.actions().pasteMirroredPose()->trigger();
    b.window.show();
    REQUIRE(waitForExposed(b.window));

    b.document.setCurrentFrame(30); // after the last key: nothing to break down between
    b.window.poseEdits()->insertBreakdown(0.3);
    CHECK(b.status() ==
          QStringLiteral("No keys on both sides of frame 30 to break down between; add a key after it"));
    const int steps = b.document.undoStack()->count();

    b.document.setCurrentFrame(6);
    const auto expected = breakdownPose(b.document.project(), *b.document.character(), 6, 0.3);
    REQUIRE(expected.ok());
    b.window.poseEdits()->insertBreakdown(0.3);
    CHECK(b.status() ==
          QStringLiteral("Inserted a 30 % breakdown on frame 6 (new keyframe), between frames 0 and 24."));
    CHECK(b.document.undoStack()->count() == steps + 1);
    CHECK(b.document.undoStack()->undoText() == QStringLiteral("Insert 30 % Breakdown on Frame 6"));
    REQUIRE(findKeyframe(b.document.project(), 6) == 1);
    CHECK(b.document.project().keyframes[1].breakdown);
    CHECK(gap(s, b.keyPose(6), *expected) < 1e-12);
    CHECK(gap(s, b.document.pose(), *expected) < 1e-12);

    // Marked on the timeline: cyan, and smaller than the keys either side.
    TimelineView &view = *b.window.timeline()->view();
    b.document.setCurrentFrame(40); // the cursor's red line off the keys
    QImage image = view.grab().toImage();
    const int breakdownRows = cyanRows(image, int(view.frameX(6)));
    INFO("cyan rows at the breakdown: " << breakdownRows);
    CHECK(breakdownRows >= 5);
    CHECK(breakdownRows <= 11); // a key's diamond is 13 px tall
    CHECK(cyanRows(image, int(view.frameX(0))) == 0);
    CHECK(cyanRows(image, int(view.frameX(24))) == 0);
    const QPoint at(int(view.frameX(6)), view.trackY());
    QHelpEvent help(QEvent::ToolTip, at, view.mapToGlobal(at));
    QCoreApplication::sendEvent(&view, &help);
    CHECK(QToolTip::text().startsWith(QStringLiteral("Breakdown on frame 6:")));

    b.document.undoStack()->undo();
    CHECK(findKeyframe(b.document.project(), 6) < 0);
    CHECK(cyanRows(view.grab().toImage(), int(view.frameX(6))) == 0);
    b.document.undoStack()->redo();
    CHECK(b.document.project().keyframes[1].breakdown);
    CHECK(gap(s, b.keyPose(6), *expected) < 1e-12);
    CHECK(cyanRows(view.grab().toImage(), int(view.frameX(6))) == breakdownRows);
    const auto saved = parseProject(serializeProject(b.document.project()));
    REQUIRE(saved.ok());
    CHECK(saved->keyframes[1].breakdown);

    // Alt+2: a 50 % breakdown between the breakdown and the key at 24.
    b.document.setCurrentFrame(15);
    b.actions().breakdownPresets()[1]->trigger(); // Alt+2
    CHECK(b.status() ==
          QStringLiteral("Inserted a 50 % breakdown on frame 15 (new keyframe), between frames 6 and 24."));
    CHECK(b.document.project().keyframes[2].breakdown);
}

TEST_CASE("the breakdown dialog previews the favour on the canvas, and Cancel changes nothing", "[pose]")
{
    Blocking b;
    const Skeleton &s = b.skeleton();
    b.actions().copyPose()->trigger();
    b.document.setCurrentFrame(20);
    b.actions().pasteMirroredPose()->trigger();
    b.document.setCurrentFrame(5);
    const Pose between = b.document.pose();
    const int steps = b.document.undoStack()->count();

    b.actions().insertBreakdown()->trigger(); // B
    BreakdownDialog *dialog = b.window.poseEdits()->breakdownDialog();
    REQUIRE(dialog);
    CHECK(dialog->favour() == 0.5);
    dialog->setFavour(0.8);
    const auto at80 = breakdownPose(b.document.project(), *b.document.character(), 5, 0.8);
    REQUIRE(at80.ok());
    CHECK(gap(s, b.document.pose(), *at80) < 1e-12); // previewed, not keyed
    CHECK(findKeyframe(b.document.project(), 5) < 0);
    dialog->reject();
    CHECK(gap(s, b.document.pose(), between) < 1e-12);
    CHECK(b.document.undoStack()->count() == steps);

    b.actions().insertBreakdown()->trigger();
    dialog = b.window.poseEdits()->breakdownDialog();
    REQUIRE(dialog);
    dialog->setFavour(0.3);
    dialog->accept();
    CHECK(b.document.undoStack()->count() == steps + 1);
    REQUIRE(findKeyframe(b.document.project(), 5) >= 0);
    CHECK(b.document.project().keyframes[1].breakdown);
    const auto at30 = breakdownPose(b.document.project(), *b.document.character(), 5, 0.3);
    // The key is in the project now; its neighbours are the same, so the same pose.
    REQUIRE(at30.ok());
    CHECK(gap(s, b.keyPose(5), *at30) < 1e-12);
}

TEST_CASE("Mark as Breakdown follows the current frame's key and turns a key into a breakdown and back", "[pose]")
{
    Blocking b;
    QAction *mark = b.actions().markBreakdown();
    CHECK(mark->isEnabled()); // frame 0 has the drawn key
    CHECK_FALSE(mark->isChecked());
    b.document.setCurrentFrame(3);
    CHECK_FALSE(mark->isEnabled());
    b.document.setCurrentFrame(0);
    const Pose pose = b.keyPose(0);
    const int steps = b.document.undoStack()->count();

    mark->trigger(); // Shift+B
    CHECK(b.document.project().keyframes[0].breakdown);
    CHECK(mark->isChecked());
    CHECK(b.status() == QStringLiteral("The key on frame 0 is a breakdown."));
    CHECK(b.document.undoStack()->count() == steps + 1);
    CHECK(b.document.undoStack()->undoText() == QStringLiteral("Mark Frame 0 as Breakdown"));
    CHECK(b.document.project().keyframes[0].strokes.size() == 1); // only the flag changed
    CHECK(gap(b.skeleton(), b.keyPose(0), pose) == 0);

    b.document.undoStack()->undo();
    CHECK_FALSE(b.document.project().keyframes[0].breakdown);
    CHECK_FALSE(mark->isChecked());
    b.document.undoStack()->redo();
    CHECK(mark->isChecked());
    mark->trigger();
    CHECK_FALSE(b.document.project().keyframes[0].breakdown);
    CHECK(b.status() == QStringLiteral("The breakdown on frame 0 is a key again."));
}
