// Edit > Floor Limits the Pose and Edit > Pin Joint Under Cursor in the main window (issue 13):
// the floor action shows the project's option, edits it as one undo step (Ctrl+G), and the file
// keeps it; both sit in the Edit menu with their shortcuts.
#include <catch2/catch.hpp>

#include "actions.h"
#include "document.h"
#include "files/autosave.h"
#include "mainwindow.h"

#include "project/projectio.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QUndoStack>

using namespace linea;

namespace {

QMenu *editMenu(const MainWindow &window)
{
    for (QAction *action : window.menuBar()->actions())
        if (action->menu() && QString(action->text()).remove('&') == QStringLiteral("Edit"))
            return action->menu();
    return nullptr;
}

} // namespace

TEST_CASE("the floor action toggles the project's floor limit, undoably, and the file keeps it", "[pins]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    QAction *floor = window.actions()->floorLimit();
    QAction *pin = window.actions()->pinJoint();
    QMenu *edit = editMenu(window);
    REQUIRE(edit);
    CHECK(edit->actions().contains(floor));
    CHECK(edit->actions().contains(pin));
    CHECK(floor->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_G));
    CHECK(pin->shortcut() == QKeySequence(Qt::Key_P));
    REQUIRE(floor->isCheckable());
    CHECK(floor->isChecked());

    floor->trigger(); // what the menu and Ctrl+G do
    CHECK_FALSE(document.project().floor);
    CHECK_FALSE(floor->isChecked());
    CHECK(document.undoStack()->count() == 1);
    CHECK(document.undoStack()->undoText() == QStringLiteral("No Floor Limit"));
    const auto saved = parseProject(serializeProject(document.project()));
    REQUIRE(saved.ok());
    CHECK_FALSE(saved->floor);

    document.undoStack()->undo();
    CHECK(document.project().floor);
    CHECK(floor->isChecked());
    document.undoStack()->redo();
    CHECK_FALSE(floor->isChecked());

    // A project opened with the floor off shows it off; a new one on.
    Project ledge;
    ledge.floor = false;
    document.resetProject(ledge, makeMannequin(), QString());
    CHECK_FALSE(floor->isChecked());
    document.resetProject(Project(), makeMannequin(), QString());
    CHECK(floor->isChecked());
    window.autosave()->finish();
}
