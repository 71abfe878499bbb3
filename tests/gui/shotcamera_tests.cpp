// The shot camera in the main window (issue 15): Ctrl+0 stores the view as one undo step, turning
// the view leaves it alone, 0 comes back to it (no undo step), playback can start from it, a
// project opens in it, and the reference image belongs to it.
#include "canvas_testutil.h"

#include "actions.h"
#include "canvas/shotcameraactions.h"
#include "files/autosave.h"
#include "mainwindow.h"
#include "playback.h"
#include "timeline/timelinepanel.h"

#include "project/projectio.h"
#include "view/shotcamera.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace linea;
using namespace linea::test;

namespace {

struct ShotWindow {
    Document document;
    MainWindow window{&document};

    ShotWindow()
    {
        QStandardPaths::setTestModeEnabled(true);
        document.setCharacter(makeMannequin());
        window.resize(1200, 800);
        window.show();
        REQUIRE(waitForExposed(*window.canvas()));
        paintNow(*window.canvas());
    }
    ~ShotWindow()
    {
        window.actions()->playFromShotCamera()->setChecked(true); // the default for the next run
        window.timeline()->playback()->pause();
        window.autosave()->finish();
    }
    SketchCanvas &canvas() const { return *window.canvas(); }
    Actions &actions() const { return *window.actions(); }
    const std::optional<ShotCamera> &shot() const { return document.project().shotCamera; }
    int undoSteps() const { return document.undoStack()->count(); }
    bool inShot() const { return shot() && isShotView(*shot(), canvas().camera()); }
    void waitForGlide()
    {
        for (int i = 0; i < 300 && canvas().cameraController().isGliding(); ++i)
            waitMs(10);
        REQUIRE_FALSE(canvas().cameraController().isGliding());
    }
    /** A right drag across the canvas: the view turns, as for a depth edit from the side. */
    void orbitAway()
    {
        const QPointF from(400, 300), to(620, 260);
        sendMouse(canvas(), QEvent::MouseButtonPress, from, Qt::RightButton, Qt::RightButton);
        for (int i = 1; i <= 10; ++i)
            sendMouse(canvas(), QEvent::MouseMove, from + (to - from) * (i / 10.0), Qt::NoButton,
                      Qt::RightButton);
        sendMouse(canvas(), QEvent::MouseButtonRelease, to, Qt::RightButton, Qt::NoButton);
    }
};

bool sameShotBits(const ShotCamera &a, const ShotCamera &b)
{
    return a.camera.eye == b.camera.eye && a.camera.target == b.camera.target && a.camera.up == b.camera.up &&
           a.camera.fovDeg == b.camera.fovDeg && a.viewport.width == b.viewport.width &&
           a.viewport.height == b.viewport.height;
}

} // namespace

TEST_CASE("Ctrl+0 sets the shot camera, an orbit leaves it alone and 0 returns the view to it",
          "[shot][focus]")
{
    ShotWindow w;
    w.window.activateWindow();
    REQUIRE(QTest::qWaitForWindowActive(&w.window));
    w.canvas().setFocus();
    CHECK_FALSE(w.actions().shotCamera()->isEnabled()); // nothing to go back to yet
    const int before = w.undoSteps();

    QTest::keyClick(&w.canvas(), Qt::Key_0, Qt::ControlModifier);
    REQUIRE(w.shot());
    CHECK(w.inShot());
    CHECK(w.shot()->viewport.width == w.canvas().viewport().width);
    CHECK(w.shot()->viewport.height == w.canvas().viewport().height);
    CHECK(w.undoSteps() == before + 1); // setting it is a document change
    CHECK(w.document.undoStack()->text(before) == QStringLiteral("Set Shot Camera"));
    CHECK(w.actions().shotCamera()->isEnabled());
    CHECK(w.window.statusBar()->currentMessage().contains(QStringLiteral("0")));
    const ShotCamera stored = *w.shot();

    w.orbitAway();
    CHECK_FALSE(w.inShot());
    CHECK(sameShotBits(*w.shot(), stored)); // a turn for depth leaves the shot alone
    CHECK(w.undoSteps() == before + 1);

    QTest::keyClick(&w.canvas(), Qt::Key_0);
    w.waitForGlide();
    CHECK(isShotView(stored, w.canvas().camera())); // the view is the stored camera again
    CHECK(w.undoSteps() == before + 1);             // and going there is no undo step

    w.document.undoStack()->undo();
    CHECK_FALSE(w.shot());
    CHECK_FALSE(w.actions().shotCamera()->isEnabled());
    w.document.undoStack()->redo();
    REQUIRE(w.shot());
    CHECK(sameShotBits(*w.shot(), stored));
}

