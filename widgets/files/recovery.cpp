#include "recovery.h"

#include "coremessages.h"
#include "files/filecontroller.h"
#include "files/projectfile.h"

#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace linea {

namespace {
bool askWithMessageBox(QWidget *parent, const RecoveryCandidate &candidate)
{
    const QString name = candidate.originalPath.isEmpty() ? FileController::tr("an untitled project")
                                                          : QFileInfo(candidate.originalPath).fileName();
    QMessageBox box(QMessageBox::Question, FileController::tr("Recover Unsaved Work"),
                    FileController::tr("Linea did not close normally. Changes to %1 were autosaved on %2.")
                        .arg(name, QLocale().toString(candidate.saved, QLocale::ShortFormat)),
                    QMessageBox::NoButton, parent);
    box.setInformativeText(FileController::tr("Recover them? If you discard them they are lost."));
    QPushButton *recover = box.addButton(FileController::tr("&Recover"), QMessageBox::AcceptRole);
    box.addButton(FileController::tr("&Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover;
}
} // namespace

bool offerRecovery(FileController &files, const QString &dir, const RecoveryPrompt &ask)
{
    const auto candidate = findRecovery(dir);
    if (!candidate)
        return false;
    const bool wanted = ask ? ask(*candidate) : askWithMessageBox(files.window(), *candidate);
    if (!wanted) {
        discardRecovery(*candidate);
        return false;
    }
    // Relative character paths in the recovery file were made absolute when it was written.
    auto loaded = readProjectFile(candidate->recoveryFile);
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
