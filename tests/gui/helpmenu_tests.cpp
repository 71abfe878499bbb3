// Help menu: Keyboard Shortcuts lists the application's actions and searches them, the
// documentation opens, About tells what Linea is.
#include <catch2/catch.hpp>

#include "actions.h"
#include "dialogs/shortcutsdialog.h"
#include "document.h"
#include "files/autosave.h"
#include "language.h"
#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QHeaderView>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QScrollBar>
#include <QTreeWidget>
#include <QUrl>

using namespace linea;

namespace {

QMenu *menuTitled(const MainWindow &window, const QString &title)
{
    for (QAction *action : window.menuBar()->actions())
        if (action->menu() && QString(action->text()).remove('&') == title)
            return action->menu();
    return nullptr;
}

QStringList entries(const QMenu *menu)
{
    QStringList out;
    for (const QAction *action : menu->actions())
        if (!action->isSeparator())
            out << plainActionText(action);
    return out;
}

} // namespace

TEST_CASE("the Help menu offers the keyboard shortcuts, the documentation and About", "[help]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    QMenu *help = menuTitled(window, QStringLiteral("Help"));
    REQUIRE(help);
    CHECK(entries(help) ==
          QStringList({"Keyboard Shortcuts…", "Linea Documentation", "About Linea", "About Qt"}));
    CHECK(window.menuBar()->actions().last()->menu() == help); // Help comes last

    QUrl opened;
    window.setUrlOpener([&](const QUrl &url) {
        opened = url;
        return true;
    });
    window.actions()->documentation()->trigger();
    CHECK(opened.isLocalFile());
    CHECK(QFileInfo(opened.toLocalFile()).fileName() == QStringLiteral("README.md"));
    CHECK(QFileInfo(opened.toLocalFile()).isFile());

    QString about;
    QTimer::singleShot(100, [&] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
            about = box->windowTitle() + "\n" + box->text();
            box->reject();
        }
    });
    window.actions()->about()->trigger();
    CHECK(about.contains(QStringLiteral("About Linea")));
    CHECK(about.contains(QStringLiteral("Guay")));
    CHECK(about.contains(QStringLiteral("Linea 0.")));
    window.autosave()->finish();
}

TEST_CASE("Keyboard Shortcuts lists every action with a shortcut and filters as the user types", "[help]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    ShortcutsDialog dialog(window.actions()->all());
    const QStringList rows = dialog.visibleRows();
    INFO(rows.join(" | ").toStdString());
    int withKeys = 0;
    for (const QAction *action : window.actions()->all())
        withKeys += !action->shortcut().isEmpty();
    CHECK(withKeys >= 25);
    CHECK(rows.size() >= withKeys); // every one of them, then the mouse gestures
    for (const char *row :
         {"Play\tSpace", "Export Animation…\tCtrl+E", "Front\t1", "Frame Character\tF",
          "Keyboard Shortcuts…\tCtrl+/", "Orbit the camera\tRight drag, or Alt + left drag"})
        CHECK(rows.contains(QString::fromUtf8(row)));
    CHECK(rows.filter(QStringLiteral("Undo")).size() == 1); // the Edit menu's, made by the undo stack

    dialog.searchField()->setText(QStringLiteral("keyframe"));
    const QStringList keyframes = dialog.visibleRows();
    INFO(keyframes.join(" | ").toStdString());
    CHECK(keyframes.contains(QStringLiteral("Insert Keyframe\tI")));
    CHECK(keyframes.contains(QStringLiteral("Next Keyframe\tAlt+Right")));
    CHECK_FALSE(keyframes.contains(QStringLiteral("Play\tSpace")));
    dialog.searchField()->setText(QStringLiteral("ctrl+e"));
    CHECK(dialog.visibleRows() == QStringList({"Export Animation…\tCtrl+E"}));
    dialog.searchField()->setText(QStringLiteral("playback frame"));
    for (const QString &row : dialog.visibleRows())
        CHECK(row.contains(QStringLiteral("Frame"), Qt::CaseInsensitive));
    CHECK(dialog.visibleRows().size() >= 4);
    dialog.searchField()->clear();
    CHECK(dialog.visibleRows() == rows);
    window.autosave()->finish();
}

TEST_CASE("the Keyboard Shortcuts dialog shows its Menu column whole, in French too", "[help]")
{
    QStandardPaths::setTestModeEnabled(true);
    // French: the longest entries (issue 28, item 17, seen in the French UI).
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    ShortcutsDialog dialog(window.actions()->all());
    dialog.show();
    REQUIRE(QTest::qWaitForWindowExposed(&dialog));
    auto *list = dialog.findChild<QTreeWidget *>();
    REQUIRE(list);
    // Every column as wide as its longest entry (ResizeToContents) and the whole header inside the
    // view: nothing to scroll sideways to (the Menu column was cut off at the old 620 px).
    QApplication::processEvents();
    CHECK(list->header()->length() <= list->viewport()->width());
    CHECK(list->horizontalScrollBar()->maximum() == 0);
    window.autosave()->finish();
    REQUIRE(translations.install(localeFor(Language::English)));
}
