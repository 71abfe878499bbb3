// The French UI: Linea's translation is embedded and chosen by the language setting.
#include <catch2/catch.hpp>

#include "document.h"
#include "dialogs/importcharacterdialog.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "language.h"
#include "mainwindow.h"
#include "timeline/timelinepanel.h"
#include "timeline/timelineview.h"

#include <QAction>
#include <QCoreApplication>
#include <QLabel>
#include <QMenuBar>
#include <QSpinBox>
#include <QStandardPaths>

using namespace linea;

namespace {
QStringList menuTitles(const MainWindow &window)
{
    QStringList titles;
    for (const QAction *action : window.menuBar()->actions())
        titles << QString(action->text()).remove(QLatin1Char('&')); // accelerators may move
    return titles;
}

QStringList fileMenuEntries(const MainWindow &window)
{
    QStringList entries;
    const QAction *file = window.menuBar()->actions().value(0);
    if (file && file->menu())
        for (const QAction *action : file->menu()->actions())
            entries << QString(action->text()).remove(QLatin1Char('&'));
    return entries;
}
} // namespace

TEST_CASE("the French UI translates the menus", "[i18n]")
{
    QStandardPaths::setTestModeEnabled(true);
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    {
        Document document;
        document.setCharacter(makeMannequin());
        MainWindow window(&document);
        const QStringList titles = menuTitles(window);
        CAPTURE(titles);
        REQUIRE(titles.value(0) == QString::fromUtf8("Fichier"));
        REQUIRE(titles.contains(QString::fromUtf8("Édition")));
        REQUIRE(titles.contains(QString::fromUtf8("Affichage")));
        const QStringList file = fileMenuEntries(window);
        CAPTURE(file);
        REQUIRE(file.contains(QString::fromUtf8("Nouveau")));
        REQUIRE(file.contains(QString::fromUtf8("Enregistrer")));
        REQUIRE(window.windowTitle().startsWith(QString::fromUtf8("Sans titre[*]")));
        // Classes in namespace linea look their strings up under "linea::Class": the timeline and
        // the recovery prompt were English while their entries sat under "TimelinePanel" and
        // "FileController" (lupdate run without the include paths that show the namespace).
        QStringList timeline;
        for (const QLabel *label : window.timeline()->findChildren<QLabel *>())
            timeline << label->text();
        for (const QSpinBox *box : window.timeline()->findChildren<QSpinBox *>())
            timeline << box->suffix();
        CAPTURE(timeline);
        CHECK(timeline.contains(QString::fromUtf8("Durée :")));
        CHECK(timeline.contains(QString::fromUtf8("Cadence :")));
        CHECK(timeline.contains(QString::fromUtf8(" images")));
        CHECK(timeline.filter(QStringLiteral("Image 0 sur")).size() == 1);
        CHECK(FileController::tr("Recover Unsaved Work") == QString::fromUtf8("Récupérer le travail non enregistré"));
        CHECK(TimelineView::tr("There is no keyframe here to delete.") ==
              QString::fromUtf8("Il n’y a pas de clé à supprimer ici."));
        CHECK(ImportCharacterDialog::tr("Import Character") == QString::fromUtf8("Importer un personnage"));
        window.autosave()->finish();
    }
    translations.remove();
    Document document;
    MainWindow english(&document);
    REQUIRE(menuTitles(english).value(0) == QStringLiteral("File"));
    english.autosave()->finish();
}

TEST_CASE("English needs no translation and an unknown language falls back to English", "[i18n]")
{
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::English)));
    REQUIRE(QCoreApplication::translate("linea::MainWindow", "&File") == QStringLiteral("&File"));
    REQUIRE_FALSE(translations.install(QLocale(QLocale::Japanese)));
    REQUIRE(QCoreApplication::translate("linea::MainWindow", "&File") == QStringLiteral("&File"));
    translations.remove();
}
