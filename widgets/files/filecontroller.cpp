#include "filecontroller.h"

#include "coremessages.h"
#include "dialogs/importprogress.h"
#include "document.h"
#include "settings.h"

#include <QFileDialog>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QUndoStack>

namespace linea {

namespace {
const char *kProjectFolderKey = "project";
/// Where the last project was saved: Save As starts there, not where one was opened (an example).
const char *kSavedFolderKey = "saved";
} // namespace

FileController::FileController(Document *document, Settings *settings, QWidget *window)
    : QObject(window), mDocument(document), mSettings(settings), mWindow(window)
{
}

QString FileController::displayName() const
{
    const QString path = mDocument->filePath();
    return path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
}

bool FileController::isModified() const
{
    return !mDocument->undoStack()->isClean();
}

bool FileController::maybeSave()
{
    if (!isModified())
        return true;
    switch (askToSave()) {
    case SaveChoice::Save: return save();
    case SaveChoice::Discard: return true;
    case SaveChoice::Cancel: break;
    }
    return false;
}

bool FileController::newProject()
{
    if (!maybeSave())
        return false;
    Project project;
    project.character = kMannequinSpec;
    adopt(LoadedProject{std::move(project), makeMannequin()}, QString(), false);
    return true;
}

bool FileController::closeProject()
{
    return newProject();
}

bool FileController::open()
{
    // Ask first (issue 28, item 16): a question after the file was picked reads as about that file.
    if (!maybeSave())
        return false;
    const QString path = chooseFile(false);
    return !path.isEmpty() && load(path, false);
}

bool FileController::openFile(const QString &path)
{
    return load(path, true);
}

bool FileController::load(const QString &path, bool ask)
{
    // Read first: a bad file never costs the current document. A rig that takes time to import
    // shows progress and can be cancelled (then nothing happens).
    const QString label = tr("Opening %1…").arg(QFileInfo(path).fileName());
    auto read = runWithProgress<LoadedProject>(mWindow, label, [&path](const std::atomic<bool> &cancel) {
        return readProjectFile(path, {}, &cancel);
    });
    if (!read)
        return false;
    Expected<LoadedProject> &loaded = *read;
    if (!loaded) {
        reportError(coreMessage(loaded.message()));
        return false;
    }
    if (ask && !maybeSave())
        return false;
    adopt(std::move(*loaded), path, false);
    return true;
}

bool FileController::save()
{
    if (mDocument->filePath().isEmpty())
        return saveAs();
    return saveTo(mDocument->filePath());
}

bool FileController::saveAs()
{
    QString path = chooseFile(true);
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".linea");
    return saveTo(path);
}

bool FileController::saveTo(const QString &path)
{
    const QString fromDir = projectFolder(mDocument->filePath());
    if (Status s = writeProjectFile(mDocument->project(), path, fromDir); !s) {
        reportError(coreMessage(s.message())); // the document stays modified
        return false;
    }
    // The saved file's relative character path is relative to its own folder from now on.
    mDocument->markSaved(QFileInfo(path).absoluteFilePath(),
                         rebaseCharacterSpec(mDocument->project().character, fromDir, projectFolder(path)));
    mSettings->addRecentFile(path);
    mSettings->setLastFolder(kProjectFolderKey, QFileInfo(path).absolutePath());
    mSettings->setLastFolder(kSavedFolderKey, QFileInfo(path).absolutePath());
    emit recentFilesChanged();
    emit saved();
    return true;
}

void FileController::adopt(LoadedProject loaded, const QString &filePath, bool modified)
{
    const QString absolute = filePath.isEmpty() ? QString() : QFileInfo(filePath).absoluteFilePath();
    mDocument->resetProject(std::move(loaded.project), std::move(loaded.character), absolute);
    if (modified)
        mDocument->undoStack()->resetClean(); // no undo step returns it to the saved state
    if (!absolute.isEmpty() && !modified) {
        mSettings->addRecentFile(absolute);
        mSettings->setLastFolder(kProjectFolderKey, QFileInfo(absolute).absolutePath());
        emit recentFilesChanged();
    }
}

void FileController::reportError(const QString &message) const
{
    if (mReportError)
        mReportError(message);
    else
        QMessageBox::warning(mWindow, tr("Linea"), message);
}

FileController::SaveChoice FileController::askToSave() const
{
    if (mPrompt)
        return mPrompt();
    const auto answer = QMessageBox::warning(
        mWindow, tr("Unsaved Changes"),
        tr("%1 has unsaved changes. Do you want to save them?").arg(displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return SaveChoice::Save;
    return answer == QMessageBox::Discard ? SaveChoice::Discard : SaveChoice::Cancel;
}

QString FileController::saveSuggestion() const
{
    // The folder of the last saved project, else the user's documents (Settings::lastFolder), never
    // the folder a project was opened from: the examples' (issue 28, item 15). The file's own name.
    const QString name = mDocument->filePath().isEmpty() ? tr("untitled.linea")
                                                         : QFileInfo(mDocument->filePath()).fileName();
    return QDir(mSettings->lastFolder(kSavedFolderKey)).filePath(name);
}

QString FileController::chooseFile(bool forSave) const
{
    if (mChooseFile)
        return mChooseFile(forSave);
    const QString filter = tr("Linea projects (*.linea)");
    const QString folder = mSettings->lastFolder(kProjectFolderKey);
    if (forSave)
        return QFileDialog::getSaveFileName(mWindow, tr("Save Project"), saveSuggestion(), filter);
    return QFileDialog::getOpenFileName(mWindow, tr("Open Project"), folder, filter);
}

} // namespace linea
