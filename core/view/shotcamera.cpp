#include "view/shotcamera.h"

#include "view/orbitcamera.h"

namespace linea {

ShotCamera shotFromView(const Camera &camera, const Viewport &viewport)
{
    return {camera, viewport};
}

bool isShotView(const ShotCamera &shot, const Camera &camera)
{
    return sameCamera(shot.camera, camera);
}

std::optional<PixelRect> shotFrameInView(const ShotCamera &shot, const Camera &camera,
                                         const Viewport &viewport)
{
    if (!isShotView(shot, camera) || !(shot.viewport.height > 0) || !(viewport.height > 0))
        return std::nullopt;
    const double scale = viewport.height / shot.viewport.height;
    const Vec2 size = scale * Vec2(shot.viewport.width, shot.viewport.height);
    const Vec2 centre(viewport.width / 2, viewport.height / 2);
    return PixelRect{centre - size / 2, size};
}

std::vector<Vec2> liftedStrokePixels(const Stroke &stroke, std::span<const Vec2> points, const Vec3 &anchor,
                                     const Camera &camera, const Viewport &viewport)
{
    const ViewFrame from = viewFrame(stroke.camera);
    double depth = (anchor - stroke.camera.eye).dot(from.forward);
    if (!(depth > 0)) // the anchor behind the stroke's camera: its look-at target's plane instead
        depth = (stroke.camera.target - stroke.camera.eye).dot(from.forward);
    if (!(depth > 0))
        return {};
    const Projector drawn(stroke.camera, stroke.viewport), to(camera, viewport);
    std::vector<Vec2> out;
    out.reserve(points.size());
    for (const Vec2 &p : points) {
        // The inverse of the projection (conventions.md) at camera-space depth `depth`.
        const double x = (p.x() - drawn.cx) / drawn.sx, y = -(p.y() - drawn.cy) / drawn.sy;
        const Vec3 world = stroke.camera.eye + depth * (from.forward + x * from.right + y * from.up);
        if (toCameraSpace(camera, to.frame, world).z() <= Projector::kMinDepth)
            continue; // behind the shot's eye: no pixel
        out.push_back(to.project(world));
    }
    return out;
}

} // namespace linea
