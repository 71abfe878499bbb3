#pragma once
// Which reference image the canvas shows on a frame, and where its file is.

#include "project/project.h"

#include <QRectF>
#include <QSizeF>
#include <QString>

namespace linea {

/** The image for frame: one scoped to that frame wins over a whole-sequence one; else nullptr. */
const ReferenceImage *referenceImageFor(const Project &project, int frame);

/** The image's file: absolute as is, else relative to the project file's folder (or the cwd). */
QString resolveReferencePath(const std::string &path, const QString &projectFilePath);

/** The image fitted inside the viewport, centred, aspect kept (widget pixels). */
QRectF fitImageRect(const QSizeF &image, const QSizeF &viewport);

} // namespace linea
