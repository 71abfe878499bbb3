// View menu: every dock of the main window can be closed and opened again from it (issue 28,
// item 5); File > Save As has its key on every platform (item 19); Play says Pause while playing
// (item 10); the shot camera's status message goes when a preset leaves the shot (item 8); saving
// and the floor limit say what they did (item 9).
#include <catch2/catch.hpp>

#include "actions.h"
#include "document.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "mainwindow.h"
#include "panels/bodylinepanel.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

using namespace linea;

namespace {

QMenu *viewMenu(const MainWindow &window)
{
    for (QAction *action : window.menuBar()->actions())
        if (action->menu() && QString(action->text()).remove('&') == QStringLiteral("View"))
            return action->menu();
    return nullptr;
}

} // namespace

TEST_CASE("every dock, the Body Lines panel among them, can be opened again from the View menu", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    QMenu *view = viewMenu(window);
    REQUIRE(view);
    const QList<QDockWidget *> docks = window.findChildren<QDockWidget *>();
    REQUIRE(docks.contains(window.bodyLinePanel()));
    for (QDockWidget *dock : docks) {
        INFO(dock->windowTitle().toStdString());
        CHECK(view->actions().contains(dock->toggleViewAction()));
        dock->show();
        dock->close();
        CHECK_FALSE(dock->isVisible());
        dock->toggleViewAction()->trigger();
        CHECK(dock->isVisible());
    }
    window.autosave()->finish();
}

TEST_CASE("Save As is Ctrl+Shift+S whatever the desktop's key theme", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    MainWindow window(&document);
    CHECK(window.actions()->saveProjectAs()->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    // No other action of the window takes the same key.
    int holders = 0;
    for (const QAction *action : window.findChildren<QAction *>())
        holders += action->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)) ? 1 : 0;
    CHECK(holders == 1);
    window.autosave()->finish();
}

TEST_CASE("File has Close on Ctrl+W, and no other action takes the key", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    MainWindow window(&document);
    const QKeySequence ctrlW(Qt::CTRL | Qt::Key_W);
    CHECK(window.actions()->closeProject()->shortcut() == ctrlW);
    int holders = 0;
    for (const QAction *action : window.findChildren<QAction *>())
        holders += action->shortcuts().contains(ctrlW) ? 1 : 0;
    CHECK(holders == 1);
    // In the File menu, after Save As.
    bool listed = false;
    for (const QAction *menu : window.menuBar()->actions())
        if (menu->menu())
            for (const QAction *item : menu->menu()->actions())
                listed = listed || item == window.actions()->closeProject();
    CHECK(listed);
    window.autosave()->finish();
}

TEST_CASE("the Play button says Pause while the sequence plays and Play again when it stops", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    QAction *play = window.actions()->playPause();
    CHECK(QString(play->text()).remove('&') == QStringLiteral("Play"));
    play->trigger();
    CHECK(play->isChecked());
    CHECK(QString(play->text()).remove('&') == QStringLiteral("Pause"));
    play->trigger();
    CHECK_FALSE(play->isChecked());
    CHECK(QString(play->text()).remove('&') == QStringLiteral("Play"));
    window.autosave()->finish();
}

TEST_CASE("the status bar's 'this view is the shot camera' goes once a view preset leaves the shot", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    window.actions()->setShotCamera()->trigger();
    CHECK(window.statusBar()->currentMessage().contains(QStringLiteral("shot camera")));
    window.actions()->viewPresets().front().second->trigger(); // 1: the front view
    CHECK(window.statusBar()->currentMessage().isEmpty());
    // Another message is not the shot's to take back.
    window.statusBar()->showMessage(QStringLiteral("something else"), 6000);
    window.actions()->viewPresets().back().second->trigger();
    CHECK(window.statusBar()->currentMessage() == QStringLiteral("something else"));
    window.autosave()->finish();
}

TEST_CASE("saving and turning the floor limit on or off say so in the status bar", "[panels]")
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.files()->setFileChooser([&](bool) { return dir.filePath(QStringLiteral("walk.linea")); });
    window.actions()->saveProjectAs()->trigger();
    CHECK(window.statusBar()->currentMessage() == QStringLiteral("Saved walk.linea"));
    const bool floor = document.project().floor;
    window.actions()->floorLimit()->trigger();
    CHECK(document.project().floor != floor);
    CHECK(window.statusBar()->currentMessage() ==
          (floor ? QStringLiteral("The floor no longer limits the pose")
                 : QStringLiteral("The floor limits the pose: no stroke takes a joint under it")));
    window.autosave()->finish();
}
