#include "exportrunner.h"

#include "coremessages.h"
#include "document.h"
#include "export/exportdialog.h"
#include "settings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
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

std::optional<ExportSummary> runExport(const Document &document, const ExportRequest &request,
                                       QWidget *parent, const ExportMessageFn &report)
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
        return std::nullopt;
    }
    QProgressDialog progress(QCoreApplication::translate("linea::ExportDialog", "Exporting %1…")
                                 .arg(QFileInfo(request.path).fileName()),
                             QCoreApplication::translate("linea::ExportDialog", "Cancel"), 0, 1000, parent);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(400); // short exports finish before it would flash up
    bool cancelled = false;
    const auto s = exportAnimation(document.project(), *document.character(), request, [&](double f) {
        progress.setValue(static_cast<int>(f * 1000));
        QCoreApplication::processEvents();
        cancelled = progress.wasCanceled();
        return !cancelled;
    });
    progress.reset();
    if (!s) {
        if (!cancelled)
            tell(coreMessage(s.message()));
        return std::nullopt;
    }
    return *s;
}

QString renamesMessage(const ExportSummary &summary)
{
    if (summary.renames.empty())
        return {};
    QStringList lines;
    for (const JointRename &r : summary.renames)
        lines << QStringLiteral("%1 → %2").arg(QString::fromStdString(r.from), QString::fromStdString(r.to));
    constexpr int kShown = 12;
    const int more = static_cast<int>(lines.size()) - kShown;
    if (more > 0) {
        lines = lines.mid(0, kShown);
        lines << QCoreApplication::translate("linea::ExportDialog", "… and %n more", nullptr, more);
    }
    const int count = int(summary.renames.size());
    const QString intro = QCoreApplication::translate(
        "linea::ExportDialog",
        "BVH readers (Maya's among them) take joint names of letters, digits and _ only, so the file names "
        "%n joint(s) differently:",
        nullptr, count);
    return intro + QLatin1Char('\n') + lines.join(QLatin1Char('\n'));
}

QString exportedMessage(const QString &path, const ExportSummary &summary, double fps,
                        const QString &unitText)
{
    return QCoreApplication::translate("linea::ExportDialog", "Exported %1: %n frame(s) at %2 fps, %3",
                                       nullptr, summary.frames)
        .arg(QFileInfo(path).fileName(), QLocale().toString(fps, 'g', 6), unitText);
}

bool exportWithDialog(const Document &document, Settings &settings, QWidget *parent,
                      const ExportMessageFn &done)
{
    const Project &project = document.project();
    ExportDialog dialog(project.length, project.fps, suggestedExportPath(document, settings), parent);
    if (document.character())
        dialog.setCharacter(*document.character());
    for (ExportFormat format : {ExportFormat::Bvh, ExportFormat::Fbx, ExportFormat::Glb}) {
        const QString key = QString::fromLatin1(exportExtension(format));
        dialog.setPresetFor(format, presetFromKey(settings.exportPreset(key).toStdString())
                                        .value_or(format == ExportFormat::Glb ? ExportPreset::Blender
                                                                              : ExportPreset::MayaMotionBuilder));
    }
    if (dialog.exec() != QDialog::Accepted)
        return false;
    const ExportRequest request = dialog.request();
    settings.setLastFolder(kExportFolderKey, QFileInfo(request.path).absolutePath());
    settings.setExportPreset(QString::fromLatin1(exportExtension(request.format)),
                             QString::fromLatin1(presetKey(dialog.preset())));
    const auto summary = runExport(document, request, parent);
    if (summary && done)
        done(exportedMessage(request.path, *summary, request.fps, dialog.unitText()));
    if (summary && !summary->renames.empty())
        QMessageBox::information(parent, QCoreApplication::translate("linea::ExportDialog", "Joints Renamed"),
                                 renamesMessage(*summary));
    return summary.has_value();
}

} // namespace linea
