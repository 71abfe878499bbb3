#include "view/orbitcamera.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg)
{
    return deg * kPi / 180.0;
}

struct Angles {
    double yaw, pitch;
};

Angles presetAngles(ViewPreset preset)
{
    switch (preset) {
    case ViewPreset::Front:
        return {0, 0};
    case ViewPreset::Side:
        return {90, 0};
    case ViewPreset::Back:
        return {180, 0};
    case ViewPreset::Top:
        return {0, OrbitCamera::kMaxPitchDeg};
    case ViewPreset::ThreeQuarter:
        return {35, 15};
    }
    return {0, 0};
}

// Unit vector from the target towards the eye.
Vec3 backDirection(double yawDeg, double pitchDeg)
{
    const double y = radians(yawDeg), p = radians(pitchDeg);
    return {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
}

double smoothstep(double t)
{
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

} // namespace

Vec3 OrbitCamera::eye() const
{
    return target + distance * backDirection(yawDeg, pitchDeg);
}

Camera OrbitCamera::camera() const
{
    Camera c;
    c.eye = eye();
    c.target = target;
    c.up = Vec3::UnitY();
    c.fovDeg = fovDeg;
    return c;
}

void OrbitCamera::orbit(double dxPixels, double dyPixels)
{
    yawDeg = std::remainder(yawDeg - dxPixels * kDegreesPerPixel, 360.0);
    pitchDeg = std::clamp(pitchDeg + dyPixels * kDegreesPerPixel, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::pan(const Vec2 &deltaPixels, const Viewport &viewport)
{
    const ViewFrame fr = viewFrame(camera());
    const double unitsPerPixel = 2.0 * distance * std::tan(radians(fovDeg) / 2) / viewport.height;
    target += unitsPerPixel * (-deltaPixels.x() * fr.right + deltaPixels.y() * fr.up);
}

void OrbitCamera::zoomTowards(const Vec2 &pixel, double steps, const Viewport &viewport)
{
    const Camera cam = camera();
    const Ray ray = pixelRay(cam, viewport, pixel);
    const Vec3 forward = viewFrame(cam).forward;
    // The point under the cursor on the plane through the target facing the camera; scaling the
    // whole camera about it keeps its pixel and the view direction.
    const Vec3 anchor = ray.origin + ray.direction * (distance / ray.direction.dot(forward));
    const double scale = std::pow(1.15, -steps);
    const double newDistance = std::clamp(distance * scale, 0.05, 500.0);
    target = anchor + (target - anchor) * (newDistance / distance);
    distance = newDistance;
}

void OrbitCamera::frame(const Eigen::AlignedBox3d &bounds, const Viewport &viewport)
{
    if (bounds.isEmpty())
        return;
    // Looking at the box's centre from the current angles, the nearest eye that keeps each corner
    // inside the frustum: |x| <= z tanH and |y| <= z tanV, with z = d + (corner - target).f.
    constexpr double kMargin = 1.08;
    const double tanV = std::tan(radians(fovDeg) / 2) / kMargin;
    const double tanH = tanV * viewport.aspect();
    target = bounds.center();
    distance = 1.0;
    const ViewFrame fr = viewFrame(camera());
    double needed = 1e-3;
    for (int i = 0; i < 8; ++i) {
        const Vec3 c = bounds.corner(Eigen::AlignedBox3d::CornerType(i)) - target;
        const double depth = c.dot(fr.forward);
        needed = std::max(
            {needed, std::abs(c.dot(fr.right)) / tanH - depth, std::abs(c.dot(fr.up)) / tanV - depth});
    }
    distance = needed;
}

void OrbitCamera::setPreset(ViewPreset preset)
{
    const Angles a = presetAngles(preset);
    yawDeg = a.yaw;
    pitchDeg = a.pitch;
}

OrbitCamera orbitFromCamera(const Camera &camera)
{
    OrbitCamera orbit;
    orbit.target = camera.target;
    orbit.fovDeg = camera.fovDeg;
    const Vec3 back = camera.eye - camera.target;
    orbit.distance = back.norm();
    if (!(orbit.distance > 0))
        return orbit;
    const Vec3 b = back / orbit.distance;
    orbit.pitchDeg = std::clamp(std::asin(std::clamp(b.y(), -1.0, 1.0)) * 180.0 / kPi, -OrbitCamera::kMaxPitchDeg,
                                OrbitCamera::kMaxPitchDeg);
    orbit.yawDeg = std::atan2(b.x(), b.z()) * 180.0 / kPi;
    return orbit;
}

OrbitCamera mappedOrbit(const OrbitCamera &orbit, const WorldMapping &mapping)
{
    OrbitCamera mapped = orbit;
    mapped.target = mapping.apply(orbit.target);
    mapped.distance = orbit.distance * mapping.scale;
    return mapped;
}

bool sameCamera(const Camera &a, const Camera &b)
{
    const auto close = [](const Vec3 &p, const Vec3 &q) { return (p - q).norm() <= 1e-9 * std::max(1.0, p.norm()); };
    return close(a.eye, b.eye) && close(a.target, b.target) && close(a.up.normalized(), b.up.normalized()) &&
           std::abs(a.fovDeg - b.fovDeg) < 1e-9;
}

OrbitCamera interpolate(const OrbitCamera &from, const OrbitCamera &to, double t)
{
    const double s = smoothstep(t);
    OrbitCamera c = to;
    c.target = from.target + s * (to.target - from.target);
    c.yawDeg = from.yawDeg + s * std::remainder(to.yawDeg - from.yawDeg, 360.0);
    c.pitchDeg = from.pitchDeg + s * (to.pitchDeg - from.pitchDeg);
    c.distance = from.distance * std::pow(to.distance / from.distance, s);
    c.fovDeg = from.fovDeg + s * (to.fovDeg - from.fovDeg);
    return c;
}

void ViewTransition::start(const OrbitCamera &from, const OrbitCamera &to, double durationMs)
{
    mFrom = from;
    mTo = to;
    mDurationMs = std::max(durationMs, 1.0);
    mActive = true;
}

OrbitCamera ViewTransition::at(double elapsedMs)
{
    if (elapsedMs >= mDurationMs)
        mActive = false;
    return mActive ? interpolate(mFrom, mTo, elapsedMs / mDurationMs) : mTo;
}

} // namespace linea
