#include "canvas/referenceimage.h"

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

} // namespace linea
