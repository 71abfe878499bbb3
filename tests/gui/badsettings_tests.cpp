// A corrupt or hostile settings file must not stop Linea from starting (docs/robustness.md):
// the main window is built over each garbage Linea.conf in a fresh XDG_CONFIG_HOME, shown and
// painted, and the typed settings come back usable.
#include "mainwindow.h"

#include "character/character.h"
#include "document.h"
#include "settings.h"

#include <catch2/catch.hpp>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace linea;

namespace {

// The files a crash mid-write, another program or a user's editor could leave behind.
std::vector<std::pair<const char *, QByteArray>> garbageFiles()
{
    std::mt19937 rng(3);
    QByteArray noise(8192, '\0');
    for (char &c : noise)
        c = static_cast<char>(rng());
    return {
        {"binary noise", noise},
        {"truncated", "[General]\nlanguage=fr\n[window]\ngeometry=@ByteArray(\\x1\\xd9\\xd0\\xcb\\0\\x3"},
        {"wrong types",
         "[General]\nlanguage=klingon\n[autosave]\nseconds=-40\n[window]\ngeometry=not bytes\n"
         "state=@Variant(\\0\\0\\0\\x7f\\0\\0\\0\\x12QString)\n[files]\nrecent=@Invalid()\n"
         "[onion]\nenabled=maybe\nbefore=-7\nafter=x\nopacity=nan\n"},
        {"huge values",
         "[autosave]\nseconds=99999999999999999999\n[onion]\nenabled=true\nbefore=2147483647\n"
         "after=2147483647\nopacity=1e308\n[window]\ngeometry=@ByteArray(" +
             QByteArray(20000, 'x') + ")\n"},
        {"only a section", "["},
    };
}

// Points QSettings and XDG_CONFIG_HOME at a temporary folder for the test's lifetime.
class ConfigHome
{
public:
    ConfigHome() : mOldXdg(qgetenv("XDG_CONFIG_HOME"))
    {
        REQUIRE(mDir.isValid());
        qputenv("XDG_CONFIG_HOME", mDir.path().toLocal8Bit());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, mDir.path());
        QCoreApplication::setOrganizationName(QStringLiteral("Linea"));
        QCoreApplication::setApplicationName(QStringLiteral("Linea"));
    }
    ~ConfigHome()
    {
        qputenv("XDG_CONFIG_HOME", mOldXdg);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                           mOldXdg.isEmpty() ? QDir::homePath() + QStringLiteral("/.config") : QString(mOldXdg));
    }
    QString file() const { return mDir.path() + QStringLiteral("/Linea/Linea.conf"); }

private:
    QByteArray mOldXdg;
    QTemporaryDir mDir;
};

} // namespace

TEST_CASE("a garbage settings file does not stop the main window from opening", "[badsettings]")
{
    ConfigHome home;
    REQUIRE(QSettings().fileName() == home.file());
    for (const auto &[what, bytes] : garbageFiles()) {
        INFO(what);
        QDir().mkpath(QFileInfo(home.file()).path());
        QFile file(home.file());
        REQUIRE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(bytes);
        file.close();

        Settings settings;
        CHECK(settings.autosaveSeconds() >= 0);
        CHECK(settings.recentFiles().size() <= 100);
        Document document;
        document.setCharacter(makeMannequin());
        MainWindow window(&document);
        window.restoreLayout();
        window.show();
        REQUIRE(QTest::qWaitForWindowExposed(&window));
        window.repaint();
        QTest::qWait(50); // let queued work (autosave timer set-up, canvas first frame) run
        CHECK(window.isVisible());
        CHECK(window.width() > 0);
        CHECK(window.height() > 0);
        window.close();
    }
}
