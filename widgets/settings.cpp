#include "settings.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>
#include <cmath>

namespace linea {

namespace {
const char *languageId(Language language)
{
    switch (language) {
    case Language::English: return "en";
    case Language::French: return "fr";
    case Language::System: break;
    }
    return "system";
}
} // namespace

Settings::Settings() : mSettings(std::make_unique<QSettings>())
{
}

Settings::Settings(const QString &iniFile) : mSettings(std::make_unique<QSettings>(iniFile, QSettings::IniFormat))
{
}

Settings::~Settings() = default;

Language Settings::language() const
{
    const QString id = mSettings->value("language", "system").toString();
    if (id == QLatin1String("en"))
        return Language::English;
    if (id == QLatin1String("fr"))
        return Language::French;
    return Language::System;
}

void Settings::setLanguage(Language language)
{
    mSettings->setValue("language", languageId(language));
}

int Settings::autosaveSeconds() const
{
    return std::max(0, mSettings->value("autosave/seconds", kDefaultAutosaveSeconds).toInt());
}

void Settings::setAutosaveSeconds(int seconds)
{
    mSettings->setValue("autosave/seconds", std::max(0, seconds));
}

bool Settings::followCharacter() const { return mSettings->value("view/followCharacter", false).toBool(); }
void Settings::setFollowCharacter(bool on) { mSettings->setValue("view/followCharacter", on); }
bool Settings::playFromShotCamera() const { return mSettings->value("view/playFromShotCamera", true).toBool(); }
void Settings::setPlayFromShotCamera(bool on) { mSettings->setValue("view/playFromShotCamera", on); }

bool Settings::onionEnabled() const { return mSettings->value("onion/enabled", false).toBool(); }
void Settings::setOnionEnabled(bool enabled) { mSettings->setValue("onion/enabled", enabled); }
int Settings::onionBefore() const { return mSettings->value("onion/before", 1).toInt(); }
void Settings::setOnionBefore(int frames) { mSettings->setValue("onion/before", frames); }
int Settings::onionAfter() const { return mSettings->value("onion/after", 1).toInt(); }
void Settings::setOnionAfter(int frames) { mSettings->setValue("onion/after", frames); }
double Settings::onionOpacity() const { return mSettings->value("onion/opacity", 0.35).toDouble(); }
void Settings::setOnionOpacity(double opacity) { mSettings->setValue("onion/opacity", opacity); }

OnionSkinSettings Settings::onionSkin() const
{
    OnionSkinSettings s;
    s.enabled = onionEnabled();
    s.before = std::clamp(onionBefore(), 0, OnionSkinSettings::kMaxFrames);
    s.after = std::clamp(onionAfter(), 0, OnionSkinSettings::kMaxFrames);
    const double opacity = onionOpacity();
    s.opacity = std::isfinite(opacity) ? std::clamp(opacity, 0.0, 1.0) : s.opacity;
    return s;
}

QStringList Settings::recentFiles() const
{
    return mSettings->value("files/recent").toStringList();
}

void Settings::addRecentFile(const QString &path)
{
    const QString absolute = QDir::cleanPath(QDir(path).absolutePath());
    QStringList files = recentFiles();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    mSettings->setValue("files/recent", files);
}

void Settings::removeRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    files.removeAll(QDir::cleanPath(QDir(path).absolutePath()));
    mSettings->setValue("files/recent", files);
}

void Settings::clearRecentFiles() { mSettings->remove("files/recent"); }

// A folder that does not exist (deleted since, or no ~/Documents on this system) would make the
// file dialog open elsewhere with the folder's name typed in as the file name.
QString Settings::exportPreset(const QString &format) const
{
    const QString fallback = format == QLatin1String("glb") ? QStringLiteral("blender") : QStringLiteral("maya");
    return mSettings->value("export/preset/" + format, fallback).toString();
}

void Settings::setExportPreset(const QString &format, const QString &key)
{
    mSettings->setValue("export/preset/" + format, key);
}

QString Settings::lastFolder(const QString &kind) const
{
    const QString remembered = mSettings->value("folders/" + kind).toString();
    for (const QString &folder :
         {remembered, QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation), QDir::homePath()})
        if (!folder.isEmpty() && QFileInfo(folder).isDir())
            return folder;
    return QDir::rootPath();
}

void Settings::setLastFolder(const QString &kind, const QString &folder)
{
    mSettings->setValue("folders/" + kind, folder);
}

QByteArray Settings::windowGeometry() const { return mSettings->value("window/geometry").toByteArray(); }
void Settings::setWindowGeometry(const QByteArray &geometry) { mSettings->setValue("window/geometry", geometry); }
QByteArray Settings::windowState() const { return mSettings->value("window/state").toByteArray(); }
void Settings::setWindowState(const QByteArray &state) { mSettings->setValue("window/state", state); }

} // namespace linea
