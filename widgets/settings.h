#pragma once
// The application's persistent settings (QSettings) behind typed getters and setters.

#include "view/onionskin.h"

#include <QString>
#include <QStringList>

#include <memory>

class QSettings;

namespace linea {

/** The UI language: follow the system locale, or force one. */
enum class Language { System, English, French };

/**
 * Typed access to QSettings so keys and defaults live in one place. The default constructor
 * uses the application's settings; tests pass an .ini file of their own.
 */
class Settings
{
public:
    Settings();
    explicit Settings(const QString &iniFile);
    ~Settings();

    Language language() const;
    void setLanguage(Language language);

    /** Seconds between autosaves; 0 turns autosave off. */
    int autosaveSeconds() const;
    void setAutosaveSeconds(int seconds);

    /** The onion-skin defaults the canvas starts with; out-of-range values (a hand-edited file) are clamped. */
    OnionSkinSettings onionSkin() const;
    // The same, one value each ("onion/..." keys), for the preferences dialog.
    bool onionEnabled() const;
    void setOnionEnabled(bool enabled);
    int onionBefore() const;
    void setOnionBefore(int frames);
    int onionAfter() const;
    void setOnionAfter(int frames);
    double onionOpacity() const;
    void setOnionOpacity(double opacity);

    /** View > Follow Character: the view follows the character's root while playing (off by default). */
    bool followCharacter() const;
    void setFollowCharacter(bool on);

    /** View > Play From Shot Camera: starting playback moves the view to the shot camera (on by default). */
    bool playFromShotCamera() const;
    void setPlayFromShotCamera(bool on);

    /** Most recent first, at most kMaxRecentFiles. */
    QStringList recentFiles() const;
    void addRecentFile(const QString &path);
    void removeRecentFile(const QString &path);
    void clearRecentFiles();

    /** The folder last used for a kind of file ("project", "character", "export"). */
    QString lastFolder(const QString &kind) const;
    void setLastFolder(const QString &kind, const QString &folder);

    /** The export dialog's last preset ("maya", "blender", "source"; core's presetKey). */
    /** The export preset last used for a format ("bvh", "fbx", "glb"); "maya" for BVH and FBX at first, "blender" for glTF. */
    QString exportPreset(const QString &format) const;
    void setExportPreset(const QString &format, const QString &key);

    QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray &geometry);
    QByteArray windowState() const;
    void setWindowState(const QByteArray &state);

    static constexpr int kMaxRecentFiles = 10;
    static constexpr int kDefaultAutosaveSeconds = 60;

private:
    std::unique_ptr<QSettings> mSettings;
};

} // namespace linea
