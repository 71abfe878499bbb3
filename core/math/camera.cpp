#include "math/camera.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {
constexpr double kPi = 3.14159265358979323846;
double tanHalfFov(const Camera &camera) { return std::tan(camera.fovDeg * kPi / 360.0); }
} // namespace

ViewFrame viewFrame(const Camera &camera)
{
    ViewFrame frame;
    frame.forward = (camera.target - camera.eye).normalized();
    Vec3 right = frame.forward.cross(camera.up);
    if (right.squaredNorm() < 1e-24) // up parallel to forward: pick any perpendicular
        right = frame.forward.unitOrthogonal();
    frame.right = right.normalized();
    frame.up = frame.right.cross(frame.forward);
    return frame;
}

Vec3 toCameraSpace(const Camera &camera, const ViewFrame &frame, const Vec3 &p)
{
    const Vec3 d = p - camera.eye;
    return {d.dot(frame.right), d.dot(frame.up), d.dot(frame.forward)};
}

Projector::Projector(const Camera &camera, const Viewport &viewport)
    : eye(camera.eye), frame(viewFrame(camera))
{
    const double t = tanHalfFov(camera);
    // px = (x / (z t aspect) + 1) / 2 * w  ->  cx + x/z * w / (2 t aspect)
    sx = viewport.width / (2.0 * t * viewport.aspect());
    sy = viewport.height / (2.0 * t);
    cx = viewport.width / 2.0;
    cy = viewport.height / 2.0;
}

Vec2 Projector::project(const Vec3 &p) const
{
    const Vec3 d = p - eye;
    const double z = std::max(d.dot(frame.forward), kMinDepth);
    return {cx + sx * d.dot(frame.right) / z, cy - sy * d.dot(frame.up) / z};
}

Eigen::Matrix<double, 2, 3> Projector::jacobian(const Vec3 &p) const
{
    const Vec3 d = p - eye;
    const double z = std::max(d.dot(frame.forward), kMinDepth);
    const double x = d.dot(frame.right), y = d.dot(frame.up);
    Eigen::Matrix<double, 2, 3> j;
    j.row(0) = sx * (frame.right.transpose() / z - x / (z * z) * frame.forward.transpose());
    j.row(1) = -sy * (frame.up.transpose() / z - y / (z * z) * frame.forward.transpose());
    return j;
}

Vec2 projectToPixels(const Camera &camera, const Viewport &viewport, const Vec3 &p)
{
    return Projector(camera, viewport).project(p);
}

Ray pixelRay(const Camera &camera, const Viewport &viewport, const Vec2 &pixel)
{
    const Projector pr(camera, viewport);
    const double x = (pixel.x() - pr.cx) / pr.sx;
    const double y = -(pixel.y() - pr.cy) / pr.sy;
    const Vec3 dir = (pr.frame.forward + x * pr.frame.right + y * pr.frame.up).normalized();
    return {camera.eye, dir};
}

Vec3 viewingPlaneAxis(const Camera &camera)
{
    const Vec3 f = viewFrame(camera).forward;
    const Vec3 flat(f.x(), 0.0, f.z());
    const double sinFromVertical = flat.norm();
    if (sinFromVertical < std::sin(kNearVerticalDeg * kPi / 180.0))
        return f;
    return flat / sinFromVertical;
}

Mat4 viewMatrix(const Camera &camera)
{
    const ViewFrame fr = viewFrame(camera);
    Mat4 m = Mat4::Identity();
    m.block<1, 3>(0, 0) = fr.right.transpose();
    m.block<1, 3>(1, 0) = fr.up.transpose();
    m.block<1, 3>(2, 0) = -fr.forward.transpose();
    m(0, 3) = -fr.right.dot(camera.eye);
    m(1, 3) = -fr.up.dot(camera.eye);
    m(2, 3) = fr.forward.dot(camera.eye);
    return m;
}

Mat4 projectionMatrix(const Camera &camera, const Viewport &viewport, double zNear, double zFar)
{
    const double f = 1.0 / tanHalfFov(camera);
    Mat4 m = Mat4::Zero();
    m(0, 0) = f / viewport.aspect();
    m(1, 1) = f;
    m(2, 2) = (zFar + zNear) / (zNear - zFar);
    m(2, 3) = 2.0 * zFar * zNear / (zNear - zFar);
    m(3, 2) = -1.0;
    return m;
}

} // namespace linea
