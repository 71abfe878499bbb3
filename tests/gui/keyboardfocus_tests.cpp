// The application's keys keep working after the user types in a field or closes a dialog: the
// timeline's Rate and Length boxes and every dialog give keyboard focus back to the canvas.
#include <catch2/catch.hpp>

#include "actions.h"
#include "document.h"
#include "files/autosave.h"
#include "canvas/framebench.h"
#include "mainwindow.h"
#include "playback.h"
#include "canvas/sketchcanvas.h"
#include "timeline/timelinepanel.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>
#include <QThread>
#include <QTimer>

using namespace linea;

namespace {

void settle(int ms = 50)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
}

/** The main window shown and active, the canvas focused, as after a click on it. */
struct ShownWindow {
    Document document;
    MainWindow window{&document};

    ShownWindow()
    {
        document.setCharacter(makeMannequin());
        window.show();
        REQUIRE(waitForExposed(*window.canvas()));
        window.activateWindow();
        REQUIRE(QTest::qWaitForWindowActive(&window));
        window.canvas()->setFocus();
        settle();
    }
    ~ShownWindow() { window.autosave()->finish(); }

    /** A key pressed as the keyboard would: to whatever widget has focus now. */
    void press(Qt::Key key, Qt::KeyboardModifiers mods = {})
    {
        QWidget *focus = QApplication::focusWidget();
        QTest::keyClick(focus ? focus : &window, key, mods);
        settle();
    }
    bool playing() { return window.timeline()->playback()->isPlaying(); }
    /** Xvfb has no window manager to give the window back its focus when a dialog closes. */
    void backFromDialog()
    {
        settle(100);
        if (QApplication::activeWindow() != &window) {
            window.activateWindow();
            REQUIRE(QTest::qWaitForWindowActive(&window));
            settle();
        }
    }
    void stop()
    {
        window.timeline()->playback()->pause();
        document.setCurrentFrame(0);
    }
};

/** Closes the next modal dialog once it is up, and tells its title. */
void closeNextDialog(QString *title)
{
    QTimer::singleShot(100, [title] {
        auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        *title = dialog->windowTitle();
        dialog->reject();
    });
}

} // namespace

TEST_CASE("after typing in the Rate box and closing a dialog, Space still plays", "[focus]")
{
    QStandardPaths::setTestModeEnabled(true);
    ShownWindow shown;
    QDoubleSpinBox *rate = shown.window.timeline()->fpsBox();

    // While typing a rate, Space and Ctrl+E are still the application's: no number has them.
    rate->setFocus();
    rate->selectAll();
    QTest::keyClicks(rate, "30");
    shown.press(Qt::Key_Space);
    CHECK(shown.playing());
    CHECK(QApplication::focusWidget() == rate);
    shown.stop();
    QString title;
    closeNextDialog(&title);
    shown.press(Qt::Key_E, Qt::ControlModifier);
    CHECK(title == QStringLiteral("Export Animation"));
    shown.backFromDialog();
    // Enter applies the rate and gives the keys back to the canvas.
    rate->setFocus();
    CHECK(rate->text().startsWith(QStringLiteral("30")));
    QTest::keyClick(rate, Qt::Key_Return);
    settle();
    CHECK(shown.document.project().fps == 30);
    CHECK(QApplication::focusWidget() == shown.window.canvas());
    shown.press(Qt::Key_Space);
    CHECK(shown.playing());
    shown.stop();

    shown.press(Qt::Key_1); // on the canvas, digits pick views again
    CHECK(QApplication::focusWidget() == shown.window.canvas());

    // The Rate box had focus when a dialog opened: closing it gives the keys to the canvas.
    rate->setFocus();
    settle();
    REQUIRE(QApplication::focusWidget() == rate);
    title.clear();
    closeNextDialog(&title);
    shown.window.actions()->preferences()->trigger();
    shown.backFromDialog();
    CHECK_FALSE(title.isEmpty());
    CHECK(QApplication::focusWidget() == shown.window.canvas());
    shown.press(Qt::Key_Space);
    CHECK(shown.playing());
    shown.stop();

    // The same after a file dialog (File > Open, cancelled).
    rate->setFocus();
    settle();
    title.clear();
    closeNextDialog(&title);
    shown.window.actions()->openProject()->trigger();
    shown.backFromDialog();
    CHECK_FALSE(title.isEmpty());
    shown.press(Qt::Key_2); // the side view: a key a field would have typed
    CHECK(QApplication::focusWidget() == shown.window.canvas());
    shown.press(Qt::Key_Space);
    CHECK(shown.playing());
    shown.stop();
}

TEST_CASE("Escape in the Length box puts it back and gives the keys to the canvas", "[focus]")
{
    QStandardPaths::setTestModeEnabled(true);
    ShownWindow shown;
    QSpinBox *length = shown.window.timeline()->lengthBox();
    length->setFocus();
    length->selectAll();
    QTest::keyClicks(length, "12");
    QTest::keyClick(length, Qt::Key_Escape);
    settle();
    CHECK(QApplication::focusWidget() == shown.window.canvas());
    CHECK(shown.document.project().length == 48); // what was typed is dropped, not applied on focus out
    CHECK(length->value() == 48);
    CHECK(length->text().startsWith(QStringLiteral("48")));
    CHECK(shown.document.undoStack() != nullptr);
    shown.press(Qt::Key_End); // a key the box would have kept: the last frame
    CHECK(shown.document.currentFrame() == 47);
}