TEST_CASE("Play From Shot Camera moves the view to the shot camera when playback starts", "[shot]")
{
    ShotWindow w;
    REQUIRE(w.document.addKeyframe(0).isEmpty());
    w.actions().setShotCamera()->trigger();
    REQUIRE(w.shot());
    w.canvas().cameraController().turn(150, 40);
    REQUIRE_FALSE(w.inShot());

    w.actions().playFromShotCamera()->setChecked(true);
    w.actions().playPause()->trigger();
    REQUIRE(w.window.timeline()->playback()->isPlaying());
    w.waitForGlide();
    CHECK(w.inShot());
    w.actions().playPause()->trigger();
    REQUIRE_FALSE(w.window.timeline()->playback()->isPlaying());

    w.actions().playFromShotCamera()->setChecked(false); // off: playback keeps the view
    w.canvas().cameraController().turn(-150, 0);
    const Camera turned = w.canvas().camera();
    w.actions().playPause()->trigger();
    waitMs(400);
    CHECK(sameCamera(w.canvas().camera(), turned));
    CHECK_FALSE(w.inShot());
}

TEST_CASE("a project with a shot camera opens in it, and Clear Shot Camera is one undo step", "[shot]")
{
    ShotWindow w;
    OrbitCamera side;
    side.setPreset(ViewPreset::Side);
    side.distance = 5;
    Project project;
    project.shotCamera = shotFromView(side.camera(), {1280, 720});
    auto saved = parseProject(serializeProject(project));
    REQUIRE(saved);
    w.document.resetProject(std::move(*saved), makeMannequin(), {});
    paintNow(w.canvas()); // a pending framing would run here: the shot wins over it
    CHECK(w.inShot());
    CHECK(w.actions().clearShotCamera()->isEnabled());

    w.actions().clearShotCamera()->trigger();
    CHECK_FALSE(w.shot());
    CHECK(w.undoSteps() == 1);
    CHECK_FALSE(w.actions().shotCamera()->isEnabled());
    w.document.undoStack()->undo();
    REQUIRE(w.shot());
    CHECK(isShotView(*w.shot(), side.camera()));
}

TEST_CASE("with a shot camera the reference image is shown from the shot camera only", "[shot]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    QImage red(400, 100, QImage::Format_RGB32); // wider than the view: it spans the view's width
    red.fill(QColor(255, 0, 0));
    const QString path = dir.filePath(QStringLiteral("red.png"));
    REQUIRE(red.save(path));
    ShotWindow w;
    REQUIRE(w.document.setReferenceImage({path.toStdString(), 1.0, std::nullopt}).isEmpty());
    const auto redAtLeftEdge = [&] {
        const QImage shown = w.canvas().grabFramebuffer();
        const QRgb p = shown.pixel(4, shown.height() / 2);
        return qRed(p) > 200 && qGreen(p) < 60 && qBlue(p) < 60;
    };
    CHECK(redAtLeftEdge()); // no shot camera: every view shows it

    w.actions().setShotCamera()->trigger();
    CHECK(redAtLeftEdge()); // the view is the shot
    w.canvas().cameraController().turn(120, 0);
    CHECK_FALSE(redAtLeftEdge()); // another view: it does not line up there, so it is not drawn
    w.actions().shotCamera()->trigger();
    w.waitForGlide();
    CHECK(redAtLeftEdge());
}

TEST_CASE("the shot camera command undoes and redoes, and refuses a camera a file could not hold", "[shot]")
{
    Document document;
    document.setCharacter(makeMannequin());
    const ShotCamera shot = shotFromView(OrbitCamera{}.camera(), {1000, 600});
    CHECK(document.setShotCamera(shot).isEmpty());
    REQUIRE(document.project().shotCamera);
    CHECK(document.undoStack()->count() == 1);
    CHECK(document.setShotCamera(shot).isEmpty()); // the same again: nothing to undo
    CHECK(document.undoStack()->count() == 1);
    document.undoStack()->undo();
    CHECK_FALSE(document.project().shotCamera);
    document.undoStack()->redo();
    REQUIRE(document.project().shotCamera);
    CHECK(sameShotBits(*document.project().shotCamera, shot));

    ShotCamera bad = shot;
    bad.camera.fovDeg = 0;
    const QString refused = document.setShotCamera(bad);
    CHECK(refused.contains(QStringLiteral("fov_deg")));
    CHECK(document.undoStack()->count() == 1); // refused: nothing pushed, the redo history kept
    CHECK(sameShotBits(*document.project().shotCamera, shot));
}

TEST_CASE("the View menu holds the shot camera actions with 0 and Ctrl+0", "[shot]")
{
    ShotWindow w;
    QMenu *view = nullptr;
    for (QAction *action : w.window.menuBar()->actions())
        if (action->menu() && QString(action->text()).remove('&') == QStringLiteral("View"))
            view = action->menu();
    REQUIRE(view);
    for (QAction *action : {w.actions().shotCamera(), w.actions().setShotCamera(),
                            w.actions().clearShotCamera(), w.actions().playFromShotCamera()})
        CHECK(view->actions().contains(action));
    CHECK(w.actions().shotCamera()->shortcut() == QKeySequence(Qt::Key_0));
    CHECK(w.actions().setShotCamera()->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_0));
    CHECK(w.actions().playFromShotCamera()->isCheckable());
}
