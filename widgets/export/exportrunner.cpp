#include "exportrunner.h"

#include "coremessages.h"
#include "document.h"
#include "export/exportdialog.h"
#include "settings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>

namespace linea {

namespace {
const char *kExportFolderKey = "export";

// Beside the project and named after it (the dialog then gives it the chosen format's suffix);
// an untitled project goes where the last export went.
QString suggestedExportPath(const Document &document, const Settings &settings)
{
    if (!document.filePath().isEmpty()) {
        const QFileInfo project(document.filePath());
        return project.absoluteDir().absoluteFilePath(project.completeBaseName() + QStringLiteral(".bvh"));
    }
    return QDir(settings.lastFolder(kExportFolderKey)).absoluteFilePath(QStringLiteral("animation.bvh"));
}
} // namespace

bool runExport(const Document &document, const ExportRequest &request, QWidget *parent,
               const ExportMessageFn &report)
{
    const auto tell = [&](const QString &message) {
        if (report)
            report(message);
        else
            QMessageBox::warning(parent, QCoreApplication::translate("linea::ExportDialog", "Export Failed"),
                                 message);
    };
    if (!document.character()) {
        tell(QCoreApplication::translate("linea::ExportDialog", "There is no character to export."));
        return false;
    }
    QProgressDialog progress(QCoreApplication::translate("linea::ExportDialog", "Exporting %1…")
                                 .arg(QFileInfo(request.path).fileName()),
                             QCoreApplication::translate("linea::ExportDialog", "Cancel"), 0, 1000, parent);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(400); // short exports finish before it would flash up
    bool cancelled = false;
    const Status s = exportAnimation(document.project(), *document.character(), request, [&](double f) {
        progress.setValue(static_cast<int>(f * 1000));
        QCoreApplication::processEvents();
        cancelled = progress.wasCanceled();
        return !cancelled;
    });
    progress.reset();
    if (!s && !cancelled)
        tell(coreMessage(s.message()));
    return s.ok();
}

bool exportWithDialog(const Document &document, Settings &settings, QWidget *parent)
{
    const Project &project = document.project();
    ExportDialog dialog(project.length, project.fps, suggestedExportPath(document, settings), parent);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    const ExportRequest request = dialog.request();
    settings.setLastFolder(kExportFolderKey, QFileInfo(request.path).absolutePath());
    return runExport(document, request, parent);
}

} // namespace linea
