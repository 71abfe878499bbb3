#pragma once
// Which reference image the canvas shows on a frame, and where its file is.

#include "math/camera.h"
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

/**
 * Where a view fits the reference image (widget pixels). Without a shot camera, the whole view.
 * With one the image belongs to it: it is fitted into the shot's frame (its view size when it was
 * set), and only a view that is the shot camera shows it, so a photo stays on what it shows as
 * the window resizes; any other view gets an empty rectangle (no image).
 */
QRectF referenceFrame(const Project &project, const Camera &camera, const Viewport &viewport);

} // namespace linea
