#include "canvas/referenceimage.h"

#include "view/shotcamera.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace linea {

const ReferenceImage *referenceImageFor(const Project &project, int frame)
{
    const ReferenceImage *whole = nullptr;
    for (const ReferenceImage &image : project.referenceImages) {
        if (image.frame && *image.frame == frame)
            return &image;
        if (!image.frame && !whole)
            whole = &image;
    }
    return whole;
}

QString resolveReferencePath(const std::string &path, const QString &projectFilePath)
{
    const QString p = QString::fromStdString(path);
    if (QFileInfo(p).isAbsolute() || projectFilePath.isEmpty())
        return QFileInfo(p).absoluteFilePath();
    return QFileInfo(projectFilePath).absoluteDir().absoluteFilePath(p);
}

QRectF fitImageRect(const QSizeF &image, const QSizeF &viewport)
{
    if (image.isEmpty() || viewport.isEmpty())
        return {};
    const double scale = std::min(viewport.width() / image.width(), viewport.height() / image.height());
    const QSizeF size = image * scale;
    return {(viewport.width() - size.width()) / 2, (viewport.height() - size.height()) / 2, size.width(),
            size.height()};
}

QRectF referenceFrame(const Project &project, const Camera &camera, const Viewport &viewport)
{
    if (!project.shotCamera)
        return {0, 0, viewport.width, viewport.height};
    const std::optional<PixelRect> frame = shotFrameInView(*project.shotCamera, camera, viewport);
    if (!frame)
        return {};
    return {frame->topLeft.x(), frame->topLeft.y(), frame->size.x(), frame->size.y()};
}

} // namespace linea
