#include "exportrunner.h"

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

QString suggestedExportPath(const Document &document, const Settings &settings)
{
    const QString name = document.filePath().isEmpty() ? QStringLiteral("animation")
                                                       : QFileInfo(document.filePath()).completeBaseName();
    return QDir(settings.lastFolder(kExportFolderKey)).absoluteFilePath(name + QStringLiteral(".bvh"));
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
        tell(QString::fromStdString(s.message()));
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
