#include "io/fbxeuler.h"

#include <cmath>

namespace linea::fbx {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double nearestEquivalent(double angle, double previous)
{
    return angle + 360.0 * std::round((previous - angle) / 360.0);
}

Vec3 nearest(const Vec3 &e, const Vec3 &previous)
{
    return {nearestEquivalent(e.x(), previous.x()), nearestEquivalent(e.y(), previous.y()),
            nearestEquivalent(e.z(), previous.z())};
}
} // namespace

Vec3 eulerXYZDegrees(const Quat &q, const Vec3 &previous)
{
    const Mat3 m = q.normalized().toRotationMatrix();
    const double s = std::clamp(-m(2, 0), -1.0, 1.0);
    if (std::abs(s) > 1.0 - 1e-12) {
        // Gimbal lock: x and z turn about the same axis; keep x where it was.
        const double y = s > 0 ? 90.0 : -90.0;
        const double x = previous.x();
        const double zPlusX = std::atan2(-m(0, 1), m(1, 1)) * kDeg;
        const double z = s > 0 ? zPlusX + x : zPlusX - x;
        return nearest({x, y, z}, previous);
    }
    const Vec3 a(std::atan2(m(2, 1), m(2, 2)) * kDeg, std::asin(s) * kDeg, std::atan2(m(1, 0), m(0, 0)) * kDeg);
    const Vec3 b(a.x() + 180.0, 180.0 - a.y(), a.z() + 180.0);
    const Vec3 na = nearest(a, previous), nb = nearest(b, previous);
    return (na - previous).squaredNorm() <= (nb - previous).squaredNorm() ? na : nb;
}

} // namespace linea::fbx
