#include "recovery.h"

#include "coremessages.h"
#include "files/filecontroller.h"
#include "files/projectfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace linea {

namespace {
bool askWithMessageBox(QWidget *parent, const RecoveryCandidate &candidate)
{
    QMessageBox box(QMessageBox::Question, FileController::tr("Recover Unsaved Work"), recoveryQuestion(candidate),
                    QMessageBox::NoButton, parent);
    box.setInformativeText(FileController::tr("Recover them? If you discard them they are lost."));
    QPushButton *recover = box.addButton(FileController::tr("&Recover"), QMessageBox::AcceptRole);
    box.addButton(FileController::tr("&Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover;
}
} // namespace

QString recoveryQuestion(const RecoveryCandidate &candidate)
{
    const QString what = candidate.originalPath.isEmpty() ? FileController::tr("an untitled project")
                                                          : QDir::toNativeSeparators(candidate.originalPath);
    return FileController::tr("Linea did not close normally. Changes to %1 were autosaved on %2.")
        .arg(what, QLocale().toString(candidate.saved, QLocale::ShortFormat));
}

bool offerRecovery(FileController &files, const QString &dir, const RecoveryPrompt &ask, const QString &path)
{
    const auto candidate = path.isEmpty() ? findRecovery(dir) : findRecoveryFor(dir, path);
    if (!candidate)
        return false;
    const bool wanted = ask ? ask(*candidate) : askWithMessageBox(files.window(), *candidate);
    if (!wanted) {
        discardRecovery(*candidate);
        return false;
    }
    // A relative character path is relative to the original file's folder, as in that file.
    auto loaded = readProjectFile(candidate->recoveryFile, projectFolder(candidate->originalPath));
    if (!loaded) {
        files.reportError(coreMessage(loaded.message()));
        QFile::rename(candidate->recoveryFile, candidate->recoveryFile + QStringLiteral(".unreadable"));
        return false;
    }
    files.adopt(std::move(*loaded), candidate->originalPath, true);
    discardRecovery(*candidate);
    return true;
}

} // namespace linea
