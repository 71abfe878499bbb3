#include "autosave.h"

#include "coremessages.h"
#include "document.h"
#include "project/projectio.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>
#include <QUuid>

#include <algorithm>
#include <vector>

namespace linea {

namespace {
/** A recovery record holds one path: PATH_MAX is 4096 bytes. */
constexpr qint64 kMaxRecordBytes = 8192;

QString companion(const QString &recoveryFile, const char *suffix)
{
    QString base = recoveryFile;
    base.chop(int(qstrlen(".linea")));
    return base + QLatin1String(suffix);
}

/** True when no live process holds the session lock of this recovery file. */
bool sessionIsGone(const QString &recoveryFile)
{
    QLockFile lock(companion(recoveryFile, ".lock"));
    lock.setStaleLockTime(0); // a live session holds its lock for hours; only a dead pid is stale
    if (!lock.tryLock(0))
        return false;
    lock.unlock();
    return true;
}

constexpr auto kUntitledPrefix = "untitled:";

/**
 * Whom the recovery file belongs to, from its record. A record that is missing, longer than
 * any path or otherwise unreadable ties it to no file: it is offered as untitled, so that its
 * work can only go where the user then saves it.
 */
void readOwner(RecoveryCandidate &candidate)
{
    QFile file(companion(candidate.recoveryFile, ".path"));
    if (!file.open(QIODevice::ReadOnly))
        return;
    const QByteArray record = file.read(kMaxRecordBytes + 1);
    if (record.size() > kMaxRecordBytes)
        return;
    const QString owner = QString::fromUtf8(record).trimmed();
    if (owner.startsWith(QLatin1String(kUntitledPrefix)))
        candidate.untitledId = owner.mid(int(qstrlen(kUntitledPrefix)));
    else if (QFileInfo(owner).isAbsolute())
        candidate.originalPath = QDir::cleanPath(owner);
}

QString absoluteClean(const QString &path)
{
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

std::vector<RecoveryCandidate> gone(const QString &dir)
{
    std::vector<RecoveryCandidate> found;
    const QFileInfoList files =
        QDir(dir).entryInfoList({QStringLiteral("recovery-*.linea")}, QDir::Files, QDir::Time);
    for (const QFileInfo &info : files) {
        if (!sessionIsGone(info.absoluteFilePath()))
            continue;
        RecoveryCandidate c{info.absoluteFilePath(), {}, {}, info.lastModified()};
        readOwner(c);
        found.push_back(c);
    }
    return found; // newest first
}
} // namespace

QString defaultRecoveryDir()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

std::optional<RecoveryCandidate> findRecovery(const QString &dir)
{
    const auto candidates = gone(dir);
    if (candidates.empty())
        return std::nullopt;
    return *std::max_element(candidates.begin(), candidates.end(),
                             [](const auto &a, const auto &b) { return a.saved < b.saved; });
}

std::optional<RecoveryCandidate> findRecoveryFor(const QString &dir, const QString &path)
{
    std::optional<RecoveryCandidate> best;
    const QString wanted = absoluteClean(path);
    for (const RecoveryCandidate &c : gone(dir))
        if (c.originalPath == wanted && (!best || c.saved > best->saved))
            best = c;
    return best;
}

void discardRecovery(const RecoveryCandidate &candidate)
{
    QFile::remove(candidate.recoveryFile);
    QFile::remove(companion(candidate.recoveryFile, ".path"));
}

Autosave::Autosave(Document *document, const QString &dir, QObject *parent)
    : QObject(parent), mDocument(document), mDir(dir), mTimer(new QTimer(this))
{
    QDir().mkpath(dir);
    const QString pid = QString::number(QCoreApplication::applicationPid());
    mRecoveryFile = QDir(dir).absoluteFilePath(QStringLiteral("recovery-%1.linea").arg(pid));
    mLock = std::make_unique<QLockFile>(companion(mRecoveryFile, ".lock"));
    mLock->setStaleLockTime(0);
    mLock->tryLock(0);
    connect(document->undoStack(), &QUndoStack::indexChanged, this, [this] { mDirty = true; });
    connect(document, &Document::projectReset, this, [this] {
        // Another project: the last one's autosave goes (the user saved or discarded its
        // changes), so that its work is never on disk under the new one's record.
        removeRecoveryFile();
        mDirty = true;
        // Each new untitled project is another project: its autosave must not pass for the last one's.
        mUntitledId = mDocument->filePath().isEmpty() ? QUuid::createUuid().toString(QUuid::WithoutBraces) : QString();
    });
    if (document->filePath().isEmpty())
        mUntitledId = QUuid::createUuid().toString(QUuid::WithoutBraces);
    connect(document->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean)
            removeRecoveryFile(); // saved: the user's file holds everything
    });
    connect(mTimer, &QTimer::timeout, this, &Autosave::writeNow);
}

Autosave::~Autosave() = default; // the lock goes; a recovery file stays, as after a crash

void Autosave::setIntervalSeconds(int seconds)
{
    if (seconds <= 0) {
        mTimer->stop();
        return;
    }
    mTimer->start(seconds * 1000);
}

int Autosave::intervalSeconds() const
{
    return mTimer->isActive() ? mTimer->interval() / 1000 : 0;
}

bool Autosave::writeNow()
{
    if (!mDirty || mDocument->undoStack()->isClean())
        return true;
    // The record first: a recovery file is never on disk with another project's record.
    const QString path = mDocument->filePath();
    if (path.isEmpty() && mUntitledId.isEmpty()) // a document saved, then made untitled again
        mUntitledId = QUuid::createUuid().toString(QUuid::WithoutBraces);
    const QString owner = path.isEmpty() ? QLatin1String(kUntitledPrefix) + mUntitledId : absoluteClean(path);
    QSaveFile record(companion(mRecoveryFile, ".path"));
    if (!record.open(QIODevice::WriteOnly) || record.write(owner.toUtf8()) < 0 || !record.commit()) {
        mLastError = record.errorString();
        return false;
    }
    // As it is: recovery reads a relative character path from the original file's folder.
    if (Status s = saveProject(mDocument->project(), mRecoveryFile.toStdString()); !s) {
        mLastError = coreMessage(s.message());
        return false;
    }
    mDirty = false;
    mLastError.clear();
    return true;
}

void Autosave::removeRecoveryFile()
{
    QFile::remove(mRecoveryFile);
    QFile::remove(companion(mRecoveryFile, ".path"));
    mDirty = !mDocument->undoStack()->isClean();
}

void Autosave::finish()
{
    mTimer->stop();
    removeRecoveryFile();
    mLock->unlock();
}

} // namespace linea
