#include "imageanalysis.h"

#include "skeleton/skinning.h"

#include <algorithm>
#include <limits>

namespace linea::test {

bool isWood(QRgb pixel)
{
    const int r = qRed(pixel), g = qGreen(pixel), b = qBlue(pixel);
    return r > b + 28 && r >= g && g > b && r > 50;
}

Silhouette woodSilhouette(const QImage &image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    Silhouette s;
    int x0 = img.width(), y0 = img.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < img.height(); ++y) {
        const auto *line = reinterpret_cast<const QRgb *>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            if (!isWood(line[x]))
                continue;
            ++s.count;
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    }
    if (s.count > 0)
        s.bounds = QRect(QPoint(x0, y0), QPoint(x1, y1));
    return s;
}

QRectF projectedBounds(const Character &character, const Pose &pose, const Camera &camera,
                       const Viewport &viewport)
{
    const auto skinning = skinningTransforms(character.skeleton, pose);
    const Projector projector(camera, viewport);
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const SkinnedMesh &mesh : character.meshes)
        for (const Vec3f &p : skinPositions(mesh, skinning)) {
            const Vec2 px = projector.project(p.cast<double>());
            x0 = std::min(x0, px.x()), x1 = std::max(x1, px.x());
            y0 = std::min(y0, px.y()), y1 = std::max(y1, px.y());
        }
    return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

} // namespace linea::test
