#include "io/euler.h"

#include <cmath>
#include <numbers>

namespace linea {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double unwrapNear(double angle, double reference)
{
    return angle + 360.0 * std::round((reference - angle) / 360.0);
}

Vec3 unwrapNear(const Vec3 &angles, const Vec3 &reference)
{
    return {unwrapNear(angles.x(), reference.x()), unwrapNear(angles.y(), reference.y()),
            unwrapNear(angles.z(), reference.z())};
}

} // namespace

Quat quatFromEulerXYZDegrees(const Vec3 &xyz)
{
    const double k = 1.0 / kDeg;
    return Quat(Eigen::AngleAxisd(xyz.z() * k, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(xyz.y() * k, Vec3::UnitY())) *
           Quat(Eigen::AngleAxisd(xyz.x() * k, Vec3::UnitX()));
}

// R = Rz(c) Ry(b) Rx(a) has R20 = -sin b, R21 = cos b sin a, R22 = cos b cos a, R10 = sin c cos b,
// R00 = cos c cos b. At gimbal lock (cos b = 0) R01 = sin(a - c) for b = +90° and -sin(a + c) for
// b = -90°, R11 = cos(a ∓ c): only that difference or sum is defined.
Vec3 eulerXYZDegrees(const Quat &q, const Vec3 &previous)
{
    const Mat3 m = q.normalized().toRotationMatrix();
    const double cosB = std::hypot(m(2, 1), m(2, 2));
    const double b = std::atan2(-m(2, 0), cosB) * kDeg;
    if (cosB < 1e-9) {
        const double x = previous.x();
        const double combined = std::atan2(b > 0 ? m(0, 1) : -m(0, 1), m(1, 1)) * kDeg; // a - c or a + c
        const double z = b > 0 ? x - combined : combined - x;
        return unwrapNear(Vec3(x, b, z), previous);
    }
    const Vec3 first(std::atan2(m(2, 1), m(2, 2)) * kDeg, b, std::atan2(m(1, 0), m(0, 0)) * kDeg);
    const Vec3 second(first.x() + 180.0, 180.0 - first.y(), first.z() + 180.0);
    const Vec3 a = unwrapNear(first, previous), c = unwrapNear(second, previous);
    return (a - previous).squaredNorm() <= (c - previous).squaredNorm() ? a : c;
}

} // namespace linea
