#pragma once
// export/: running an export with a cancellable progress dialog.

#include "export/exportjob.h"

#include <functional>
#include <optional>

class QWidget;

namespace linea {

class Document;
class Settings;

/** Shows messages to the user; tests replace it to read them without a modal box. */
using ExportMessageFn = std::function<void(const QString &message)>;

/**
 * Exports the document with a QProgressDialog (Cancel stops it; nothing is written then).
 * Errors are shown through `report` (a message box when empty). Never changes the document.
 * Returns what was written (frames, units, renamed joints), or nullopt.
 */
std::optional<ExportSummary> runExport(const Document &document, const ExportRequest &request,
                                       QWidget *parent, const ExportMessageFn &report = {});

/** "The BVH file names 2 joints differently: …", or empty when no joint was renamed. */
QString renamesMessage(const ExportSummary &summary);

/** "Exported walk.bvh: 48 frames at 24 fps, 1 unit = 1 cm": what an export wrote, for the status bar. */
QString exportedMessage(const QString &path, const ExportSummary &summary, double fps,
                        const QString &unitText);

/**
 * The Export Animation dialog, then runExport; remembers the folder and the preset in settings
 * and tells which joints the file renames. After a successful export `done` gets
 * exportedMessage's line (the main window shows it in its status bar).
 */
bool exportWithDialog(const Document &document, Settings &settings, QWidget *parent,
                      const ExportMessageFn &done = {});

} // namespace linea
