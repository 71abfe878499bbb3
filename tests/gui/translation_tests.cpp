// The French UI: Linea's translation is embedded and chosen by the language setting.
#include <catch2/catch.hpp>

#include "document.h"
#include "files/autosave.h"
#include "language.h"
#include "mainwindow.h"

#include <QAction>
#include <QCoreApplication>
#include <QMenuBar>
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
