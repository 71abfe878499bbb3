// The onion-skin state has one home (Settings): View > Onion Skin agrees with Preferences.
#include "actions.h"
#include "canvas/sketchcanvas.h"
#include "document.h"
#include "files/autosave.h"
#include "mainwindow.h"
#include "settings.h"

#include "character/character.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTimer>

#include <catch2/catch.hpp>

using namespace linea;

TEST_CASE("turning onion skins on in Preferences checks View > Onion Skin, whose next click turns them off",
          "[onion]")
{
    QStandardPaths::setTestModeEnabled(true);
    Settings().setOnionEnabled(false);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    QAction *onion = window.actions()->onionSkin();
    REQUIRE_FALSE(onion->isChecked());
    bool found = false;
    QTimer::singleShot(100, [&] {
        auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        for (QCheckBox *box : dialog->findChildren<QCheckBox *>())
            if (box->text() == QStringLiteral("&Show onion skins")) {
                box->setChecked(true);
                found = true;
            }
        if (auto *buttons = dialog->findChild<QDialogButtonBox *>())
            buttons->button(QDialogButtonBox::Ok)->click(); // OK applies, as a user's click does
        else
            dialog->reject();
    });
    window.actions()->preferences()->trigger();
    REQUIRE(found);
    CHECK(window.settings()->onionEnabled());
    CHECK(window.canvas()->onionSkin().enabled);
    CHECK(onion->isChecked());
    onion->trigger(); // the first click turns them off (it once changed nothing)
    CHECK_FALSE(window.canvas()->onionSkin().enabled);
    CHECK_FALSE(onion->isChecked());
    window.settings()->setOnionEnabled(false);
    window.autosave()->finish();
}
