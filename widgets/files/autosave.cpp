#include "autosave.h"

#include "coremessages.h"
#include "document.h"
#include "files/projectfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

namespace linea {

namespace {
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

QString readOriginalPath(const QString &recoveryFile)
{
    QFile file(companion(recoveryFile, ".path"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(file.readAll()).trimmed();
}
} // namespace

QString defaultRecoveryDir()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

std::optional<RecoveryCandidate> findRecovery(const QString &dir)
{
    std::optional<RecoveryCandidate> best;
    const QFileInfoList files =
        QDir(dir).entryInfoList({QStringLiteral("recovery-*.linea")}, QDir::Files, QDir::Time);
    for (const QFileInfo &info : files) {
        if (!sessionIsGone(info.absoluteFilePath()))
            continue;
        if (!best || info.lastModified() > best->saved)
            best = RecoveryCandidate{info.absoluteFilePath(), readOriginalPath(info.absoluteFilePath()),
                                     info.lastModified()};
    }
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
    connect(document, &Document::projectReset, this, [this] { mDirty = true; });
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
    // A relative character path is made absolute: the recovery file lives in another folder.
    Project project = mDocument->project();
    const QString folder = projectFolder(mDocument->filePath());
    if (!folder.isEmpty() && project.character.rfind("builtin:", 0) != 0)
        project.character = QDir(folder).absoluteFilePath(QString::fromStdString(project.character)).toStdString();
    if (Status s = writeProjectFile(std::move(project), mRecoveryFile, QString()); !s) {
        mLastError = coreMessage(s.message());
        return false;
    }
    QSaveFile pathFile(companion(mRecoveryFile, ".path"));
    if (pathFile.open(QIODevice::WriteOnly)) {
        pathFile.write(mDocument->filePath().toUtf8());
        pathFile.commit();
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
