#pragma once
// files/: autosave to a recovery file, and finding what a crashed session left behind.

#include <QDateTime>
#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QLockFile;
class QTimer;

namespace linea {

class Document;

/** Where recovery files live: <AppDataLocation>/recovery. */
QString defaultRecoveryDir();

/**
 * A recovery file that a session which did not exit cleanly left behind, and the project it
 * belongs to: a file by its full path, or an untitled project by the id its session gave it.
 */
struct RecoveryCandidate {
    QString recoveryFile; ///< the autosaved project
    QString originalPath; ///< the absolute path of the file the user was editing; "" when untitled
    QString untitledId;   ///< an untitled project's id ("" for a file, or when the record is unreadable)
    QDateTime saved;      ///< when it was autosaved
};

/**
 * The newest recovery file in dir whose session is gone (its lock is stale or missing).
 * Files of running sessions, this one included, are never offered.
 */
std::optional<RecoveryCandidate> findRecovery(const QString &dir);
/** The newest one for the file at `path` (compared as absolute, clean paths); never another file's. */
std::optional<RecoveryCandidate> findRecoveryFor(const QString &dir, const QString &path);
/** Removes a recovery file and its companion files. */
void discardRecovery(const RecoveryCandidate &candidate);

/**
 * Writes the document, when it has unsaved changes, to <dir>/recovery-<pid>.linea every
 * interval — never to the user's file — and beside it what it belongs to (recovery-<pid>.path):
 * the document's full path, or "untitled:<id>" for an untitled one, the id new with each new
 * untitled project. The project is written as it is (a relative character path stays relative
 * to the original file's folder). A lock file marks the session as alive; finish() (a clean
 * exit) removes the recovery file, so only a crash leaves one to offer.
 */
class Autosave : public QObject
{
    Q_OBJECT

public:
    Autosave(Document *document, const QString &dir, QObject *parent = nullptr);
    ~Autosave() override;

    /** 0 turns the timer off. */
    void setIntervalSeconds(int seconds);
    int intervalSeconds() const;
    /** Writes now if the document changed since the last write; false on a failed write. */
    bool writeNow();
    /** Drops the recovery file (after a save, or with nothing left to recover). */
    void removeRecoveryFile();
    /** The clean exit: removes the recovery file and the session's lock. */
    void finish();

    QString recoveryFile() const { return mRecoveryFile; }
    QString lastError() const { return mLastError; }
    /** The id of the untitled project being edited ("" while it has a file). */
    QString untitledId() const { return mUntitledId; }

private:
    Document *mDocument;
    QString mDir;
    QString mRecoveryFile;
    QString mLastError;
    QString mUntitledId;
    std::unique_ptr<QLockFile> mLock;
    QTimer *mTimer;
    bool mDirty = false; ///< changed since the last write
};

} // namespace linea
