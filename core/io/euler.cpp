#include "io/euler.h"

#include <cmath>
#include <numbers>

namespace linea {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

double unwrapNear(double angle, double reference)
{
    return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

Vec3 unwrapNear(const Vec3 &angles, const Vec3 &reference)
{
    return {unwrapNear(angles[0], reference[0]), unwrapNear(angles[1], reference[1]),
            unwrapNear(angles[2], reference[2])};
}

} // namespace

Quat quatFromEulerZXY(const Vec3 &zxy)
{
    return Quat(Eigen::AngleAxisd(zxy[0], Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(zxy[1], Vec3::UnitX())) *
           Quat(Eigen::AngleAxisd(zxy[2], Vec3::UnitY()));
}

// R = Rz(a) Rx(b) Ry(c) has R21 = sin b, R01 = -sin a cos b, R11 = cos a cos b,
// R20 = -cos b sin c, R22 = cos b cos c. At gimbal lock (cos b = 0) R00 = cos(a ± c) and
// R10 = sin(a ± c) (+ for b = +90°, - for b = -90°): only that sum or difference is defined.
namespace {

struct Extraction {
    Vec3 angles;
    bool locked;
};

Extraction extractZXY(const Quat &q)
{
    const Mat3 m = q.normalized().toRotationMatrix();
    const double cosB = std::hypot(m(0, 1), m(1, 1));
    const double b = std::atan2(m(2, 1), cosB);
    if (cosB > 1e-9)
        return {{std::atan2(-m(0, 1), m(1, 1)), b, std::atan2(-m(2, 0), m(2, 2))}, false};
    return {{std::atan2(m(1, 0), m(0, 0)), b, 0.0}, true}; // all of a ± c in a
}

} // namespace

Vec3 eulerZXYFromQuat(const Quat &q)
{
    return extractZXY(q).angles;
}

Vec3 eulerZXYNearest(const Quat &q, const Vec3 &previous)
{
    const Extraction e = extractZXY(q);
    const Vec3 &first = e.angles;
    if (e.locked) {
        // Keep the previous y and move the defined combination into z.
        const double c = previous[2];
        const double a = first[1] > 0 ? first[0] - c : first[0] + c;
        return {unwrapNear(a, previous[0]), unwrapNear(first[1], previous[1]), c};
    }
    const Vec3 second(first[0] + kPi, kPi - first[1], first[2] + kPi);
    const Vec3 a = unwrapNear(first, previous);
    const Vec3 b = unwrapNear(second, previous);
    return (a - previous).squaredNorm() <= (b - previous).squaredNorm() ? a : b;
}

} // namespace linea
